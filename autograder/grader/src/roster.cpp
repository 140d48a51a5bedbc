// A class roster CSV (see the header).
#include "dynlab/grader/roster.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "dynlab/examples/student_variant.hpp"
#include "dynlab/util/files.hpp"

namespace dynlab::grader {

namespace {

[[noreturn]] void refuse(const std::string& file, int line, std::size_t column, const std::string& what) {
  throw std::invalid_argument(fmt::format("{}:{}:{}: error: {}", file, line, column + 1, what));
}

std::string trimmed(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

Roster parse_roster(const std::string& text, const std::string& file) {
  Roster roster;
  bool header = false;
  int line_no = 0;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    if (const std::size_t quote = line.find('"'); quote != std::string::npos)
      refuse(file, line_no, quote, "a roster has no quoted fields");
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      refuse(file, line_no, comma == std::string::npos ? line.size() : line.find(',', comma + 1),
             "a row is two fields, folder,student_id");
    const std::string folder = trimmed(line.substr(0, comma)), id = trimmed(line.substr(comma + 1));
    if (!header) {
      if (folder != "folder" || id != "student_id") refuse(file, line_no, 0, "the first line must be folder,student_id");
      header = true;
      continue;
    }
    if (folder.empty()) refuse(file, line_no, 0, "an empty folder name");
    try {
      examples::check_student_id(id);
    } catch (const std::invalid_argument& e) {
      refuse(file, line_no, comma + 1, e.what());
    }
    if (!roster.id_of.emplace(folder, id).second) refuse(file, line_no, 0, "folder '" + folder + "' is named twice");
    roster.folders.push_back(folder);
  }
  if (!header) refuse(file, 1, 0, "the first line must be folder,student_id");
  return roster;
}

Roster read_roster(const std::string& path) {
  std::string text;
  try {
    text = read_file(path, std::size_t(4) << 20);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("--roster: ") + e.what());
  }
  return parse_roster(text, path);
}

}  // namespace dynlab::grader
