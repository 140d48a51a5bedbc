// grade package --prairielearn: the zip's Dockerfile builds a Debian 12 image with the Gradescope
// package's setup.sh, and its run.sh is PrairieLearn's entry point. The image is not built here
// (the Gradescope test builds the same setup.sh end to end): run.sh, taken from the unpacked zip,
// runs against this build's grader in a simulated /grade tree (DYNLAB_GRADE_ROOT,
// DYNLAB_GRADER_BUILD), with the submission in /grade/student and the results in
// /grade/results/results.json, which must be PrairieLearn's format.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/report.hpp"
#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// What in results.json PrairieLearn's external-grader format does not allow (empty: none).
std::vector<std::string> prairielearn_problems(const json& r) {
  static const std::set<std::string> top = {"gradable", "score", "message", "output", "tests", "images"};
  static const std::set<std::string> per_test = {"name", "description", "points", "max_points", "message", "output"};
  std::vector<std::string> problems;
  for (const auto& [key, value] : r.items())
    if (!top.count(key)) problems.push_back("unknown field " + key);
  if (!r.contains("gradable") || !r["gradable"].is_boolean()) problems.push_back("no boolean gradable");
  if (!r.contains("score") || !r["score"].is_number()) return problems.push_back("no numeric score"), problems;
  if (r["score"].get<double>() < 0 || r["score"].get<double>() > 1) problems.push_back("score outside 0-1");
  for (const char* text : {"message", "output"})
    if (r.contains(text) && !r[text].is_string()) problems.push_back(std::string(text) + " is not text");
  if (!r.contains("tests") || !r["tests"].is_array()) return problems.push_back("no tests array"), problems;
  for (const json& t : r["tests"]) {
    const std::string where = "test " + t.value("name", std::string("?"));
    for (const auto& [key, value] : t.items())
      if (!per_test.count(key)) problems.push_back(where + ": unknown field " + key);
    for (const char* field : {"name", "message", "output"})
      if (!t.contains(field) || !t[field].is_string()) problems.push_back(where + ": no text " + field);
    if (!t["points"].is_number() || !t["max_points"].is_number()) problems.push_back(where + ": points or max_points");
    else if (t["points"].get<double>() > t["max_points"].get<double>() + 1e-9) problems.push_back(where + ": points > max");
  }
  return problems;
}

/// score = the tests' points over their maximum (abs 1e-9 + rel 1e-12).
void check_score_is_the_tests_share(const json& r) {
  double points = 0, max_points = 0;
  for (const json& t : r["tests"]) {
    points += t["points"].get<double>();
    max_points += t["max_points"].get<double>();
  }
  REQUIRE(max_points > 0);
  const double expected = points / max_points;
  CHECK(std::abs(r["score"].get<double>() - expected) <= 1e-9 + 1e-12 * expected);
}

/// The package for statics, unpacked once, and a /grade tree beside it. The grader's build folder
/// as the image has it: this build's programs (bin/), and known-mistakes.json, here the known
/// mistakes' outputs on the visible cases as this build wrote them, so that a failing submission
/// is diagnosed from them (run.sh's --variant-outputs) instead of building every variant first.
struct Tree {
  fs::path dir, zip, package, grade, image_build;
  std::vector<std::string> listing;
  Tree() {
    dir = fs::temp_directory_path() / ("dynlab-prairielearn-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    zip = dir / "grader.zip";
    package = dir / "package";
    grade = dir / "grade";
    fs::create_directories(package);
    const auto r = run("grade", "package --prairielearn statics --out " + zip.string());
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    REQUIRE(shell("unzip -Z1 " + zip.string() + " >" + (dir / "listing").string()) == 0);
    std::istringstream lines(read(dir / "listing"));
    for (std::string line; std::getline(lines, line);) listing.push_back(line);
    REQUIRE(shell("unzip -q " + zip.string() + " -d " + package.string()) == 0);
    image_build = dir / "image-build";
    fs::create_directories(image_build);
    fs::create_directory_symlink(fs::path(DYNLAB_BINARY_DIR) / "bin", image_build / "bin");
    fs::copy_file(fs::path(DYNLAB_BINARY_DIR) / "variant-outputs" / "statics.visible.json",
                  image_build / "known-mistakes.json");
  }
  ~Tree() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  static int shell(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  bool listed(const std::string& name) const { return std::find(listing.begin(), listing.end(), name) != listing.end(); }
  /// PrairieLearn's run: the files in /grade/student, run.sh, /grade/results/results.json.
  json grade_files(const fs::path& files) const { return grade_files(files, image_build.string()); }
  json grade_files(const fs::path& files, const std::string& build) const {
    fs::remove_all(grade);
    fs::create_directories(grade / "student");
    for (const auto& e : fs::directory_iterator(files)) fs::copy(e.path(), grade / "student");
    const fs::path log = dir / "run.log";
    const int status = shell("DYNLAB_GRADE_ROOT=" + grade.string() + " DYNLAB_GRADER_BUILD=" + build + " " +
                             (package / "run.sh").string() + " >" + log.string() + " 2>&1");
    INFO(read(log));
    REQUIRE(status == 0);
    std::ifstream in(grade / "results" / "results.json");
    REQUIRE(in);
    return json::parse(in);
  }
};

}  // namespace

// One test case, one unpacked package: each grading runs the real build of a submission.
TEST_CASE("prairielearn: the package's run.sh grades a /grade tree into PrairieLearn's results", "[prairielearn]") {
  const Tree tree;
  {  // the Dockerfile, entry point and info.json at the root, beside the one model answer and setup.sh
    for (const char* name : {"Dockerfile", "run.sh", "setup.sh", "info.json", "CMakeLists.txt",
                             "autograder/cases/statics/hidden.xml", "solutions/statics/statics.cpp"}) {
      INFO(name);
      CHECK(tree.listed(name));
    }
    for (const std::string& name : tree.listing) {
      INFO(name);
      CHECK(name.find("cases/newton-euler") == std::string::npos);
      CHECK(name.rfind("autograder/prairielearn/", 0) != 0);  // the templates are not sources
      if (name.rfind("solutions/", 0) == 0 && name.find('/', 10) != std::string::npos)
        CHECK(name.rfind("solutions/statics/", 0) == 0);
    }
    const std::string dockerfile = read(tree.package / "Dockerfile");
    CHECK_THAT(dockerfile, Catch::Contains("\nFROM debian:12\n") && Catch::Contains("RUN bash /autograder/source/setup.sh") &&
                               !Catch::Contains("@ASSIGNMENT@"));
    const json info = json::parse(read(tree.package / "info.json"));
    const std::string entry = info["externalGradingOptions"]["entrypoint"];
    CHECK(entry == "/autograder/source/run.sh");  // where the Dockerfile's COPY puts the zip's run.sh
    CHECK(info["externalGradingOptions"]["image"] == "COURSE/dynlab-statics");
    CHECK((fs::status(tree.package / "run.sh").permissions() & fs::perms::owner_exec) != fs::perms::none);
    CHECK_THAT(read(tree.package / "run.sh"), Catch::Contains("--assignment statics") && !Catch::Contains("@ASSIGNMENT@"));
  }
  {  // the model answer: full marks, in PrairieLearn's format, report.html beside
    const json r = tree.grade_files(fs::path(DYNLAB_SOURCE_DIR) / "solutions" / "statics");
    for (const std::string& p : prairielearn_problems(r)) UNSCOPED_INFO(p);
    CHECK(prairielearn_problems(r).empty());
    CHECK(r["gradable"] == true);
    CHECK(r["score"].get<double>() == Approx(1.0).margin(1e-12));
    check_score_is_the_tests_share(r);
    CHECK(fs::exists(tree.grade / "results" / "report.html"));
  }
  {  // a known mistake: the terminal's feedback with its diagnosis; hidden cases keep their values
    const dynlab::grader::Assignment& statics = dynlab::grader::find_assignment("statics");
    const auto variants = dynlab::grader::fingerprints(statics);
    const auto variant = std::find_if(variants.begin(), variants.end(),
                                      [](const auto& f) { return f.name == "j-not-transpose"; });
    REQUIRE(variant != variants.end());
    const fs::path submission = tree.dir / "j-not-transpose";
    dynlab::grader::write_variant(statics, *variant, submission.string());
    const json r = tree.grade_files(submission);
    for (const std::string& p : prairielearn_problems(r)) UNSCOPED_INFO(p);
    CHECK(prairielearn_problems(r).empty());
    CHECK(r["gradable"] == true);
    CHECK(r["score"].get<double>() < 1);
    check_score_is_the_tests_share(r);
    CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("Likely mistake: " + variant->message) &&
                                                   !Catch::Contains("see the report"));
    int failed_visible = 0, failed_hidden = 0, diagnosed = 0;
    for (const json& t : r["tests"]) {
      INFO(t.dump());
      if (t["points"] == t["max_points"]) continue;
      const std::string output = t["output"];
      if (output.rfind("a hidden case", 0) == 0) {
        ++failed_hidden;
        CHECK(output.find("expected") == std::string::npos);
      } else {
        ++failed_visible;
        CHECK_THAT(output, Catch::Contains("expected"));
        diagnosed += output.find("Likely mistake: " + variant->message) != std::string::npos;
      }
    }
    CHECK(failed_visible > 0);
    CHECK(failed_hidden > 0);
    CHECK(diagnosed > 0);
  }
  {  // the grader cannot run: a results.json that says so and does not count the attempt
    const fs::path no_grader = tree.dir / "no-build";
    fs::create_directories(no_grader);
    const json r = tree.grade_files(fs::path(DYNLAB_SOURCE_DIR) / "exercises" / "statics", no_grader.string());
    CHECK(prairielearn_problems(r).empty());
    CHECK(r["gradable"] == false);
    CHECK_THAT(r["message"].get<std::string>(), Catch::Contains("could not grade"));
  }
}

TEST_CASE("prairielearn: a manually graded criterion is a 0 of 0 test that says so", "[prairielearn]") {
  dynlab::grader::GradeResult g;
  g.assignment = "ethics";
  g.title = "A reflection";
  dynlab::grader::CaseResult automatic, manual;
  automatic.function = "checks";
  automatic.id = "length";
  automatic.score = 1.5;
  automatic.max_score = 2;
  automatic.reason = "a little short";
  manual.function = "rubric";
  manual.id = "argument";
  manual.manual = true;
  manual.reason = "manual grading (4 points, by the instructor): the argument";
  g.cases = {automatic, manual};
  g.score = 1.5;
  g.max_score = 2;
  const json r = dynlab::grader::prairielearn_results(g);
  for (const std::string& p : prairielearn_problems(r)) UNSCOPED_INFO(p);
  CHECK(prairielearn_problems(r).empty());
  CHECK(r["score"].get<double>() == Approx(0.75).margin(1e-12));
  const json& m = r["tests"][1];
  CHECK(m["points"] == 0);
  CHECK(m["max_points"] == 0);
  CHECK_THAT(m["name"].get<std::string>(), Catch::Contains("manual grading"));
  CHECK(m["message"] != "correct");
}

TEST_CASE("prairielearn: package needs exactly one system, and refuses an unknown assignment", "[prairielearn]") {
  const auto both = run("grade", "package --gradescope statics --prairielearn statics --out /tmp/dynlab-never-pl.zip");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Catch::Contains("--prairielearn"));
  const auto unknown = run("grade", "package --prairielearn no-such-thing --out /tmp/dynlab-never-pl.zip");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("no-such-thing"));
  CHECK_FALSE(fs::exists("/tmp/dynlab-never-pl.zip"));
}
