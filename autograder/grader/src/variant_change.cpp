#include "dynlab/grader/variant_change.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>

#include "dynlab/util/files.hpp"

namespace dynlab::grader {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

VariantChange read_variant_change(const std::string& path) {
  const std::vector<std::string> lines = lines_of(read_file(path));
  VariantChange c;
  std::vector<Hunk>* hunks = nullptr;
  const auto fail = [&](std::size_t k, const std::string& why) {
    return std::runtime_error(fmt::format("{}:{}: {}", path, k + 1, why));
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& l = lines[k];
    if (l.rfind("Message: ", 0) == 0) {
      c.message = l.substr(9);
    } else if (l.rfind("Mistake: ", 0) == 0) {
      c.mistake = l.substr(9);
    } else if (l.rfind("--- ", 0) == 0) {
      continue;  // the model answer's name; the file is named by the +++ line
    } else if (l.rfind("+++ ", 0) == 0) {
      hunks = &c.files[std::filesystem::path(l.substr(4)).filename().string()];
    } else if (l.rfind("@@", 0) == 0) {
      if (!hunks) throw fail(k, "a hunk before any +++ line");
      hunks->push_back({{}, {}, static_cast<int>(k + 1)});
    } else if (!l.empty() && l[0] == '\\') {
      continue;  // "\ No newline at end of file"
    } else {
      if (!hunks || hunks->empty()) throw fail(k, "a line outside any hunk");
      Hunk& h = hunks->back();
      const std::string body = l.empty() ? "" : l.substr(1);
      if (l.empty() || l[0] == ' ') {
        h.before.push_back(body);
        h.after.push_back(body);
      } else if (l[0] == '-') {
        h.before.push_back(body);
      } else if (l[0] == '+') {
        h.after.push_back(body);
      } else {
        throw fail(k, "a hunk line must start with ' ', '-' or '+'");
      }
    }
  }
  if (c.message.empty()) throw std::runtime_error(path + ": no 'Message: ' line");
  if (c.files.empty()) throw std::runtime_error(path + ": no change (no +++ line)");
  return c;
}

std::string apply_hunks(const std::string& text, const std::vector<Hunk>& hunks, const std::string& what) {
  std::vector<std::string> lines = lines_of(text);
  for (const Hunk& h : hunks) {
    std::size_t found = 0, at = 0;
    for (std::size_t k = 0; k + h.before.size() <= lines.size(); ++k)
      if (std::equal(h.before.begin(), h.before.end(), lines.begin() + static_cast<std::ptrdiff_t>(k)) && found++ == 0)
        at = k;
    if (found != 1)
      throw std::runtime_error(fmt::format("{}, hunk at line {}: its lines occur {} times in the model answer, not once "
                                           "(was the solution edited there?)",
                                           what, h.line, found));
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(at),
                lines.begin() + static_cast<std::ptrdiff_t>(at + h.before.size()));
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), h.after.begin(), h.after.end());
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace dynlab::grader
