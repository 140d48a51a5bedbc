// The course secret that keys the students' own examples (student_variant.hpp). It lives outside
// the repository and outside every student bundle: a file the instructor names with
// --course-secret FILE, or the environment variable DYNLAB_COURSE_SECRET. Without either, a fixed
// development secret is used, which everyone can read here: its variants are for trying the
// courseware, not for grading, and the rooms say so on stderr.
//
// Example:
//   const CourseSecret s = course_secret("");  // DYNLAB_COURSE_SECRET, else the development secret
//   if (s.development) std::cerr << development_secret_notice("lesson-statics") << "\n";
#pragma once

#include <string>

namespace dynlab::examples {

/// The development secret: public, for trying --student without a course secret.
inline constexpr const char* development_secret = "dynlab development secret: not for grading";

struct CourseSecret {
  std::string key;           ///< the bytes that key the PRF
  std::string origin;        ///< "FILE", "DYNLAB_COURSE_SECRET" or "the development secret"
  bool development = false;  ///< true when neither a file nor the variable gave one
};

/// The secret from `file` when it is not empty (its bytes, one trailing "\n" or "\r\n" dropped),
/// else from DYNLAB_COURSE_SECRET when it is set and not empty, else the development secret.
/// Throws std::invalid_argument naming the file when it cannot be read, is empty, or is larger
/// than 4 KiB (not a secret: a wrong file).
CourseSecret course_secret(const std::string& file);

/// The one stderr line a room prints when the development secret is used.
std::string development_secret_notice(const std::string& program);

}  // namespace dynlab::examples
