// The per-assignment forbidden calls (forbidden_calls.hpp), read from their data file.
#include "dynlab/grader/forbidden_calls.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

bool known_assignment(const std::string& name) {
  for (const Assignment& a : assignments())
    if (a.name == name) return true;
  return false;
}

/// One line's fields and the 1-based column where each starts.
std::vector<std::pair<std::string, std::size_t>> fields_of(const std::string& line) {
  std::vector<std::pair<std::string, std::size_t>> out;
  for (std::size_t at = line.find_first_not_of(" \t"); at != std::string::npos && out.size() < 2;) {
    const std::size_t end = std::min(line.find_first_of(" \t", at), line.size());
    out.emplace_back(line.substr(at, end - at), at + 1);
    at = line.find_first_not_of(" \t", end);
    if (out.size() == 2 && at != std::string::npos) out.emplace_back(line.substr(at), at + 1);
  }
  return out;
}

}  // namespace

std::vector<ForbiddenCall> read_forbidden_calls(const std::string& path) {
  std::vector<ForbiddenCall> calls;
  std::istringstream in(read_file(path));
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto fields = fields_of(line);
    const auto fail = [&](std::size_t column, const std::string& why) {
      return std::runtime_error(fmt::format("{}:{}:{}: {}", path, number, column, why));
    };
    if (fields.size() < 3) throw fail(first + 1, "a line needs an assignment, a function and the reason");
    if (!known_assignment(fields[0].first)) throw fail(fields[0].second, "unknown assignment '" + fields[0].first + "'");
    const std::string& f = fields[1].first;
    if (f.rfind("dynlab::", 0) != 0 || f.size() == std::string("dynlab::").size() || f.find('(') != std::string::npos)
      throw fail(fields[1].second, "'" + f + "' is not a qualified dynlab:: function name");
    calls.push_back({fields[0].first, f, fields[2].first});
  }
  return calls;
}

std::string forbidden_calls_file() {
  return (fs::path(toolchain().cases_dir).parent_path() / "forbidden-calls.txt").string();
}

std::vector<ForbiddenCall> forbidden_calls(const std::string& assignment) {
  std::error_code ec;
  if (!fs::is_regular_file(forbidden_calls_file(), ec)) return {};
  std::vector<ForbiddenCall> mine;
  for (ForbiddenCall& c : read_forbidden_calls(forbidden_calls_file()))
    if (c.assignment == assignment) mine.push_back(std::move(c));
  return mine;
}

}  // namespace dynlab::grader
