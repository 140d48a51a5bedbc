#include "dynlab/grader/build_stamp.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <set>

#include "dynlab/grader/build.hpp"
#include "dynlab/model/robot_file.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// "<path> <bytes> <modified, ns>" of a file as it is now ("<path> missing" when it is not there).
std::string file_line(const std::string& path) {
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  if (ec) return path + " missing";
  const auto modified = fs::last_write_time(path, ec);
  if (ec) return path + " missing";
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(modified.time_since_epoch()).count();
  return fmt::format("{} {} {}", path, bytes, ns);
}

/// Every file outside build_dir that the build read: the compiles' -MD lists (less each one's own
/// source, the copy in build_dir), the precompiled header, the link's archives, the compiler and
/// linker, and the shipped models (their copy lies beside the harness).
std::set<std::string> inputs(const Assignment& a, const std::string& build_dir) {
  const Toolchain& t = toolchain();
  std::set<std::string> files;
  for (const std::string& file : a.files()) {
    const std::string deps = (fs::path(build_dir) / (file + ".d")).string();
    std::error_code ec;
    if (!fs::is_regular_file(deps, ec)) {
      files.insert(deps);  // recorded as missing: a build without its list is never current
      continue;
    }
    const std::vector<std::string> read = compile_dependencies(deps);
    files.insert(read.begin() + (read.empty() ? 0 : 1), read.end());
  }
  if (!t.precompiled_header.empty()) files.insert(t.precompiled_header + ".gch");
  files.insert(t.harness_main_library);
  files.insert(t.harness_library(a.stem));
  for (const std::string& l : t.link_libraries)
    if (!l.empty() && l[0] == '/') files.insert(l);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(models_dir(), ec))  // copied beside the harness
    if (entry.path().extension() == ".xml") files.insert(entry.path().string());
  const fs::path compiler = fs::canonical(t.compiler, ec);
  files.insert(ec ? t.compiler : compiler.string());
  const fs::path gold = fs::canonical("/usr/bin/ld.gold", ec);
  if (!t.link_flags.empty() && !ec) files.insert(gold.string());
  return files;
}

}  // namespace

std::string build_recipe(const Assignment& a, const std::map<std::string, std::string>& sources) {
  const Toolchain& t = toolchain();
  std::string recipe = "dynlab kept build, stamp 2\nassignment " + a.name + "\ncompiler " + t.compiler + "\n";
  for (const std::string& f : t.compile_flags) recipe += "flag " + f + "\n";
  for (const std::string& d : t.include_dirs) recipe += "include " + d + "\n";
  recipe += "precompiled " + t.precompiled_header + "\n";
  for (const std::string& l : t.link_libraries) recipe += "link " + l + "\n";
  for (const std::string& f : t.link_flags) recipe += "link flag " + f + "\n";
  for (const auto& [file, text] : sources) recipe += fmt::format("source {} {} bytes\n{}\n", file, text.size(), text);
  return recipe;
}

std::string build_stamp(const Assignment& a, const std::map<std::string, std::string>& sources,
                        const std::string& build_dir) {
  std::string stamp = build_recipe(a, sources);
  for (const std::string& file : inputs(a, build_dir)) stamp += "input " + file_line(file) + "\n";
  return stamp;
}

}  // namespace dynlab::grader
