// The known mistakes' builds that the build kept (build/variant-builds, each with its stamp): a
// grading takes them instead of compiling the variants again, but only while the stamp is that of
// the current model answer, change and toolchain; a stale or missing one is built again (issue 20).
// The harnesses are linked with gold where binutils has it. And the batch's own scratch (its shared
// pictures folder) is gone even when the batch is killed.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/build_stamp.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/util/files.hpp"
#include "test_paths.hpp"

using namespace dynlab::grader;
namespace fs = std::filesystem;

namespace {

Limits test_limits() {
  Limits limits;
  limits.drop_privileges = false;
  return limits;
}

bool inside(const std::string& path, const std::string& folder) { return path.rfind(folder + "/", 0) == 0; }

/// The outputs the build stored for a variant on a case (build/variant-outputs), or null.
json stored_outputs(const json& file, const std::string& variant, const Case& c) {
  for (const json& o : file["outputs"])
    if (o["variant"] == variant && o["function"] == c.function && o["case"] == c.id) return o["outputs"];
  return json();
}

bool names(const std::vector<const Fingerprint*>& found, const std::string& variant) {
  for (const Fingerprint* f : found)
    if (f->name == variant) return true;
  return false;
}

}  // namespace

TEST_CASE("a variant build's stamp changes with its source, its compile's inputs and their times", "[kept-variants]") {
  const Assignment& a = find_assignment("lagrange");
  const std::string file = a.files().front();
  const ScratchDir build("dynlab-stamp-build"), elsewhere("dynlab-stamp-header");
  const std::string header = elsewhere.path + "/read.hpp";
  dynlab::write_file_atomically(header, "// a header the compile read\n");
  // gcc's list as -MD writes it: the object, its own source (the copy in the build), then the rest.
  dynlab::write_file_atomically(build.path + "/" + file + ".d", build.path + "/" + file + ".o: " + build.path + "/" +
                                                                    file + " \\\n " + header + "\n");
  const std::map<std::string, std::string> sources = {{file, "int answer() { return 42; }\n"}};
  const std::string stamp = build_stamp(a, sources, build.path);
  CHECK(build_stamp(a, sources, build.path) == stamp);
  CHECK(stamp.find(header) != std::string::npos);
  SECTION("another source") {
    CHECK(build_stamp(a, {{file, "int answer() { return 43; }\n"}}, build.path) != stamp);
  }
  SECTION("a header it read, changed") {
    dynlab::write_file_atomically(header, "// a header the compile read, changed\n");
    CHECK(build_stamp(a, sources, build.path) != stamp);
  }
  SECTION("a header it read, touched only") {
    fs::last_write_time(header, fs::last_write_time(header) + std::chrono::seconds(1));
    CHECK(build_stamp(a, sources, build.path) != stamp);
  }
  SECTION("no dependency list") {
    fs::remove(build.path + "/" + file + ".d");
    CHECK(build_stamp(a, sources, build.path) != stamp);
  }
}

TEST_CASE("a new cache takes the build's kept variant builds, compiling none", "[kept-variants]") {
  const Assignment& a = find_assignment("lagrange");
  REQUIRE(fs::is_directory(kept_variant_builds(a)));
  FingerprintCache cache(a, test_limits());
  for (const Fingerprint& f : fingerprints(a)) {
    const BuildResult* b = cache.build_of(f.name);
    REQUIRE(b);
    INFO(f.name << ": " << b->message);
    CHECK(b->ok);
    CHECK(inside(b->binary, kept_variant_builds(a)));
  }
  CHECK(cache.builds_taken() == fingerprints(a).size());
}

TEST_CASE("a stale or missing kept variant build is never used: it is built again", "[kept-variants]") {
  const Assignment& a = find_assignment("lagrange");
  const std::vector<Fingerprint> variants = fingerprints(a);
  REQUIRE(variants.size() >= 4);
  const std::string first = variants[0].name, second = variants[1].name, third = variants[2].name,
                    fourth = variants[3].name;
  // A copy of the kept builds in which the first two variants' folders are swapped (each holds
  // the other's harness and stamp: stale for the current change) and the third has no stamp.
  const ScratchDir copy("dynlab-kept-copy");
  fs::copy(kept_variant_builds(a), copy.path, fs::copy_options::recursive);
  fs::rename(copy.path + "/" + first, copy.path + "/swap");
  fs::rename(copy.path + "/" + second, copy.path + "/" + first);
  fs::rename(copy.path + "/swap", copy.path + "/" + second);
  REQUIRE(fs::remove(copy.path + "/" + third + "/" + build_stamp_file));

  SECTION("use_builds: the stale and the unstamped builds are no builds") {
    FingerprintCache strict(a, test_limits());
    strict.use_builds(copy.path);
    CHECK_FALSE(strict.build_of(first)->ok);
    CHECK_THAT(strict.build_of(first)->message, Catch::Contains("another model answer, change or toolchain"));
    CHECK_FALSE(strict.build_of(second)->ok);
    CHECK_FALSE(strict.build_of(third)->ok);
    CHECK(strict.build_of(fourth)->ok);
    CHECK(strict.builds_taken() == variants.size() - 3);
  }
  SECTION("prefer_builds: they are built again, the current ones taken") {
    FingerprintCache preferring(a, test_limits());
    preferring.prefer_builds(copy.path);
    for (const std::string& rebuilt : {first, second, third}) {
      INFO(rebuilt);
      REQUIRE(preferring.build_of(rebuilt)->ok);
      CHECK_FALSE(inside(preferring.build_of(rebuilt)->binary, copy.path));
    }
    CHECK(inside(preferring.build_of(fourth)->binary, copy.path));
    CHECK(preferring.builds_taken() == variants.size() - 3);
    // Each rebuilt variant is diagnosed as itself on a case where the first two differ: the
    // outputs the build stored for it match it and not the variant whose build its folder held.
    const json stored = json::parse(dynlab::read_file(std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/" + a.name +
                                                      ".visible.json"));
    const CaseSet visible = read_cases(toolchain().cases_dir + "/" + a.name + "/visible.xml");
    preferring.prepare({visible});  // one case server per variant, not one run per case
    FingerprintCache from_file(a, test_limits());
    from_file.load(std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/" + a.name + ".visible.json");
    int told_apart = 0;
    for (const Case& c : visible.cases) {
      const json outputs = stored_outputs(stored, first, c);
      if (outputs.is_null()) continue;
      const auto by_file = from_file.matches(c, outputs);
      if (!names(by_file, first) || names(by_file, second)) continue;  // the two agree on this case
      ++told_apart;
      const auto found = preferring.matches(c, outputs);
      CHECK(names(found, first));
      CHECK_FALSE(names(found, second));
    }
    CHECK(told_apart > 0);
  }
}

TEST_CASE("a batch killed with SIGKILL leaves no pictures folder and no scratch behind", "[kept-variants]") {
  const std::string tag = std::to_string(::getpid());
  const fs::path cls = fs::temp_directory_path() / ("dynlab-kept-test-class-" + tag),
                 out = fs::temp_directory_path() / ("dynlab-kept-test-out-" + tag),
                 tmp = fs::temp_directory_path() / ("dynlab-kept-test-tmp-" + tag);
  for (const fs::path& p : {cls, out, tmp}) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  for (const char* student : {"ann", "ben", "cy"}) {
    fs::create_directories(cls / student);
    fs::copy_file(toolchain().solutions_dir + "/statics/statics.cpp", cls / student / "statics.cpp");
  }
  // The batch's folders in its TMPDIR: its pictures folder, and its grading processes' scratch
  // (dynlab-build-*, dynlab-case-*, ...), all announced to the batch's guard.
  const auto folders = [&](const char* prefix) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tmp, ec)) n += e.path().filename().string().rfind(prefix, 0) == 0;
    return n;
  };
  const auto pictures_folders = [&] { return folders("dynlab-pictures"); };
  const std::string cmd = "exec " + std::string(DYNLAB_BINARY_DIR) + "/bin/grade --batch " + cls.string() +
                          " --assignment statics --cases visible --quiet --out " + out.string() + " --variant-outputs " +
                          DYNLAB_BINARY_DIR + "/variant-outputs/statics.visible.json";
  // Killed the moment its folder appears (the guard is told the name before the folder is made:
  // issue 20's window, hit by this kill in 1 of 2 runs before, is closed), and when under way.
  for (const int delay_ms : {0, 500}) {
    INFO("killed " << delay_ms << " ms after the folder appeared");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      ::setpgid(0, 0);
      ::setenv("TMPDIR", tmp.c_str(), 1);
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto start = std::chrono::steady_clock::now();
    while (pictures_folders() == 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(-pid, SIGKILL);  // the batch and its grading processes, as a crash or the OOM killer would
    ::waitpid(pid, nullptr, 0);
    REQUIRE(pictures_folders() <= 1);
    const auto killed = std::chrono::steady_clock::now();
    while (folders("dynlab-") > 0 && std::chrono::steady_clock::now() - killed < std::chrono::seconds(30))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(pictures_folders() == 0);
    CHECK(folders("dynlab-") == 0);  // nor any grading process's scratch
  }
  for (const fs::path& p : {cls, out, tmp}) fs::remove_all(p);
}

TEST_CASE("a harness is linked with gold where binutils has it", "[kept-variants]") {
  // The build's own kept builds were linked by the grader as every submission is.
  const Assignment& a = find_assignment("lagrange");
  const std::string harness = kept_variant_builds(a) + "/" + fingerprints(a).front().name + "/harness";
  REQUIRE(fs::is_regular_file(harness));
  const ScratchDir dir("dynlab-gold-check");
  const RunResult sections = run_sandboxed({"/usr/bin/readelf", "-SW", harness}, "", dir.path, test_limits());
  REQUIRE(sections.exit_code == 0);
  const bool gold = fs::exists("/usr/bin/ld.gold");
  CHECK((toolchain().link_flags == std::vector<std::string>{"-fuse-ld=gold"}) == gold);
  CHECK((sections.output.find(".note.gnu.gold-version") != std::string::npos) == gold);
}
