#include "dynlab/grader/gradescope_package.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/ethics_assignment.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// Folders no package holds, wherever they are: tests, sample submissions, builds, version control.
bool left_out(const std::string& name) {
  return name == "tests" || name == "samples" || name == ".git" || name.rfind("build", 0) == 0 ||
         name == "gradescope" || name == "prairielearn";
}

/// Under autograder/cases and autograder/fingerprints only the packaged assignment's folder, and
/// under solutions/ only its model answer: a package never carries another assignment's answer.
bool other_assignment(const fs::path& relative, const std::string& assignment) {
  const auto first = relative.begin();
  if (first == relative.end()) return false;
  auto second = std::next(first);
  if (second == relative.end()) return false;
  if (*first == "solutions") return std::next(second) != relative.end() && *second != assignment;
  if (*first != "autograder" || (*second != "cases" && *second != "fingerprints")) return false;
  auto third = std::next(second);
  return third != relative.end() && *third != assignment;
}

void collect(const fs::path& root, const fs::path& folder, const std::string& assignment,
             std::vector<std::string>& out) {
  for (const fs::directory_entry& e : fs::directory_iterator(root / folder)) {
    const fs::path relative = folder / e.path().filename();
    if (e.is_directory()) {
      if (!left_out(e.path().filename().string()) && !other_assignment(relative, assignment))
        collect(root, relative, assignment, out);
    } else if (e.is_regular_file() && !other_assignment(relative, assignment)) {
      out.push_back(relative.string());
    }
  }
}

/// A template of autograder/gradescope with @ASSIGNMENT@ and @ROOMS@ filled in.
std::string filled(const std::string& text, const std::string& assignment, const std::string& rooms) {
  std::string out = text;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"@ASSIGNMENT@", assignment}, {"@ROOMS@", rooms}})
    for (std::size_t at; (at = out.find(key)) != std::string::npos;) out.replace(at, key.size(), value);
  return out;
}

void copy_into(const std::string& staging, const std::string& relative, const std::string& contents, mode_t mode) {
  const fs::path dest = fs::path(staging) / relative;
  fs::create_directories(dest.parent_path());
  write_file_atomically(dest.string(), contents);
  ::chmod(dest.c_str(), mode);
}

/// zip -r of the staging folder into out_zip, through the support layer's atomic write.
void zip_folder(const std::string& staging, const std::string& out_zip) {
  Limits limits;
  limits.drop_privileges = false;
  limits.cpu_seconds = 120;
  limits.wall_seconds = 300;
  limits.memory_bytes = std::size_t(2) << 30;
  limits.file_bytes = std::size_t(1) << 30;
  write_file_atomically_with(fs::absolute(out_zip).string(), [&](const std::string& temp) {
    fs::remove(temp);  // zip adds to an existing archive: start from none
    const RunResult r = run_sandboxed({"/usr/bin/zip", "-q", "-r", "-X", temp, "."}, "", staging, limits);
    if (r.exit_code != 0) throw std::runtime_error("zip failed (" + r.describe() + "): " + r.output.substr(0, 400));
  });
}

}  // namespace

std::string source_tree() {
  const fs::path root = fs::path(toolchain().exercises_dir).parent_path();
  std::error_code ec;
  const bool whole = fs::exists(root / "CMakeLists.txt", ec) && fs::is_directory(root / "autograder" / "gradescope", ec);
  return whole ? root.string() : std::string();
}

std::vector<std::string> package_rooms(const std::string& assignment) {
  std::vector<std::string> rooms = {"lib", "tools", "figures", "exercises", "solutions"};
  if (assignment == "ethics") rooms.push_back("ethics");
  rooms.push_back("autograder");
  return rooms;
}

std::vector<std::string> package_sources(const std::string& source_dir, const std::string& assignment) {
  std::vector<std::string> files = {"CMakeLists.txt", "LICENSE"};  // the licence travels with the sources
  const fs::path root(source_dir);
  collect(root, "cmake", assignment, files);
  for (const std::string& room : package_rooms(assignment)) collect(root, room, assignment, files);
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

/// A course system's package: the sources at the zip's root, beside its scripts, templates under
/// autograder/ with the assignment and the rooms filled in (both systems share gradescope/setup.sh).
struct PackageKind {
  const char* system;     ///< for messages: "Gradescope"
  const char* templates;  ///< the folder under autograder/
  struct Script {
    std::string folder, file;  ///< the template: autograder/<folder>/<file>
    mode_t mode;
  };
  std::vector<Script> scripts;
};

std::size_t write_package(const PackageKind& kind, const std::string& assignment, const std::string& out_zip,
                          const std::string& source_dir) {
  if (assignment != "ethics" || !ethics_available()) find_assignment(assignment);  // throws when unknown
  if (source_dir.empty())
    throw std::runtime_error(std::string("a ") + kind.system + " package is built from the dynlab sources: run the "
                             "grade of a build of the repository, not the student bundle's");
  std::string rooms;
  for (const std::string& room : package_rooms(assignment)) rooms += (rooms.empty() ? "" : ";") + room;
  const std::string staging = make_scratch_dir(std::string("dynlab-") + kind.templates, false);
  try {
    const std::vector<std::string> sources = package_sources(source_dir, assignment);
    for (const std::string& f : sources) {
      const fs::path from = fs::path(source_dir) / f;
      const bool executable = (fs::status(from).permissions() & fs::perms::owner_exec) != fs::perms::none;
      copy_into(staging, f, read_file(from.string()), executable ? 0755 : 0644);
    }
    for (const PackageKind::Script& script : kind.scripts) {
      const std::string text = read_file((fs::path(source_dir) / "autograder" / script.folder / script.file).string());
      copy_into(staging, script.file, filled(text, assignment, rooms), script.mode);
    }
    zip_folder(staging, out_zip);
    remove_tree(staging);
    return sources.size() + kind.scripts.size();
  } catch (...) {
    remove_tree(staging);
    throw;
  }
}

}  // namespace

std::size_t write_gradescope_package(const std::string& assignment, const std::string& out_zip,
                                     const std::string& source_dir) {
  // Gradescope unpacks the zip into /autograder/source: the sources sit at the zip's root, beside
  // the two scripts.
  const PackageKind gradescope{"Gradescope", "gradescope", {{"gradescope", "setup.sh", 0755}, {"gradescope", "run_autograder", 0755}}};
  return write_package(gradescope, assignment, out_zip, source_dir);
}

std::size_t write_prairielearn_package(const std::string& assignment, const std::string& out_zip,
                                       const std::string& source_dir) {
  // The Dockerfile copies the zip's contents to /autograder/source and runs the same setup.sh
  // there; run.sh is the external grader's entry point.
  const PackageKind prairielearn{"PrairieLearn",
                                 "prairielearn",
                                 {{"gradescope", "setup.sh", 0755},
                                  {"prairielearn", "Dockerfile", 0644},
                                  {"prairielearn", "run.sh", 0755},
                                  {"prairielearn", "info.json", 0644}}};
  return write_package(prairielearn, assignment, out_zip, source_dir);
}

}  // namespace dynlab::grader
