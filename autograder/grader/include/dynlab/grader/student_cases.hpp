// A student's own cases: the case generator run on the student's worked examples (selected with
// examples::select_examples) and the student's seed, with reference outputs from the model
// answer's harness. make-cases --student writes them; grade --student and grade --batch with
// students' IDs grade against them.
#pragma once

#include <string>
#include <vector>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/cases.hpp"

namespace dynlab::grader {

/// The visible and/or hidden sets ("visible", "hidden" or "all") of the assignment for the
/// examples selected now, from seed, with references filled by the built solution harness.
/// Throws std::invalid_argument (exit 2 in the rooms) when the harness is not built: a student
/// bundle has none, and says so.
std::vector<CaseSet> student_case_sets(const Assignment& assignment, const std::string& which, unsigned seed);

}  // namespace dynlab::grader
