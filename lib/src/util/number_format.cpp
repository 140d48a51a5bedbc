// The one number policy (see the header).
#include "dynlab/util/number_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dynlab {

namespace {

/// Whether every digit of the mantissa is 0 ("-0.0000", "-0"): such a value shows no sign.
bool prints_as_zero(const std::string& text) {
  for (char c : text) {
    if (c == 'e') break;
    if (c >= '1' && c <= '9') return false;
  }
  return true;
}

std::string with_minus(std::string text, bool true_minus) {
  if (!true_minus) return text;
  std::string out;
  for (char c : text) out += c == '-' ? std::string("\u2212") : std::string(1, c);
  return out;
}

/// Characters of UTF-8 text (the typographic minus is one character, three bytes).
std::size_t characters(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string non_finite(double value, bool true_minus) {
  if (std::isnan(value)) return "NaN";
  return value > 0 ? "inf" : with_minus("-inf", true_minus);
}

}  // namespace

NumberStyle NumberStyle::toolbox(int decimals) {
  NumberStyle s;
  s.digits = Digits::toolbox;
  s.count = decimals;
  return s;
}

NumberStyle NumberStyle::decimals(int places) {
  NumberStyle s;
  s.digits = Digits::decimals;
  s.count = places;
  return s;
}

NumberStyle NumberStyle::significant(int digits) {
  NumberStyle s;
  s.digits = Digits::significant;
  s.count = digits;
  return s;
}

NumberStyle NumberStyle::shortest() { return significant(6); }

NumberStyle NumberStyle::typeset() const {
  NumberStyle s = *this;
  s.true_minus = true;
  return s;
}

NumberStyle NumberStyle::clipped_relative_to(double scale, double relative) const {
  NumberStyle s = *this;
  s.zero_threshold = std::isfinite(scale) ? std::abs(relative * scale) : 0;
  return s;
}

std::string format_number(double value, const NumberStyle& style) {
  if (style.count < 0 || style.count > 17 ||
      (style.digits == NumberStyle::Digits::significant && style.count == 0))
    throw std::invalid_argument(fmt::format("format_number: {} digits is not a number of digits", style.count));
  if (!std::isfinite(value)) return non_finite(value, style.true_minus);
  if (std::abs(value) < style.zero_threshold) value = 0;
  if (value == 0 && style.digits == NumberStyle::Digits::toolbox) return "0";
  std::string text = style.digits == NumberStyle::Digits::significant
                         ? fmt::format("{:.{}g}", value, style.count)
                         : fmt::format("{:.{}f}", value, style.count);
  if (text[0] == '-' && prints_as_zero(text)) text.erase(0, 1);
  return with_minus(text, style.true_minus);
}

std::string format_row(const Eigen::Ref<const Eigen::MatrixXd>& values, const NumberStyle& style,
                       const std::string& separator) {
  std::string out;
  for (Eigen::Index i = 0; i < values.rows(); ++i)
    for (Eigen::Index j = 0; j < values.cols(); ++j)
      out += (i == 0 && j == 0 ? "" : separator) + format_number(values(i, j), style);
  return out;
}

std::string format_columns(const Eigen::Ref<const Eigen::MatrixXd>& m, const NumberStyle& style) {
  const auto cols = static_cast<std::size_t>(m.cols());
  std::vector<std::string> cells;
  std::vector<std::size_t> width(cols, 0);
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      cells.push_back(format_number(m(i, j), style));
      width[static_cast<std::size_t>(j)] = std::max(width[static_cast<std::size_t>(j)], characters(cells.back()));
    }
  std::string out;
  for (std::size_t i = 0, k = 0; i < static_cast<std::size_t>(m.rows()); ++i) {
    out += "  ";
    for (std::size_t j = 0; j < cols; ++j, ++k)
      out += std::string(width[j] + 3 - characters(cells[k]), ' ') + cells[k];
    out += "\n";
  }
  return out;
}

}  // namespace dynlab
