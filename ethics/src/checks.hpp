// The automatic checks of a reflection, keyed by the rubric's check ids. Internal to the ethics
// library: grade() (grading.cpp) runs them; a test checks that every id the rubric format knows
// has one.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/grading.hpp"

namespace dynlab::ethics {

/// What every check looks at.
struct CheckInput {
  const Catalogue& catalogue;
  const Scenario& scenario;
  const Reflection& reflection;
  const GradeOptions& options;
};

/// One rubric check: its results (one or more) from the reflection, with the check's points.
using CheckFunction = std::function<std::vector<CheckResult>(const CheckInput& input, const AutomaticCheck* check)>;

/// answered, length, principles, safety.
const std::map<std::string, CheckFunction>& automatic_checks();

/// The questions (0-based) whose answer has no prose: empty, or only lists of words without a
/// sentence (the answered check's rule; the summary counts answers the same way).
std::vector<std::size_t> unanswered_questions(const Catalogue& catalogue, const Scenario& scenario,
                                              const Reflection& reflection);

/// Points as a report prints them: "4", "2.5", "1.33".
std::string format_points(double points);

}  // namespace dynlab::ethics
