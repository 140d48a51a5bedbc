// A student's own cases (see the header).
#include "dynlab/grader/student_cases.hpp"

#include <filesystem>
#include <stdexcept>

#include "dynlab/grader/build.hpp"
#include "dynlab/grader/case_generator.hpp"

namespace dynlab::grader {

std::vector<CaseSet> student_case_sets(const Assignment& assignment, const std::string& which, unsigned seed) {
  const std::string harness = toolchain().bin_dir + "/harness-" + assignment.name + "-solution";
  if (!std::filesystem::exists(harness))  // a student bundle: its stored cases are already its student's
    throw std::invalid_argument(
        "--student makes a student's own cases with the model answer's harness, which only the course's build "
        "has (" + harness + " is missing). In a student bundle the visible cases are already that student's: "
        "grade without --student");
  std::vector<CaseSet> sets;
  for (CaseSet& set : generate_case_inputs(assignment.name, seed)) {
    if (which != "all" && which != set.set) continue;
    fill_references(set, harness);
    sets.push_back(std::move(set));
  }
  return sets;
}

}  // namespace dynlab::grader
