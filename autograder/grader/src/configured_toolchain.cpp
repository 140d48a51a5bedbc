// configured_toolchain: the one file that reads the generated grader_config.hpp. Its paths are this
// build tree's, so a compile that includes it is a ccache hit in no other tree (a clean clone, the
// Gradescope image's build of the zip). Kept this small, that miss costs a fraction of a second, not
// the 5.8 s of build.cpp, which read it before (issue 20).
#include "configured_toolchain.hpp"

#include <filesystem>
#include <sstream>
#include <string>

#include "grader_config.hpp"

namespace dynlab::grader {

namespace {

/// A CMake list (';'-separated) as its non-empty items.
std::vector<std::string> items_of(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ';');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace

Toolchain configured_toolchain() {
  Toolchain c;
  c.compiler = DYNLAB_GRADER_COMPILER;
  c.exercises_dir = DYNLAB_GRADER_EXERCISES_DIR;
  c.cases_dir = DYNLAB_GRADER_CASES_DIR;
  c.solutions_dir = DYNLAB_GRADER_SOLUTIONS_DIR;
  c.bin_dir = DYNLAB_GRADER_BIN_DIR;
  c.library_dir = DYNLAB_GRADER_LIBRARY_DIR;
  c.include_dirs = {c.exercises_dir + "/common", DYNLAB_GRADER_LIB_INCLUDE, DYNLAB_GRADER_HARNESS_INCLUDE};
  for (const char* d : {DYNLAB_GRADER_EIGEN_INCLUDE, DYNLAB_GRADER_JSON_INCLUDE})
    if (std::string(d) != "/usr/include") c.include_dirs.push_back(d);  // already searched, and -isystem would break #include_next
  c.compile_flags = items_of(DYNLAB_GRADER_COMPILE_FLAGS);
  std::error_code ec;
  if (std::filesystem::exists(std::string(DYNLAB_GRADER_PCH) + ".gch", ec)) c.precompiled_header = DYNLAB_GRADER_PCH;
  c.harness_main_library = c.library_dir + "/libdynlab_harness_main.a";
  c.dynamics_library = c.library_dir + "/libdynlab_dynamics.a";
  c.link_libraries = items_of(DYNLAB_GRADER_LINK_LIBRARIES);
  return c;
}

const char* configured_eigen_include() { return DYNLAB_GRADER_EIGEN_INCLUDE; }

}  // namespace dynlab::grader
