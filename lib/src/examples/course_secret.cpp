// Where the course secret comes from (see the header).
#include "dynlab/examples/course_secret.hpp"

#include <cstdlib>
#include <stdexcept>

#include "dynlab/util/files.hpp"

namespace dynlab::examples {

namespace {

constexpr std::size_t max_secret_bytes = 4096;

std::string without_final_newline(std::string text) {
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty() && text.back() == '\r') text.pop_back();
  return text;
}

}  // namespace

CourseSecret course_secret(const std::string& file) {
  if (!file.empty()) {
    std::string bytes;
    try {
      bytes = read_file(file, max_secret_bytes + 1);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string("--course-secret: ") + e.what());
    }
    if (bytes.size() > max_secret_bytes)
      throw std::invalid_argument("--course-secret " + file + ": larger than 4 KiB; a secret is a short line");
    bytes = without_final_newline(bytes);
    if (bytes.empty()) throw std::invalid_argument("--course-secret " + file + ": the file is empty");
    return {bytes, file, false};
  }
  if (const char* env = std::getenv("DYNLAB_COURSE_SECRET"); env != nullptr && *env != '\0')
    return {without_final_newline(env), "DYNLAB_COURSE_SECRET", false};
  return {development_secret, "the development secret", true};
}

std::string development_secret_notice(const std::string& program) {
  return program +
         ": note: --student without --course-secret or DYNLAB_COURSE_SECRET uses the public development secret: "
         "these numbers are not the course's";
}

}  // namespace dynlab::examples
