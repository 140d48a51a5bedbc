// --student ID and --course-secret FILE, shared by every room that prints or grades a worked
// example: the student's own variant of the examples (dynlab/examples/student_variant.hpp),
// keyed by the course secret (a file, else DYNLAB_COURSE_SECRET, else the public development
// secret, which is said on stderr in one line). Without --student nothing changes: the lecture's.
//
// In main, before anything reads an example (option defaults and --help show the numbers):
//   if (const int code = cli::select_student(argc, argv, "lesson-statics"); code >= 0) return code;
//   CLI::App app(...);  ...
//   cli::add_student_options(app);
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "dynlab/examples/course_secret.hpp"

namespace dynlab::cli {

struct StudentSelection {
  std::string id;                ///< empty without --student
  std::string secret_file;       ///< --course-secret, empty when not given
  examples::CourseSecret secret;  ///< resolved only with --student (or by course_secret_for_roster)
};

/// Reads --student and --course-secret from argv (as "--x V" or "--x=V"), selects the student's
/// examples and prints the development-secret line when it is used. Returns -1 to go on, or 2
/// after printing "<program>: error: ..." for a bad ID or an unreadable secret file.
int select_student(int argc, char** argv, const std::string& program);

/// What select_student found.
const StudentSelection& selected_student();

/// Lists --student and --course-secret in app's --help (select_student has applied them).
void add_student_options(CLI::App& app);

/// The secret for drawing many students' sets (a roster): --course-secret, else the variable,
/// else the development secret (said on stderr once). Throws std::invalid_argument as
/// examples::course_secret does.
const examples::CourseSecret& course_secret_for_roster(const std::string& program);

}  // namespace dynlab::cli
