// What a student reads at once must not hold a hidden case's values: Gradescope's and
// PrairieLearn's top-level output name a failed hidden case and withhold its reason and values
// (Gradescope shows those tests only after the due date); the instructor's terminal shows them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/util/files.hpp"

namespace {

using namespace dynlab::grader;

/// One visible and one hidden case of rne failing, each with values no other text holds.
GradeResult two_failures() {
  GradeResult g;
  g.assignment = "newton-euler";
  g.title = "The iterative Newton-Euler formulation";
  g.build.ok = true;
  g.max_score = 2;
  for (const char* set : {"visible", "hidden"}) {
    CaseResult c;
    c.id = std::string(set) + "-case-7";
    c.function = "rne";
    c.set = set;
    c.max_score = 1;
    const bool hidden = c.set == "hidden";
    c.reason = hidden ? "1 of 1 outputs wrong: the case at q = (0.4242, 1.3131)" : "1 of 1 outputs wrong";
    c.details = hidden ? "τ₁ (tau): expected 31.6399, got 27.1828" : "τ₁ (tau): expected 11.1111, got 22.2222";
    g.cases.push_back(c);
  }
  return g;
}

}  // namespace

TEST_CASE("the summaries a student reads at once withhold a hidden case's values", "[report][hidden]") {
  const GradeResult g = two_failures();
  const std::string instructor = terminal_summary(g, false);
  CHECK_THAT(instructor, Catch::Contains("0.4242"));  // the instructor's terminal shows every case

  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "dynlab-summary-hidden-test";
  fs::remove_all(dir);
  std::vector<std::string> read_at_once;
  for (ResultsFormat format : {ResultsFormat::gradescope, ResultsFormat::prairielearn}) {
    write_reports(g, dir.string(), format);
    const auto results = nlohmann::json::parse(dynlab::read_file((dir / "results.json").string()));
    read_at_once.push_back(results.at("output").get<std::string>());
    if (format == ResultsFormat::prairielearn)  // PrairieLearn shows every test at once
      for (const auto& t : results.at("tests")) read_at_once.push_back(t.dump());
  }
  fs::remove_all(dir);
  REQUIRE(read_at_once.size() == 4);
  for (const std::string& student : {read_at_once[0], read_at_once[1]}) {
    INFO(student);
    CHECK_THAT(student, !Catch::Contains("0.4242"));
    CHECK_THAT(student, !Catch::Contains("hidden-case-7"));
    CHECK_THAT(student, Catch::Contains("a hidden case failed"));
    CHECK_THAT(student, Catch::Contains("1 of 1 outputs wrong"));  // the visible case is in full
  }
  for (std::size_t k = 2; k < read_at_once.size(); ++k) {
    INFO(read_at_once[k]);
    CHECK_THAT(read_at_once[k], !Catch::Contains("0.4242"));
    CHECK_THAT(read_at_once[k], !Catch::Contains("31.6399"));
  }
}
