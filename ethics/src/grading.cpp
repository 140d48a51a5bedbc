#include "dynlab/ethics/grading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "checks.hpp"

namespace dynlab::ethics {

GradeReport grade(const Catalogue& catalogue, const Scenario& scenario, const Reflection& reflection,
                  const GradeOptions& options) {
  const Rubric& rubric = catalogue.rubric;
  GradeReport report;
  report.scenario = scenario.id;
  report.title = scenario.title;
  report.student = reflection.student;
  report.questions = static_cast<int>(scenario.questions.size());
  report.answered = report.questions -
                    static_cast<int>(unanswered_questions(catalogue, scenario, reflection).size());
  const CheckInput input{catalogue, scenario, reflection, options};
  for (const AutomaticCheck& check : rubric.automatic) {
    const auto it = automatic_checks().find(check.id);
    if (it == automatic_checks().end()) throw std::logic_error("the rubric's check '" + check.id + "' has no grader");
    for (CheckResult& r : it->second(input, &check)) report.checks.push_back(std::move(r));
  }
  for (const RubricCriterion& c : rubric.criteria) {
    CheckResult r{"rubric " + c.id, "rubric", 0, static_cast<double>(c.max_points()), std::nullopt, ""};
    std::vector<std::string> levels;
    for (const RubricLevel& l : c.levels) levels.push_back(fmt::format("{} {}", l.name, l.points));
    r.message = fmt::format("{}: graded by the instructor ({})", c.title, fmt::join(levels, ", "));
    report.checks.push_back(r);
  }
  return report;
}

double GradeReport::automatic_points() const {
  double s = 0;
  for (const auto& c : checks)
    if (c.passed.has_value()) s += c.points;
  return s;
}
double GradeReport::automatic_max() const {
  double s = 0;
  for (const auto& c : checks)
    if (c.passed.has_value()) s += c.max;
  return s;
}
double GradeReport::manual_max() const {
  double s = 0;
  for (const auto& c : checks)
    if (!c.passed.has_value()) s += c.max;
  return s;
}

std::string GradeReport::json() const {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["student"] = student;
  j["file"] = file;
  j["questions"] = questions;
  j["answered"] = answered;
  j["automatic"] = {{"points", automatic_points()}, {"max", automatic_max()}};
  j["manual_max"] = manual_max();
  j["checks"] = nlohmann::json::array();
  for (const CheckResult& c : checks) {
    nlohmann::json x = {{"name", c.name},
                        {"category", c.category},
                        {"points", c.points},
                        {"max", c.max},
                        {"message", c.message}};
    x["passed"] = c.passed.has_value() ? nlohmann::json(*c.passed) : nlohmann::json(nullptr);
    x["graded_by"] = c.passed.has_value() ? "automatic" : "instructor";
    j["checks"].push_back(x);
  }
  return j.dump(2) + "\n";
}

std::string GradeReport::text(bool color) const {
  const auto paint = [&](const char* code, const std::string& s) {
    return color ? fmt::format("\033[{}m{}\033[0m", code, s) : s;
  };
  std::string s = fmt::format("{}: {}{}\n", scenario, title,
                              student.empty() ? "" : fmt::format(" (student: {})", student));
  if (!file.empty()) s += "file: " + file + "\n";
  s += fmt::format("questions answered: {} of {}\n", answered, questions);
  s += fmt::format("automatic checks: {} of {} points\n", format_points(automatic_points()),
                   format_points(automatic_max()));
  std::size_t width = 0;
  for (const auto& c : checks) width = std::max(width, c.name.size());
  for (const auto& c : checks) {
    if (!c.passed.has_value()) continue;
    const std::string mark = *c.passed ? paint("32", "pass") : paint("31", "FAIL");
    s += fmt::format("  {}  {:<{}}  {:>4}/{:<4} {}\n", mark, c.name, width, format_points(c.points),
                     format_points(c.max), c.message);
  }
  s += fmt::format("graded by the instructor with the rubric: {} points\n",
                   format_points(manual_max()));
  for (const auto& c : checks)
    if (!c.passed.has_value())
      s += fmt::format("  {:>2} points  {}\n", format_points(c.max), c.message);
  return s;
}

}  // namespace dynlab::ethics
