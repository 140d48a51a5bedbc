// The build cache (build_cache.hpp): a grading of byte-for-byte the same files takes the earlier
// build's harness, copied into its own work folder; a changed file, a stale stamp or other check
// conditions are built anew; an entry is never replaced; and a cache folder that is a link, a file
// or another user's is refused with exit code 2 (issue 20: the suite and a --force regrade compile
// each distinct submission once).
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <map>
#include <string>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/build_cache.hpp"
#include "dynlab/grader/build_stamp.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/util/files.hpp"
#include "run_support.hpp"

using namespace dynlab::grader;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// The model answer's files, as build_submission reads them.
std::map<std::string, std::string> model_answer(const Assignment& a) {
  std::map<std::string, std::string> sources;
  for (const std::string& file : a.files())
    sources[file] = dynlab::read_file(toolchain().solutions_dir + "/" + a.name + "/" + file);
  return sources;
}

/// Builds the files in a fresh submission folder and work folder; the result, its work folder kept
/// in *work (for the caller to look at) until the next call.
BuildResult build(const Assignment& a, const std::map<std::string, std::string>& sources) {
  static std::unique_ptr<ScratchDir> submission, work;
  submission = std::make_unique<ScratchDir>("dynlab-cache-submission");
  work = std::make_unique<ScratchDir>("dynlab-cache-work");
  for (const auto& [file, text] : sources) dynlab::write_file_atomically(submission->path + "/" + file, text);
  return build_submission(a, submission->path, work->path);
}

/// The cache's entries (its folders that are not a half-written one).
std::vector<fs::path> entries(const std::string& cache) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.path().filename().string().rfind(".new-", 0) != 0) out.push_back(e.path());
  return out;
}

/// statics' model answer and an empty build cache of this test's own, named for the process.
struct FreshCache {
  const Assignment& a = find_assignment("statics");
  const ScratchDir cache{"dynlab-build-cache"};
  const std::map<std::string, std::string> sources = model_answer(a);
  FreshCache() { set_build_cache_dir(cache.path); }
};

}  // namespace

TEST_CASE_METHOD(FreshCache, "the same files are built once: a second grading takes the cached harness, a changed byte is built anew",
          "[build-cache]") {
  const BuildResult first = build(a, sources);
  REQUIRE(first.ok);
  CHECK_FALSE(first.from_cache);
  REQUIRE(entries(cache.path).size() == 1);
  const fs::path entry = entries(cache.path).front();
  CHECK(dynlab::read_file((entry / build_stamp_file).string()) == build_stamp(a, sources, entry.string()));

  const BuildResult second = build(a, sources);
  REQUIRE(second.ok);
  CHECK(second.from_cache);
  CHECK(second.compile_seconds == 0);
  // A copy in the grading's own folder, with the models beside it: no case process reaches the cache.
  CHECK(second.binary != (entry / "harness").string());
  CHECK(fs::path(second.binary).parent_path() != entry);
  CHECK_FALSE(fs::equivalent(second.binary, entry / "harness"));
  CHECK(dynlab::read_file(second.binary, std::size_t(256) << 20) ==
        dynlab::read_file((entry / "harness").string(), std::size_t(256) << 20));
  CHECK(fs::is_directory(fs::path(second.binary).parent_path() / "models"));

  auto changed = sources;
  changed.begin()->second += "\n// one more line\n";
  const BuildResult third = build(a, changed);
  REQUIRE(third.ok);
  CHECK_FALSE(third.from_cache);
  CHECK(entries(cache.path).size() == 2);
}

TEST_CASE_METHOD(FreshCache, "a cached build whose stamp is not current, or made under other check conditions, is never taken",
          "[build-cache]") {
  REQUIRE(build(a, sources).ok);
  REQUIRE(entries(cache.path).size() == 1);
  const fs::path entry = entries(cache.path).front();
  {  // a header the build read changed since (its time in the stamp): built again, the entry kept
    const std::string stamp = dynlab::read_file((entry / build_stamp_file).string());
    const auto at = stamp.find("\ninput ");
    REQUIRE(at != std::string::npos);
    std::string stale = stamp;
    stale.insert(stamp.find(' ', at + 7), "-moved");  // the first input's path, as if another file
    dynlab::write_file_atomically((entry / build_stamp_file).string(), stale);
    const BuildResult again = build(a, sources);
    REQUIRE(again.ok);
    CHECK_FALSE(again.from_cache);
    CHECK(dynlab::read_file((entry / build_stamp_file).string()) == stale);  // never replaced
    dynlab::write_file_atomically((entry / build_stamp_file).string(), stamp);
    CHECK(build(a, sources).from_cache);
  }
  {  // other conditions (reads not confined: the assembly is checked too) are another entry
    const ScratchDir confined("dynlab-cache-work"), not_confined("dynlab-cache-work");
    const int taken = int(take_cached_build(a, sources, "reads confined", confined.path)) +
                      int(take_cached_build(a, sources, "reads not confined", not_confined.path));
    CHECK(taken == 1);  // the build's own conditions, whichever this machine has
  }
  {  // a harness replaced by a link in the cache is not followed
    fs::remove(entry / "harness");
    fs::create_symlink("/bin/true", entry / "harness");
    const BuildResult linked = build(a, sources);
    REQUIRE(linked.ok);
    CHECK_FALSE(linked.from_cache);
  }
}

TEST_CASE("grade --build-cache takes the build again and refuses a link, a file or another user's folder",
          "[build-cache]") {
  const ScratchDir dir("dynlab-build-cache-cli");
  const std::string cache = dir.path + "/cache", out = dir.path + "/out";
  const std::string args = "--assignment statics --solution --quiet --out " + out + " --build-cache ";
  for (int i = 0; i < 2; ++i) {
    const auto r = dynlab::test::run("grade", args + cache);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const json results = json::parse(dynlab::read_file(out + "/results.json"));
    CHECK(results["extra_data"]["build_from_cache"] == (i == 1));
    double max = 0;
    for (const json& t : results["tests"]) max += t["max_score"].get<double>();
    CHECK(results["score"].get<double>() == Approx(max).margin(1e-9));  // full marks, taken or built
  }
  struct stat st {};
  REQUIRE(::stat(cache.c_str(), &st) == 0);
  CHECK((st.st_mode & 077) == 0);  // made 0700: nobody else reads the harnesses
  fs::create_symlink(cache, dir.path + "/link");
  dynlab::write_file_atomically(dir.path + "/file", "not a folder\n");
  for (const std::string& bad : {dir.path + "/link", dir.path + "/file"}) {
    const auto r = dynlab::test::run("grade", args + bad);
    INFO(bad);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("the build cache " + bad));
  }
  if (::geteuid() == 0) {  // another user's folder (root can make one)
    const std::string theirs = dir.path + "/theirs";
    fs::create_directory(theirs);
    REQUIRE(::chown(theirs.c_str(), 65534, 65534) == 0);
    const auto r = dynlab::test::run("grade", args + theirs);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("belongs to another user"));
  }
  {  // the environment's folder is checked alike
    const char* suite = std::getenv("DYNLAB_GRADER_BUILD_CACHE");
    const std::string restore = suite ? suite : "";
    ::setenv("DYNLAB_GRADER_BUILD_CACHE", (dir.path + "/file").c_str(), 1);
    const auto r = dynlab::test::run("grade", "--assignment statics --solution --quiet --out " + out);
    restore.empty() ? ::unsetenv("DYNLAB_GRADER_BUILD_CACHE") : ::setenv("DYNLAB_GRADER_BUILD_CACHE", restore.c_str(), 1);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("the build cache " + dir.path + "/file is not a folder"));
  }
}
