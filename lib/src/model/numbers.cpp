#include "numbers.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace dynlab::detail {

namespace {

std::optional<double> parse_factor(std::string_view t) {
  if (t == "pi") return M_PI;
  if (t.empty()) return std::nullopt;
  const std::string s(t);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  // strtod also reads hexadecimal and "inf"/"nan" spellings; only decimal numbers are accepted.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '+' || c == '-'))
      return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
  double sign = 1;
  if (!text.empty() && text.front() == '-' && text.substr(1, 2) == "pi") {
    sign = -1;
    text.remove_prefix(1);
  }
  // factor (('*' | '/') factor)*, left to right.
  std::optional<double> value;
  char op = '*';
  while (true) {
    const std::size_t at = text.find_first_of("*/");
    const std::optional<double> f = parse_factor(text.substr(0, at));
    if (!f) return std::nullopt;
    if (!value) value = *f;
    else if (op == '*') value = *value * *f;
    else value = *value / *f;
    if (at == std::string_view::npos) break;
    op = text[at];
    text.remove_prefix(at + 1);
  }
  if (!std::isfinite(*value)) return std::nullopt;
  return sign * *value;
}

std::optional<std::vector<double>> parse_numbers(std::string_view text) {
  std::vector<double> values;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::optional<double> v = parse_number(text.substr(i, j - i));
    if (!v) return std::nullopt;
    values.push_back(*v);
    i = j;
  }
  return values;
}

}  // namespace dynlab::detail
