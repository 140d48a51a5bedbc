// grade package --gradescope: the zip is unpacked into a temporary root that stands for
// Gradescope's /autograder (DYNLAB_AUTOGRADER_ROOT), setup.sh builds the grader there from the
// zip's sources alone, and run_autograder grades a submission into results/results.json, which
// must hold only what Gradescope's specification documents, with its visibility values, the
// terminal's feedback as markdown and the diagnosis ids as tags. The package carries only its own
// model answer, and setup.sh computes the known mistakes' outputs once. Apart from the one image:
// setup.sh on Ubuntu 22.04's CMake refuses with a sentence, and a report graded without OSMesa
// draws the robot in 2D.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

/// Runs a shell command with DYNLAB_AUTOGRADER_ROOT=root; its exit code, output in *out.
int shell(const std::string& command, const fs::path& root, std::string* out = nullptr) {
  const fs::path log = root.parent_path() / "shell.log";
  const std::string full = "DYNLAB_AUTOGRADER_ROOT=" + root.string() + " " + command + " >" + log.string() + " 2>&1";
  const int status = std::system(full.c_str());
  std::ifstream in(log);
  if (out) out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The -DDYNLAB_WERROR this build was configured with (from its CMakeCache.txt), for setup.sh:
/// with it the image's compiler calls are this build's, so ccache answers every one whose sources
/// are this build's, and a changed header costs one compile, not two.
std::string this_builds_werror() {
  std::ifstream cache(fs::path(DYNLAB_BINARY_DIR) / "CMakeCache.txt");
  for (std::string line; std::getline(cache, line);)
    if (line.rfind("DYNLAB_WERROR:BOOL=", 0) == 0) return "-DDYNLAB_WERROR=" + line.substr(19);
  return "";
}

/// The package for statics, unpacked and set up once for the whole test binary.
struct Image {
  fs::path dir, zip, root;
  std::vector<std::string> listing;
  int setup_status = -1;
  std::string setup_log;
  Image() {
    dir = fs::temp_directory_path() / ("dynlab-gradescope-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    root = dir / "autograder";
    zip = dir / "autograder.zip";
    fs::create_directories(root / "source");
    const auto r = run("grade", "package --gradescope statics --out " + zip.string());
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::string names;
    REQUIRE(shell("unzip -Z1 " + zip.string(), root, &names) == 0);
    std::istringstream lines(names);
    for (std::string line; std::getline(lines, line);) listing.push_back(line);
    // What Gradescope does: unzip into source/, copy run_autograder up, run setup.sh as root.
    REQUIRE(shell("unzip -q " + zip.string() + " -d " + (root / "source").string(), root) == 0);
    fs::copy_file(root / "source" / "run_autograder", root / "run_autograder");
    setup_status = shell("bash " + (root / "source" / "setup.sh").string() + " " + this_builds_werror(), root, &setup_log);
  }
  ~Image() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  /// Grades a copy of the folder's files as the submission (in a subfolder, as uploads often are).
  json grade(const fs::path& files, const std::string& environment = "") const {
    fs::remove_all(root / "submission");
    fs::remove_all(root / "results");
    fs::create_directories(root / "submission" / "upload");
    for (const auto& e : fs::directory_iterator(files)) fs::copy(e.path(), root / "submission" / "upload");
    std::string log;
    const int status = shell(environment + (root / "run_autograder").string(), root, &log);
    INFO(log);
    REQUIRE(status == 0);
    std::ifstream in(root / "results" / "results.json");
    REQUIRE(in);
    return json::parse(in);
  }
};

const Image& image() {
  static const Image i;
  return i;
}

bool listed(const std::string& name) {
  const auto& l = image().listing;
  return std::find(l.begin(), l.end(), name) != l.end();
}

/// What in results.json Gradescope's specification does not allow (empty: none).
std::vector<std::string> gradescope_problems(const json& r) {
  static const std::set<std::string> top = {"score", "execution_time", "output", "output_format",
                                            "test_output_format", "test_name_format", "visibility",
                                            "stdout_visibility", "extra_data", "tests", "leaderboard"};
  static const std::set<std::string> per_test = {"score", "max_score", "status", "name", "name_format", "number",
                                                 "output", "output_format", "tags", "visibility", "extra_data"};
  static const std::set<std::string> visibilities = {"hidden", "after_due_date", "after_published", "visible"};
  std::vector<std::string> problems;
  const auto check_visibility = [&](const json& o, const std::string& where) {
    if (o.contains("visibility") && !visibilities.count(o["visibility"].get<std::string>()))
      problems.push_back(where + ": visibility " + o["visibility"].dump());
  };
  for (const auto& [key, value] : r.items())
    if (!top.count(key)) problems.push_back("unknown field " + key);
  if (!r.contains("score") || !r["score"].is_number()) problems.push_back("no numeric score");
  if (r.contains("output") && !r["output"].is_string()) problems.push_back("output is not text");
  check_visibility(r, "top level");
  if (!r.contains("tests") || !r["tests"].is_array()) return problems.push_back("no tests array"), problems;
  for (const json& t : r["tests"]) {
    const std::string where = "test " + t.value("name", std::string("?"));
    for (const auto& [key, value] : t.items())
      if (!per_test.count(key)) problems.push_back(where + ": unknown field " + key);
    if (!t.contains("name") || !t["name"].is_string()) problems.push_back(where + ": no name");
    if (!t["score"].is_number() || !t["max_score"].is_number()) problems.push_back(where + ": score or max_score");
    else if (t["score"].get<double>() > t["max_score"].get<double>() + 1e-9) problems.push_back(where + ": score > max");
    if (t.contains("status") && t["status"] != "passed" && t["status"] != "failed")
      problems.push_back(where + ": status " + t["status"].dump());
    check_visibility(t, where);
  }
  return problems;
}

double total_max(const json& r) {
  double sum = 0;
  for (const json& t : r["tests"]) sum += t["max_score"].get<double>();
  return sum;
}

}  // namespace

// One test case, one process: the image is built once (catch_discover_tests runs each test
// case in a process of its own, and setup.sh's build takes minutes).
TEST_CASE("gradescope: the package unpacks, sets up and grades end to end", "[gradescope]") {
  {  // the zip holds the two scripts at its root and only this assignment's cases
    for (const char* name : {"setup.sh", "run_autograder", "CMakeLists.txt", "autograder/cases/statics/hidden.xml",
                             "autograder/cases/statics/visible.xml", "lib/include/dynlab/model/robot.hpp"}) {
      INFO(name);
      CHECK(listed(name));
    }
    for (const std::string& name : image().listing) {
      INFO(name);
      CHECK(name.find("/tests/") == std::string::npos);
      CHECK(name.find("samples/") == std::string::npos);
      CHECK(name.rfind("build", 0) != 0);
      CHECK(name.find("cases/newton-euler") == std::string::npos);
      CHECK(name.rfind("workbook/", 0) != 0);
      // the model answer of this assignment only (the others' would be readable to its students' graders)
      if (name.rfind("solutions/", 0) == 0 && name.find('/', 10) != std::string::npos)
        CHECK(name.rfind("solutions/statics/", 0) == 0);
    }
    CHECK(listed("solutions/statics/statics.cpp"));
    for (const char* script : {"setup.sh", "run_autograder"}) {
      const auto perms = fs::status(image().root / "source" / script).permissions();
      CHECK((perms & fs::perms::owner_exec) != fs::perms::none);
    }
    std::ifstream in(image().root / "run_autograder");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK_THAT(text, Catch::Contains("--assignment statics") && !Catch::Contains("@ASSIGNMENT@"));
  }
  {  // setup.sh builds the grader from the zip alone and closes the hidden cases
    INFO(image().setup_log);
    REQUIRE(image().setup_status == 0);
    CHECK(fs::exists(image().root / "source" / "build" / "bin" / "grade"));
    struct stat cases {}, headers {};
    REQUIRE(::stat((image().root / "source" / "autograder" / "cases").c_str(), &cases) == 0);
    REQUIRE(::stat((image().root / "source" / "lib" / "include").c_str(), &headers) == 0);
    CHECK((cases.st_mode & 077) == 0);        // nobody cannot even list them
    struct stat known {};  // the known mistakes' outputs on the hidden cases too
    REQUIRE(::stat((image().root / "source" / "build" / "known-mistakes.json").c_str(), &known) == 0);
    CHECK((known.st_mode & 077) == 0);
    CHECK((headers.st_mode & 005) == 005);    // the compiler, as nobody, reads the toolchain
  }
  {  // run_autograder grades the model answer, with and without bubblewrap
    for (const char* environment : {"", "DYNLAB_SANDBOX=plain "}) {
      INFO(environment);
      const json r = image().grade(fs::path(DYNLAB_SOURCE_DIR) / "solutions" / "statics", environment);
      for (const std::string& p : gradescope_problems(r)) UNSCOPED_INFO(p);
      CHECK(gradescope_problems(r).empty());
      CHECK(r["score"].get<double>() == Approx(total_max(r)).margin(1e-9));
      CHECK(r["score"].get<double>() > 0);
    }
  }
  {  // a known mistake: the terminal's feedback as markdown, and its diagnosis as tags
    const dynlab::grader::Assignment& statics = dynlab::grader::find_assignment("statics");
    const auto variants = dynlab::grader::fingerprints(statics);
    const auto variant = std::find_if(variants.begin(), variants.end(),
                                      [](const auto& f) { return f.name == "j-not-transpose"; });
    REQUIRE(variant != variants.end());
    const fs::path submission = image().dir / "j-not-transpose";
    dynlab::grader::write_variant(statics, *variant, submission.string());
    const json r = image().grade(submission);
    for (const std::string& p : gradescope_problems(r)) UNSCOPED_INFO(p);
    CHECK(gradescope_problems(r).empty());
    CHECK(r["output_format"] == "md");
    CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("Likely mistake: " + variant->message) &&
                                                   Catch::Contains("```text") && !Catch::Contains("see the report"));
    int diagnosed = 0;
    for (const json& t : r["tests"]) {
      INFO(t.dump());
      if (t["status"] == "passed") {
        CHECK_FALSE(t.contains("tags"));
        continue;
      }
      REQUIRE(t.contains("tags"));
      const auto tags = t["tags"].get<std::vector<std::string>>();
      CHECK(std::find(tags.begin(), tags.end(), "first-wrong:tau") != tags.end());
      diagnosed += std::find(tags.begin(), tags.end(), "mistake:j-not-transpose") != tags.end();
    }
    CHECK(diagnosed > 0);
  }
  {  // the unfinished stub gets zero, the hidden cases shown after the due date
    const json r = image().grade(fs::path(DYNLAB_SOURCE_DIR) / "exercises" / "statics");
    for (const std::string& p : gradescope_problems(r)) UNSCOPED_INFO(p);
    CHECK(gradescope_problems(r).empty());
    CHECK(r["score"].get<double>() == 0);
    int hidden = 0;
    for (const json& t : r["tests"]) {
      CHECK(t["status"] == "failed");
      hidden += t["visibility"] == "after_due_date";
    }
    CHECK(hidden > 0);
  }
}

TEST_CASE("gradescope: setup.sh refuses Ubuntu 22.04's CMake 3.22 with a sentence, before building", "[gradescope]") {
  const fs::path dir = fs::temp_directory_path() / ("dynlab-gradescope-2204-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path root = dir / "autograder", fake = dir / "ubuntu-22.04-bin", zip = dir / "autograder.zip";
  fs::create_directories(root / "source");
  fs::create_directories(fake);
  {  // the cmake of Ubuntu 22.04 (3.22.1): it answers --version, and anything else is a failure
    std::ofstream script(fake / "cmake");
    script << "#!/bin/sh\n[ \"$1\" = --version ] && { echo 'cmake version 3.22.1'; exit 0; }\n"
              "echo \"fake cmake 3.22 was asked to $*\"; exit 99\n";
  }
  fs::permissions(fake / "cmake", fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
  REQUIRE(run("grade", "package --gradescope statics --out " + zip.string()).exit_code == 0);
  REQUIRE(shell("unzip -q " + zip.string() + " -d " + (root / "source").string(), root) == 0);
  std::ifstream lists(fs::path(DYNLAB_SOURCE_DIR) / "CMakeLists.txt");
  std::string first_line;
  std::getline(lists, first_line);  // cmake_minimum_required(VERSION x.y): the version asked for
  const std::string needed = first_line.substr(first_line.find("VERSION ") + 8, first_line.find(')') - first_line.find("VERSION ") - 8);
  std::string log;
  const int status = shell("PATH=" + fake.string() + ":$PATH bash " + (root / "source" / "setup.sh").string(), root, &log);
  INFO(log);
  CHECK(status != 0);
  CHECK_THAT(log, Catch::Contains("CMake 3.22.1") && Catch::Contains("needs CMake " + needed + " or newer") &&
                      Catch::Contains("Ubuntu 24.04") && !Catch::Contains("fake cmake 3.22 was asked"));
  CHECK_FALSE(fs::exists(root / "source" / "build"));
  fs::remove_all(dir);
}

TEST_CASE("gradescope: without OSMesa the report draws the robot in 2D and says so", "[gradescope]") {
  // The known mistakes' outputs as the build wrote them: this test is about the picture, and a
  // grading given them builds no variant.
  const fs::path dir = fs::temp_directory_path() / ("dynlab-no-osmesa-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const dynlab::grader::Assignment& ne = dynlab::grader::find_assignment("newton-euler");
  const auto variants = dynlab::grader::fingerprints(ne);
  const auto variant = std::find_if(variants.begin(), variants.end(), [](const auto& f) { return f.name == "gravity-sign"; });
  REQUIRE(variant != variants.end());
  dynlab::grader::write_variant(ne, *variant, (dir / "submission").string());
  std::string log;
  const int status = shell("DYNLAB_RENDER3D=off " + std::string(DYNLAB_BINARY_DIR) +
                               "/bin/grade --assignment newton-euler --cases visible --quiet --variant-outputs " +
                               std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/newton-euler.visible.json --submission " +
                               (dir / "submission").string() + " --out " + (dir / "out").string(),
                           dir / "root", &log);
  INFO(log);
  REQUIRE(status == 0);
  std::ifstream in(dir / "out" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t note = html.find("the 3D renderer (OSMesa) is not available");
  REQUIRE(note != std::string::npos);
  const std::size_t picture = html.rfind("<img", note);
  REQUIRE(picture != std::string::npos);
  CHECK_THAT(html.substr(picture, 200), Catch::Contains("the robot at this case"));
  fs::remove_all(dir);
}

TEST_CASE("gradescope: an unknown assignment is refused with exit code 2", "[gradescope]") {
  const auto r = run("grade", "package --gradescope no-such-thing --out /tmp/dynlab-never.zip");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no-such-thing"));
  CHECK_FALSE(fs::exists("/tmp/dynlab-never.zip"));
}
