// The expected answers the instructor edition prints for each programming exercise: the grader's
// own references, read from the visible cases make-cases wrote (autograder/cases/<assignment>/
// visible.xml, computed by the model answers), never recomputed here. So a TA marking with the
// workbook and the grader marking a submission compare against the same numbers.
// For one student (workbook --student ID) they are that student's own visible cases, made as
// make-cases --student and grade --student make them (grader::student_case_sets: the student's
// examples, selected in main, the student's seed, the model answer's harness).
//
// Example:
//   for (const auto& a : workbook::expected_answers("statics"))
//     std::cout << a.function << " (" << a.case_id << "): " << a.outputs[0].text << "\n";
#pragma once

#include <string>
#include <vector>

namespace dynlab::workbook {

/// The workbook's one number format: fixed `digits` decimals (an exact zero too: "0.0000"), a true minus
/// sign U+2212 ("−0.0957"), and a value that rounds to zero printed without its sign ("0.0000",
/// never "−0.0000").
std::string number(double value, int digits = 4);

/// One value of a case (an input or an expected output), as stored and as printed.
struct CaseValue {
  std::string name;
  std::string text;            ///< printed: "(a, b, c)", "[a b; c d]", a number, or a string
  std::vector<double> values;  ///< row-major; empty for a string
  int rows = 0, cols = 0;      ///< 1 × n for a vector, 1 × 1 for a number, 0 × 0 for a string
};

/// The expected answer to one function of an exercise: its first visible case (the generator
/// puts the lecture's example first) and the references of every output the grader compares.
struct ExpectedAnswer {
  std::string function;
  std::string case_id;
  std::string note;  ///< the case's own description
  std::vector<CaseValue> inputs;
  std::vector<CaseValue> outputs;  ///< in the grader's order (its assignment table)
};

/// Whose answers: the lecture's stored cases (no student), or one student's own.
struct AnswerKey {
  std::string student;  ///< the student ID; empty: the stored (lecture's) visible cases
  unsigned seed = 0;    ///< the student's case seed (examples::student_seed), with a student
};

/// Every function of the assignment, in the grader's order. Throws std::runtime_error naming the
/// file when the visible cases cannot be read or a function has no visible case, or (with a
/// student) when the model answer's harness is not built; std::logic_error when the student's
/// examples are not the ones selected (examples::select_examples must come first). A student's
/// cases are made once per process and assignment.
std::vector<ExpectedAnswer> expected_answers(const std::string& assignment, const AnswerKey& key = {});

/// The visible cases file expected_answers() reads for the assignment.
std::string visible_cases_path(const std::string& assignment);

}  // namespace dynlab::workbook
