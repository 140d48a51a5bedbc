// A test binary's own folder under the system's temporary folder, for what its tests write:
// named PREFIX-PID, made at once, and removed with everything in it when the object is destroyed
// (a static one: when the binary exits), so that a passing run leaves nothing in /tmp. Header
// only, with no Catch2 or lib dependency, so that any room's test binary can include it (lib's,
// the figures generator's, the autograder's).
//
// Example: fs::path out_dir() {
//            static const dynlab::test::OwnFolder dir("dynlab-figures-test");
//            return dir.path;
//          }
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace dynlab::test {

struct OwnFolder {
  const std::filesystem::path path;  ///< <temp>/PREFIX-PID, there while the object lives

  explicit OwnFolder(const std::string& prefix)
      : path(std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~OwnFolder() {
    std::error_code ec;  // nothing to report at exit: a folder already gone is what we want
    std::filesystem::remove_all(path, ec);
  }
  OwnFolder(const OwnFolder&) = delete;
  OwnFolder& operator=(const OwnFolder&) = delete;
};

}  // namespace dynlab::test
