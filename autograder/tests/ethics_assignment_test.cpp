// The ethics assignment through the grader: automatic checks scored, the rubric left for manual
// grading (shown as 0 of 0 points with no status, "manual grading" in its name and output), an
// unreadable reflection a clear 0.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

json grade_reflection(const std::string& sample) {
  const std::string dir = "/tmp/dynlab-ethics-grade-" + sample;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(std::string(DYNLAB_SOURCE_DIR) + "/ethics/samples/" + sample + ".md", dir + "/reflection.md");
  const auto r = run("grade", "--assignment ethics --submission " + dir + " --json --out " + dir + "/out");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(dir + "/out/report.html"));
  fs::remove_all(dir);
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("ethics: a complete reflection scores its automatic checks, the rubric waits for the instructor",
          "[autograder][ethics]") {
  const json complete = grade_reflection("handover-complete");
  const json incomplete = grade_reflection("handover-incomplete");
  CHECK(complete["score"].get<double>() > incomplete["score"].get<double>());
  int manual = 0;
  for (const json& t : complete["tests"]) {
    if (t["output"].get<std::string>().find("manual grading") == std::string::npos) continue;
    ++manual;
    // Waiting for the instructor is not failing: no status, 0 of 0 points, the name says so.
    CHECK(t["score"].get<double>() == 0);
    CHECK(t["max_score"].get<double>() == 0);
    CHECK_FALSE(t.contains("status"));
    CHECK_THAT(t["name"].get<std::string>(), Catch::EndsWith("(manual grading)"));
  }
  CHECK(manual >= 4);  // the rubric's four criteria
}

TEST_CASE("ethics: a file that is not a reflection gets a clear zero", "[autograder][ethics]") {
  const std::string dir = "/tmp/dynlab-ethics-grade-bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/reflection.md") << "";
  const auto r = run("grade", "--assignment ethics --submission " + dir + " --json --out " + dir + "/out");
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["score"].get<double>() == 0);
  CHECK_THAT(j["output"].get<std::string>(), Catch::Contains("did not build (files)"));
  fs::remove_all(dir);
  CHECK_THAT(run("grade", "--list").out, Catch::Contains("ethics"));
}
