// The folder of a suite fixture (cmake/DynlabTestFixtures.cmake): an expensive output made once
// per ctest run by the fixture's setup test and read by every test tagged with its name.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace dynlab::test {

/// Where the fixture `name` is, when ctest ran its setup for this test: ctest lists the folders
/// of the fixtures a test requires in DYNLAB_TEST_FIXTURES (separated by ':'). Empty when the test
/// runs alone, outside ctest, or does not require that fixture: then it makes the output itself,
/// and never reads a folder an earlier run left.
inline std::filesystem::path fixture_folder(const std::string& name) {
  const char* list = std::getenv("DYNLAB_TEST_FIXTURES");
  std::string folders = list ? list : "";
  for (std::size_t start = 0; start < folders.size();) {
    const std::size_t end = std::min(folders.find(':', start), folders.size());
    const std::filesystem::path folder = folders.substr(start, end - start);
    if (folder.filename() == name) return folder;
    start = end + 1;
  }
  return {};
}

/// The fixture's folder, empty, for its setup to write into: a new folder, or the one an earlier
/// setup made (it holds the marker file); any other folder there is not ours and is refused.
inline std::filesystem::path fresh_fixture_folder(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fixture_folder(name);
  INFO("the setup of "
       << name << " runs under ctest, which names its folder (cmake/DynlabTestFixtures.cmake)");
  REQUIRE_FALSE(dir.empty());
  const fs::path marker = dir / ".dynlab-test-fixture";
  if (fs::exists(dir)) {
    INFO(dir.string() << " exists and was not made by a fixture's setup");
    REQUIRE(fs::exists(marker));
    fs::remove_all(dir);
  }
  fs::create_directories(dir);
  std::ofstream(marker) << name << "\n";
  return dir;
}

/// A file's bytes ("" if it cannot be read).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Writes `bytes` to `path` through a temporary beside it: a reader never sees half a file.
inline void write_file_atomically(const std::filesystem::path& path, const std::string& bytes) {
  const std::filesystem::path part = path.string() + ".part";
  {
    std::ofstream out(part, std::ios::binary);
    out << bytes;
    REQUIRE(out.good());
  }
  std::filesystem::rename(part, path);
}

}  // namespace dynlab::test
