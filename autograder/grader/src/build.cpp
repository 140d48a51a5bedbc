#include "dynlab/grader/build.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cxxabi.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dynlab/grader/build_cache.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/grader/submission_files.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/files.hpp"
#include "configured_toolchain.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

std::string Toolchain::harness_library(const std::string& stem) const {
  return (fs::path(library_dir) / ("libdynlab_harness_" + stem + ".a")).string();
}

namespace {

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

/// The student bundle: <root>/bin/grade, <root>/share/dynlab/{cases,include,lib} and the exercises
/// in <root>/exercises or beside <root> (the bundle's build/bin/grade next to its exercises/, as in
/// the source tree, so that one set of commands works in both).
std::optional<Toolchain> bundled_toolchain() {
  const fs::path root = fs::path(executable_dir()).parent_path();
  const fs::path share = root / "share" / "dynlab";
  std::error_code ec;
  if (!fs::is_directory(share / "cases", ec) || !fs::is_directory(share / "lib", ec)) return std::nullopt;
  Toolchain c;
  c.compiler = "/usr/bin/c++";
  const fs::path inside = root / "exercises";
  c.exercises_dir = (fs::is_directory(inside, ec) ? inside : root.parent_path() / "exercises").string();
  c.cases_dir = (share / "cases").string();
  c.bin_dir = (root / "bin").string();
  c.library_dir = (share / "lib").string();
  c.include_dirs = {c.exercises_dir + "/common", (share / "include").string(), configured_eigen_include()};
  c.harness_main_library = c.library_dir + "/libdynlab_harness_main.a";
  c.dynamics_library = c.library_dir + "/libdynlab_dynamics.a";
  c.link_libraries = {c.library_dir + "/libdynlab_dynamics.a", c.library_dir + "/libdynlab_kinematics.a",
                      c.library_dir + "/libdynlab_model.a", c.library_dir + "/libdynlab_support.a",
                      c.library_dir + "/libdynlab_location_build_tree.a", "-lpugixml",
                      "-lfmt", "-lseccomp"};
  return c;
}

}  // namespace

/// The linker's flags: gold where binutils ships it (Debian and Ubuntu do), found where the
/// compiler driver finds it, else the default linker.
std::vector<std::string> gold_if_there() {
  if (::access("/usr/bin/ld.gold", X_OK) == 0) return {"-fuse-ld=gold"};
  return {};
}

const Toolchain& toolchain() {
  static const Toolchain t = [] {
    if (auto bundled = bundled_toolchain()) {
      bundled->compile_flags = {"-std=c++17", "-O1", "-fPIE", "-Wall", "-Wno-unused-parameter",
                                "-fdiagnostics-color=never", "-fmax-errors=20"};
      bundled->link_flags = gold_if_there();
      return *bundled;
    }
    Toolchain c = configured_toolchain();
    c.link_flags = gold_if_there();
    return c;
  }();
  return t;
}

namespace {

/// Generous limits for a build tool (trusted, but fed untrusted input).
Limits tool_limits() {
  Limits limits;
  limits.cpu_seconds = 60;
  limits.wall_seconds = 90;
  limits.memory_bytes = std::size_t(4) << 30;
  limits.file_bytes = std::size_t(512) << 20;
  limits.output_bytes = std::size_t(256) << 10;
  limits.drop_privileges = false;
  return limits;
}

/// Runs a build tool on files the grader made (readelf on an object), output captured.
RunResult run_tool(const std::vector<std::string>& argv, const std::string& dir) {
  return run_sandboxed(argv, "", dir, tool_limits());
}

/// What a submission's compile and link may read besides the system's headers and libraries: the
/// exercise's official headers, lib's and the harness's headers, the precompiled header and the
/// archives it is linked with, each file by name. Never the cases, the solutions (whose archives
/// lie beside the harness's) or the rest of the tree.
std::vector<std::string> toolchain_folders(const Toolchain& t, const Assignment& a) {
  std::vector<std::string> folders = {t.exercises_dir + "/" + a.name, t.harness_main_library,
                                      t.harness_library(a.stem)};
  folders.insert(folders.end(), t.include_dirs.begin(), t.include_dirs.end());
  if (!t.precompiled_header.empty()) folders.push_back(fs::path(t.precompiled_header).parent_path().string());
  for (const std::string& l : t.link_libraries)
    if (!l.empty() && l[0] == '/' && l.rfind("/usr/", 0) != 0) folders.push_back(l);
  return folders;
}

/// How the compiler and linker run on a submission, decided once per toolchain: inside
/// bubblewrap, seeing only the toolchain's folders and the work folder, where bubblewrap works
/// (an #include "../../autograder/cases/..." or an asm statement's incbin directive then finds nothing); else as
/// nobody when nobody can read the toolchain (file permissions keep the cases away, as on a
/// Gradescope image set up by setup.sh); else as the grader's own user.
Limits compiler_limits(const std::vector<std::string>& folders) {
  Limits limits = tool_limits();
  limits.isolate = true;
  limits.read_only = folders;
  static const bool as_nobody = [&] {
    if (bubblewrap_usable(false)) return false;
    std::vector<std::string> needed = folders;
    needed.push_back(toolchain().compiler);
    return reachable_by_nobody(needed);
  }();
  limits.drop_privileges = as_nobody;
  return limits;
}

/// Hands a file or folder the grader made to nobody, when the compiler runs as nobody.
void share_with_compiler(const std::string& path, const Limits& limits) {
  if (limits.drop_privileges && ::geteuid() == 0) hand_to_nobody(path);
}

/// The files a compile read (gcc's -MD list) that lie outside the system's folders, the
/// toolchain's and the work folder: a submission that includes a case file by path is refused
/// before any compiler message could show the file's lines.
std::vector<std::string> foreign_includes(const std::string& deps_file, const std::string& work_dir,
                                          const std::vector<std::string>& folders) {
  std::vector<std::string> allowed = {"/usr/", fs::weakly_canonical(work_dir).string() + "/"};
  for (const std::string& f : folders) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(f, ec);
    allowed.push_back(canonical.string() + (fs::is_directory(canonical, ec) ? "/" : ""));
  }
  std::vector<std::string> foreign;
  for (const std::string& token : compile_dependencies(deps_file)) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::path(work_dir) / token, ec);
    const std::string path = p.string();
    const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const std::string& root) {
      return root.back() == '/' ? path.rfind(root, 0) == 0 : path == root;
    });
    if (!ok && std::find(foreign.begin(), foreign.end(), path) == foreign.end()) foreign.push_back(path);
  }
  return foreign;
}

/// The compiler's message cut to what matters: the error lines with a little context, paths
/// made relative to the submission.
std::string trim_diagnostics(const std::string& text, const std::string& work_dir) {
  std::string cleaned = text;
  for (std::size_t at; (at = cleaned.find(work_dir + "/")) != std::string::npos;)
    cleaned.erase(at, work_dir.size() + 1);
  std::istringstream in(cleaned);
  std::string line, out;
  int kept = 0, errors = 0;
  bool keep_context = false;
  while (std::getline(in, line) && kept < 40) {
    const bool error = line.find("error:") != std::string::npos || line.find("undefined reference") != std::string::npos;
    if (error) ++errors;
    if (error || (keep_context && (line.rfind("  ", 0) == 0 || line.find(" | ") != std::string::npos))) {
      out += line + "\n";
      ++kept;
      keep_context = error || keep_context;
    } else if (line.find("note:") == std::string::npos) {
      keep_context = false;
    }
  }
  if (errors == 0) return cleaned.substr(0, 4000);
  return out;
}

/// The linker's "undefined reference to `dynlab::exercise::rne(...)'" lines (GNU ld's quotes;
/// gold writes 'dynlab::exercise::rne(...)'), each symbol once, as a student reads them: which
/// function is missing or misspelt, where it is declared, and the exact signature the harness
/// calls. Other lines of the linker (collect2, offsets) are left out.
std::string explain_undefined(const std::string& message, const std::string& header) {
  std::vector<std::string> seen;
  std::string out;
  std::istringstream in(message);
  const std::string reference = "undefined reference to ";
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find(reference);
    if (at == std::string::npos || at + reference.size() >= line.size()) continue;
    const char quote = line[at + reference.size()];
    if (quote != '`' && quote != '\'') continue;
    const std::size_t from = at + reference.size() + 1;
    const std::string symbol = line.substr(from, line.find('\'', from) - from);
    if (std::find(seen.begin(), seen.end(), symbol) != seen.end()) continue;
    seen.push_back(symbol);
    const std::string qualified = symbol.substr(0, symbol.find('('));
    const std::string name = qualified.substr(qualified.rfind("::") == std::string::npos ? 0 : qualified.rfind("::") + 2);
    if (qualified.rfind("dynlab::exercise::", 0) == 0)
      out += "missing or misspelt function " + name + " (declared in " + header + "); it is called as\n    " +
             symbol + "\n";
    else
      out += "function " + name + " is used but defined nowhere; it is called as\n    " + symbol + "\n";
  }
  if (out.empty()) return message;
  return out + "Check that each definition has exactly this name and these parameter types.\n";
}

std::string which(const std::string& tool) {
  for (const char* dir : {"/usr/bin", "/bin", "/usr/local/bin"}) {
    const std::string path = std::string(dir) + "/" + tool;
    if (::access(path.c_str(), X_OK) == 0) return path;
  }
  return tool;
}

/// A flags column of readelf -SW's section headers, told from the entry size before it: entry
/// sizes are lowercase hex digits, flags never are (W A X M S I L O G T C E D x o l p y).
bool is_section_flags(const std::string& token) {
  return !token.empty() && !std::all_of(token.begin(), token.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
  });
}

}  // namespace

std::set<std::string> archive_defined_symbols(const std::string& readelf_text) {
  std::set<std::string> symbols;
  std::map<std::string, bool> allocated;  // the current member's sections by index: SHF_ALLOC?
  std::istringstream in(readelf_text);
  const auto digits = [](const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("File: ", 0) == 0) {  // the next member of the archive
      allocated.clear();
      continue;
    }
    const std::size_t open = line.find_first_not_of(' ');
    if (open != std::string::npos && line[open] == '[') {  // "[Nr] Name Type Address Off Size ES Flg Lk Inf Al"
      const std::size_t close = line.find(']', open);
      if (close == std::string::npos) continue;
      std::string number = line.substr(open + 1, close - open - 1);
      number.erase(0, number.find_first_not_of(' '));
      if (!digits(number)) continue;
      std::istringstream fields(line.substr(close + 1));
      std::vector<std::string> t;
      for (std::string f; fields >> f;) t.push_back(f);
      // From the right: Al, Inf, Lk, then the flags when there are any (the name may be empty).
      const bool alloc = t.size() >= 4 && is_section_flags(t[t.size() - 4]) && t[t.size() - 4].find('A') != std::string::npos;
      allocated[number] = alloc;
      continue;
    }
    std::istringstream fields(line);
    std::string num, value, size, type, bind, vis, ndx, name;
    fields >> num >> value >> size >> type >> bind >> vis >> ndx >> name;
    if (num.size() < 2 || num.back() != ':' || !digits(num.substr(0, num.size() - 1)) || name.empty()) continue;
    // nm --defined-only --extern-only's T W D B R V: global or weak, in a section of the program's
    // image (not undefined, absolute, common or debugging), and not an ifunc (nm's i).
    if (bind != "GLOBAL" && bind != "WEAK") continue;
    if (type == "IFUNC" || !digits(ndx)) continue;
    const auto section = allocated.find(ndx);
    if (section != allocated.end() && section->second) symbols.insert(name);
  }
  return symbols;
}

namespace {

/// The symbols an archive of lib defines (archive_defined_symbols), read by readelf once per
/// process: readelf needs a tenth of nm's time, which loads binutils' plugins (LLVM's among them)
/// on every start. Never a cut or failed list: that would let lib's dynamics through unseen.
std::set<std::string> defined_symbols(const std::string& archive) {
  static std::map<std::string, std::set<std::string>> cache;
  static std::mutex cache_mutex;  // grading students on threads shares this cache
  const std::lock_guard<std::mutex> lock(cache_mutex);
  auto it = cache.find(archive);
  if (it != cache.end()) return it->second;
  Limits limits = tool_limits();
  limits.output_bytes = std::size_t(64) << 20;  // lib's own archive, all its members' tables
  const RunResult r = run_sandboxed({which("readelf"), "-SsW", archive}, "", fs::temp_directory_path().string(), limits);
  if (r.exit_code != 0 || r.output_truncated)
    throw std::runtime_error("the grader cannot read the symbols of " + archive + " (readelf)");
  return cache[archive] = archive_defined_symbols(r.output);
}

}  // namespace

namespace {

/// One line of readelf -sW's symbol tables: Num: Value Size Type Bind Vis Ndx Name.
struct ElfSymbol {
  std::string type, bind, ndx, name;
};

/// The symbols in readelf -SsW's output (its section header lines are not symbols).
std::vector<ElfSymbol> elf_symbols(const std::string& elf_text) {
  std::vector<ElfSymbol> out;
  std::istringstream in(elf_text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string num, value, size, vis;
    ElfSymbol s;
    fields >> num >> value >> size >> s.type >> s.bind >> vis >> s.ndx >> s.name;
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (num.size() < 2 || num.back() != ':' || !std::all_of(num.begin(), num.end() - 1, digit)) continue;
    out.push_back(s);
  }
  return out;
}

/// readelf -SsW of an object the grader made (its section headers and symbols): the one tool
/// run for both checks. nm would load binutils' plugins (LLVM's among them) on every start.
RunResult read_elf(const std::string& object_file) {
  return run_tool({which("readelf"), "-SsW", object_file}, fs::path(object_file).parent_path().string());
}

/// forbidden_symbols on readelf's output for the object: its undefined symbols (index UND,
/// global or weak, named: what nm --undefined-only lists), mangled, checked as the header says.
std::vector<std::string> forbidden_undefined(const RunResult& elf, const std::vector<ForbiddenCall>& assignment_calls) {
  static const std::map<std::string, std::string> never_needed = {
      {"system", "runs a shell command"}, {"popen", "runs a shell command"}, {"fork", "starts processes"},
      {"vfork", "starts processes"}, {"clone", "starts processes"}, {"execve", "runs programs"},
      {"execv", "runs programs"}, {"execvp", "runs programs"}, {"execl", "runs programs"},
      {"execlp", "runs programs"}, {"execle", "runs programs"}, {"posix_spawn", "runs programs"},
      {"posix_spawnp", "runs programs"}, {"socket", "opens network connections"}, {"connect", "opens network connections"},
      {"bind", "opens network connections"}, {"listen", "opens network connections"}, {"accept", "opens network connections"},
      {"dlopen", "loads code at run time"}, {"ptrace", "inspects processes"}, {"kill", "signals processes"},
      {"setuid", "changes identity"}, {"chmod", "changes permissions"}, {"unlink", "deletes files"},
      {"remove", "deletes files"}, {"rename", "moves files"}, {"rmdir", "deletes folders"},
      {"syscall", "calls the kernel directly"}, {"__clone", "starts processes"}, {"clone3", "starts processes"},
      {"execvpe", "runs programs"}, {"fexecve", "runs programs"}, {"unlinkat", "deletes files"},
      {"renameat", "moves files"}, {"renameat2", "moves files"}, {"socketpair", "opens network connections"},
      {"_Fork", "starts processes"}};
  if (elf.exit_code != 0 || elf.output_truncated) return {"the object file has more symbols than the grader inspects"};  // never a cut list
  std::set<std::string> dynamics;
  try {
    dynamics = defined_symbols(toolchain().dynamics_library);
  } catch (const std::exception& e) {
    return {e.what()};  // refused, never passed unchecked
  }
  std::vector<std::string> raw, pretty;  // pretty: demangled here, not by a second tool run
  for (const ElfSymbol& sym : elf_symbols(elf.output)) {
    if (sym.ndx != "UND" || sym.name.empty() || (sym.bind != "GLOBAL" && sym.bind != "WEAK")) continue;
    if (std::find(raw.begin(), raw.end(), sym.name) != raw.end()) continue;
    raw.push_back(sym.name);
    int status = 0;
    char* name = abi::__cxa_demangle(raw.back().c_str(), nullptr, nullptr, &status);
    pretty.push_back(status == 0 && name ? name : raw.back());
    std::free(name);
  }
  std::vector<std::string> found;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    std::string base = raw[i].substr(0, raw[i].find('@'));
    const std::string shown = i < pretty.size() ? pretty[i] : raw[i];
    if (const auto it = never_needed.find(base); it != never_needed.end())
      found.push_back(fmt::format("{}() {}: an exercise never needs it", base, it->second));
    else if (dynamics.count(raw[i]))
      found.push_back(fmt::format("{} is lib's dynamics: implement it yourself (exercises may use "
                                  "lib's model and kinematics only)", shown));
    else
      for (const ForbiddenCall& c : assignment_calls)
        if (shown.rfind(c.function + "(", 0) == 0) {
          found.push_back(fmt::format("{} {}: this assignment may not call it", shown, c.reason));
          break;
        }
  }
  return found;
}

/// forbidden_sections on readelf's output for the object.
std::vector<std::string> forbidden_in_sections(const RunResult& elf) {
  if (elf.exit_code != 0 || elf.output_truncated) return {"the object file could not be inspected (or is too large)"};
  std::vector<std::string> found;
  if (elf.output.find(".preinit_array") != std::string::npos)
    found.push_back(".preinit_array: code that runs before main is set up; an exercise never needs it");
  for (const ElfSymbol& sym : elf_symbols(elf.output))
    if (sym.type == "IFUNC" && sym.ndx != "UND")
      found.push_back(sym.name + " is an ifunc: code that runs while the program is loaded; an exercise never needs it");
  return found;
}

}  // namespace

std::vector<std::string> forbidden_symbols(const std::string& object_file,
                                           const std::vector<ForbiddenCall>& assignment_calls) {
  return forbidden_undefined(read_elf(object_file), assignment_calls);
}

void read_symbol_checks() {
  try {
    defined_symbols(toolchain().dynamics_library);
  } catch (const std::exception&) {
    // not kept: each grading tries again, and refuses the build with the reason if it fails too
  }
}

std::string own_assembly(const std::string& assembly_file) {
  // gcc brackets every asm statement with #APP / #NO_APP; an empty one (Eigen's optimisation
  // barrier) is harmless. Directives that read files or build text never come from the compiler
  // itself, so outside those brackets they mean something was smuggled in (a section name, an
  // asm label). The first is spelt in two pieces: ccache refuses to cache any file whose text holds
  // the directive's name with its dot, and this file was compiled again in every tree (issue 20).
  static const char* const never_emitted[] = {".inc" "bin", ".include", ".macro", ".irp", ".rept", ".altmacro"};
  std::istringstream in(read_file(assembly_file));
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(" \t");
    const std::string text = first == std::string::npos ? "" : line.substr(first);
    if (text.rfind("#APP", 0) == 0) {
      inside = true;
      continue;
    }
    if (text.rfind("#NO_APP", 0) == 0) {
      inside = false;
      continue;
    }
    if (inside && !text.empty() && text[0] != '#')
      return "inline assembly (asm): an exercise never needs it";
    for (const char* directive : never_emitted)
      if (line.find(directive) != std::string::npos)
        return std::string(directive) + ": an assembler directive an exercise never needs";
  }
  return "";
}

std::vector<std::string> forbidden_sections(const std::string& object_file) {
  // Code that would run before the harness has sealed itself (harness/seal.cpp): its own
  // .preinit_array entries, and ifunc resolvers (run by the loader while it relocates).
  // One readelf for both: the section headers (-S) and the symbol table (-s), whose type column
  // says IFUNC for an ifunc.
  return forbidden_in_sections(read_elf(object_file));
}

std::vector<std::string> compile_dependencies(const std::string& deps_file) {
  // gcc's make rule: "target: source header ... \\" over lines, a space in a name escaped as "\\ ".
  const std::string text = read_file(deps_file);
  std::vector<std::string> files;
  std::string token;
  bool target_seen = false;
  const auto finish = [&] {
    if (token.empty()) return;
    if (!target_seen && token.back() == ':') target_seen = true;
    else if (target_seen) files.push_back(token);
    token.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && text[i + 1] == ' ') {
      token += ' ';
      ++i;
    } else if (c == '\\' && i + 1 < text.size() && text[i + 1] == '\n') {
      ++i;  // a continued line
      finish();
    } else if (c == ' ' || c == '\t' || c == '\n') {
      finish();
    } else {
      token += c;
    }
  }
  finish();
  return files;
}

std::vector<std::string> compile_command(const Assignment& a, const std::string& source, const std::string& output,
                                         const std::string& deps_file, bool to_assembly) {
  const Toolchain& t = toolchain();
  std::vector<std::string> cmd = {t.compiler};
  cmd.insert(cmd.end(), t.compile_flags.begin(), t.compile_flags.end());
  cmd.push_back("-iquote");
  cmd.push_back(t.exercises_dir + "/" + a.name);  // the official header, never a copy
  for (const std::string& dir : t.include_dirs) {
    cmd.push_back("-isystem");
    cmd.push_back(dir);
  }
  if (!t.precompiled_header.empty()) {  // used when valid for these flags, else ignored by gcc
    cmd.push_back("-include");
    cmd.push_back(t.precompiled_header);
  }
  cmd.insert(cmd.end(), {"-MD", "-MF", deps_file, to_assembly ? "-S" : "-c", source, "-o", output});
  return cmd;
}

namespace {

/// The harness's own copy of the shipped models, beside it: the unprivileged case runs must
/// reach them even when the source tree lies in a folder only its owner may enter (a clone in
/// `mktemp -d`, a home directory).
void copy_models_beside_harness(const std::string& work_dir) {
  const fs::path dest = fs::path(work_dir) / "models";
  fs::create_directories(dest);
  for (const auto& entry : fs::directory_iterator(models_dir()))
    if (entry.path().extension() == ".xml") {
      const std::string copy = (dest / entry.path().filename()).string();
      write_file_atomically(copy, read_file(entry.path().string()));
      ::chmod(copy.c_str(), 0644);
    }
  ::chmod(dest.c_str(), 0755);
}

/// A built work_dir/harness made ready to run: the models beside it, owned by the grader.
BuildResult& finish_build(const std::string& work_dir, BuildResult& b) {
  b.ok = true;
  b.binary = (fs::path(work_dir) / "harness").string();
  copy_models_beside_harness(work_dir);
  // Each case gets its own link to the harness in its scratch folder (run_case); the work folder
  // itself stays closed (0700) to every other user, the source copies with it.
  if (::geteuid() == 0 && ::chown(b.binary.c_str(), 0, 0) != 0) throw std::runtime_error("cannot take the harness back");
  ::chmod(b.binary.c_str(), 0755);
  return b;
}

}  // namespace

BuildResult build_submission(const Assignment& a, const std::string& submission_dir, const std::string& work_dir) {
  const auto start = std::chrono::steady_clock::now();
  const Toolchain& t = toolchain();
  BuildResult b;
  const auto done = [&](BuildResult& r) -> BuildResult& {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  const auto since = [](std::chrono::steady_clock::time_point from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
  };
  const std::vector<std::string> folders = toolchain_folders(t, a);
  const Limits compiling = compiler_limits(folders);
  share_with_compiler(work_dir, compiling);
  std::map<std::string, std::string> sources;
  for (const std::string& file : a.files()) {
    try {
      sources[file] = read_submission_file(submission_dir, file);  // no link followed, regular files only
    } catch (const RefusedFile& e) {
      b.stage = "files";
      b.message = e.what();
      return done(b);
    }
  }
  // Where reads are not confined the object's assembly is checked too: a build made without that
  // check is never taken for one that needs it.
  const std::string conditions = reads_confined(compiling) ? "reads confined" : "reads not confined";
  if (take_cached_build(a, sources, conditions, work_dir)) {  // built before from these very files (build_cache.hpp)
    b.from_cache = true;
    return done(finish_build(work_dir, b));
  }
  std::vector<std::string> objects;
  for (const std::string& file : a.files()) {
    const std::string copy = (fs::path(work_dir) / file).string();
    write_new_file(work_dir, file, sources[file], 0600);  // the work folder is 0700: no other user reads it
    share_with_compiler(copy, compiling);
    // Where the compiler's reads are confined, the assembler cannot pull a secret in (incbin,
    // .include) and the harness's seccomp seal stops any system call an asm statement makes, so
    // the object is built in one step. Elsewhere the assembly is looked at before it is assembled.
    const bool via_assembly = !reads_confined(compiling);  // as in conditions
    const std::string object = copy + ".o", assembly = copy + ".s";
    const std::vector<std::string> cmd = compile_command(a, copy, via_assembly ? assembly : object, copy + ".d", via_assembly);
    auto stage_start = std::chrono::steady_clock::now();
    const RunResult r = run_sandboxed(cmd, "", work_dir, compiling);
    b.compile_seconds += since(stage_start);
    std::error_code ec_deps;
    if (fs::exists(copy + ".d", ec_deps)) {
      const std::vector<std::string> foreign = foreign_includes(copy + ".d", work_dir, folders);
      if (!foreign.empty()) {
        b.stage = "compile";
        b.message = file + " includes files an exercise may not read (only its own header, lib's, Eigen's and "
                           "the standard library's):\n";
        for (const std::string& f : foreign) b.message += "  - " + f + "\n";
        return done(b);
      }
    }
    if (r.exit_code != 0) {
      b.stage = "compile";
      b.message = r.timed_out || r.cpu_exceeded ? "the compiler ran out of time" : trim_diagnostics(r.output, work_dir);
      return done(b);
    }
    if (via_assembly) {
      // Assembly of the student's own is refused before the assembler could read a file with it
      // (incbin, .include); then the compiler's assembly is assembled.
      stage_start = std::chrono::steady_clock::now();
      const std::string asm_use = own_assembly(assembly);
      b.check_seconds += since(stage_start);
      if (!asm_use.empty()) {
        b.stage = "symbols";
        b.message = file + " uses what an exercise may not:\n  - " + asm_use + "\n";
        return done(b);
      }
      stage_start = std::chrono::steady_clock::now();
      const RunResult assembled = run_sandboxed({t.compiler, "-c", assembly, "-o", object}, "", work_dir, compiling);
      b.compile_seconds += since(stage_start);
      if (assembled.exit_code != 0) {
        b.stage = "compile";
        b.message = trim_diagnostics(assembled.output, work_dir);
        return done(b);
      }
    }
    stage_start = std::chrono::steady_clock::now();
    const RunResult elf = read_elf(object);  // one readelf for both checks
    const bool inspected = elf.exit_code == 0 && !elf.output_truncated;  // else the sections' check says so, once
    std::vector<std::string> bad = inspected ? forbidden_undefined(elf, forbidden_calls(a.name)) : std::vector<std::string>();
    const std::vector<std::string> sections = forbidden_in_sections(elf);
    b.check_seconds += since(stage_start);
    bad.insert(bad.end(), sections.begin(), sections.end());
    if (!bad.empty()) {
      b.stage = "symbols";
      b.message = file + " uses what an exercise may not:\n";
      for (const std::string& s : bad) b.message += "  - " + s + "\n";
      return done(b);
    }
    objects.push_back(object);
  }
  std::vector<std::string> cmd = {t.compiler};
  cmd.insert(cmd.end(), t.link_flags.begin(), t.link_flags.end());
  cmd.insert(cmd.end(), {"-o", (fs::path(work_dir) / "harness").string()});
  cmd.insert(cmd.end(), objects.begin(), objects.end());
  cmd.push_back(t.harness_main_library);  // main first: it pulls in the adapters
  cmd.push_back(t.harness_library(a.stem));
  cmd.insert(cmd.end(), t.link_libraries.begin(), t.link_libraries.end());
  const auto link_start = std::chrono::steady_clock::now();
  const RunResult r = run_sandboxed(cmd, "", work_dir, compiling);
  b.link_seconds = since(link_start);
  if (r.exit_code != 0) {
    b.stage = "link";
    b.message = trim_diagnostics(r.output, work_dir);
    if (b.message.find("undefined reference") != std::string::npos)
      b.message = explain_undefined(b.message, a.stem + ".hpp");
    return done(b);
  }
  keep_build(a, sources, conditions, work_dir);  // before any case has run it
  return done(finish_build(work_dir, b));
}

}  // namespace dynlab::grader
