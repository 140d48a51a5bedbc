// The student edition of one student of the workbook tests' class (workbook_test.cpp's Class):
// `workbook --both DIR --student s1234567 --course-secret <the class's secret>`, the run whose
// instructor edition the class's --student test reads. Under ctest it is the fixture
// workbook-student's (the tests tagged [workbook-student] read its folder); run alone, rendered
// once by the test process.
#pragma once

#include <string>

namespace dynlab::workbook_test {

struct StudentEdition {
  int rc = -1;       ///< the workbook's exit code
  std::string text;  ///< the student edition's text (pdftotext -layout)
  /// The key it was rendered with: its numbers are examples::student_examples(key, "s1234567").
  std::string course_secret;
};

/// The student edition of student s1234567, worked with the class's course secret.
StudentEdition student_edition_of_s1234567();

}  // namespace dynlab::workbook_test
