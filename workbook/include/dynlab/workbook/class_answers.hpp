// The instructor edition's "Class answers" (workbook --edition instructor --roster FILE): for each
// worked example a student's numbers are drawn for, one row per roster student with the numbers
// an instructor checks by eye: the drawn parameters and lib's answer for them. Each student's set
// is examples::student_examples(secret, ID); the answers are lib's (StaticsArm::torques, rne,
// point_acceleration, solid_box) on that set, nothing typed or stored.
//
// Example:
//   const auto tables = workbook::class_answers({{"alice", "s1234567"}}, secret.key);
//   tables[0].rows[0].values;  // alice's l1, l2, m, τ1, τ2 of the statics example
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynlab::workbook {

/// One roster row: the submission folder and the student ID (grader::read_roster).
struct RosterStudent {
  std::string folder, id;
};

/// One column of a class-answers table: a label (Pango markup) and how many values it holds
/// (one number, or a vector printed "(a, b, c)") with how many decimals.
struct ClassColumn {
  std::string label;
  int count = 1;
  int digits = 4;
};

struct ClassAnswerRow {
  std::string folder, id;
  std::vector<double> values;  ///< every column's values, in order (Σ count of them)
};

/// One worked example's table.
struct ClassAnswerTable {
  std::string assignment;  ///< the grader's assignment of the example's chapter
  std::string title;       ///< what the rows hold (Pango markup, no chapter number)
  std::vector<ClassColumn> columns;  ///< after Folder and ID
  std::vector<double> widths;        ///< Folder, ID, then each column: fractions of the text width
  std::vector<ClassAnswerRow> rows;  ///< in the roster's order
};

/// The tables of every varied example, a row per student in the roster's order. Throws
/// std::runtime_error when a student's set cannot be drawn (examples::student_examples).
std::vector<ClassAnswerTable> class_answers(const std::vector<RosterStudent>& roster, std::string_view secret);

/// A row's printed cells: folder, ID, then each column's values (workbook::number with the
/// column's decimals; a vector as "(a, b, c)").
std::vector<std::string> class_answer_cells(const ClassAnswerTable& table, const ClassAnswerRow& row);

}  // namespace dynlab::workbook
