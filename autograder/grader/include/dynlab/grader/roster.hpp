// A class roster: which student ID each submission folder belongs to, for grading every student
// against their own variant (grade --batch --roster FILE) and for the instructor's table of
// everyone's answers (workbook --roster FILE). A CSV file:
//
//   folder,student_id
//   alice,s1234567
//   bob,s7654321
//
// The header line is required; each row is a folder name (or a .zip's stem) and an ID
// (examples::check_student_id), no quotes, no empty fields; '#' starts a comment line.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace dynlab::grader {

struct Roster {
  std::vector<std::string> folders;             ///< in the file's order
  std::map<std::string, std::string> id_of;     ///< folder -> student ID
};

/// Reads a roster. Throws std::invalid_argument naming FILE:LINE:COLUMN for a missing header, a
/// row without two fields, an empty field, a quote, a bad ID or a folder named twice.
Roster read_roster(const std::string& path);

/// The same, from text (for tests and for a roster read already).
Roster parse_roster(const std::string& text, const std::string& file);

}  // namespace dynlab::grader
