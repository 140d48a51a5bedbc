// grade package --gradescope: the zip is unpacked into a temporary root that stands for
// Gradescope's /autograder (DYNLAB_AUTOGRADER_ROOT), setup.sh builds the grader there from the
// zip's sources alone, and run_autograder grades a submission into results/results.json, which
// must hold only what Gradescope's specification documents, with its visibility values.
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

#include "run_support.hpp"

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
    setup_status = shell("bash " + (root / "source" / "setup.sh").string(), root, &setup_log);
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
    }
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

TEST_CASE("gradescope: an unknown assignment is refused with exit code 2", "[gradescope]") {
  const auto r = run("grade", "package --gradescope no-such-thing --out /tmp/dynlab-never.zip");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no-such-thing"));
  CHECK_FALSE(fs::exists("/tmp/dynlab-never.zip"));
}
