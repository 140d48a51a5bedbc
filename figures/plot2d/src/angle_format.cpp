// The one angle formatter (see the header): exact multiples of π as fractions, else decimals.
#include "dynlab/plot2d/angle_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace dynlab::plot2d {

namespace {

const std::string pi = "π";
const std::string minus = "\u2212";

/// The numerator k of x = kπ/d, if x is one within the tolerance.
std::optional<long> multiple_of(double x, int d, const AngleTolerance& tol) {
  const double k = std::round(x * d / M_PI);
  if (std::abs(k) > 1e6) return std::nullopt;
  if (std::abs(x - k * M_PI / d) > tol.absolute + tol.relative * std::abs(x)) return std::nullopt;
  return static_cast<long>(k);
}

std::string fraction(long k, int d) {
  const long g = std::gcd(std::abs(k), static_cast<long>(d));
  const long num = std::abs(k) / g, den = d / g;
  std::string s = k < 0 ? minus : "";
  s += (num == 1 ? "" : std::to_string(num)) + pi;
  return den == 1 ? s : s + "/" + std::to_string(den);
}

/// Strips a leading "−" or "-"; says whether there was one.
bool take_sign(std::string& text) {
  if (text.rfind(minus, 0) == 0) {
    text.erase(0, minus.size());
    return true;
  }
  if (!text.empty() && text[0] == '-') {
    text.erase(0, 1);
    return true;
  }
  return false;
}

/// A whole number of decimal digits only ("12"), or nullopt.
std::optional<long> whole(const std::string& digits) {
  if (digits.empty() || digits.size() > 9) return std::nullopt;
  for (char c : digits)
    if (c < '0' || c > '9') return std::nullopt;
  return std::stol(digits);
}

}  // namespace

std::string format_angle(double radians, int significant, AngleTolerance tolerance) {
  if (!std::isfinite(radians)) throw std::invalid_argument("format_angle: the angle is not finite");
  if (significant < 1 || significant > 17)
    throw std::invalid_argument(fmt::format("format_angle: {} significant digits", significant));
  if (std::abs(radians) <= tolerance.absolute) return "0";
  for (int d : angle_denominators)
    if (const auto k = multiple_of(radians, d, tolerance)) return fraction(*k, d);
  std::string text = fmt::format("{:.{}g}", radians, significant);
  return text[0] == '-' ? minus + text.substr(1) : text;
}

std::optional<double> parse_angle(const std::string& input) {
  std::string text = input;
  const double sign = take_sign(text) ? -1 : 1;
  const std::size_t at = text.find(pi);
  if (at == std::string::npos) {
    if (text.empty() || text.find_first_not_of("0123456789.e+-") != std::string::npos) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return sign * v;
  }
  const std::string before = text.substr(0, at), after = text.substr(at + pi.size());
  const std::optional<long> k = before.empty() ? std::optional<long>(1) : whole(before);
  std::optional<long> d = 1;
  if (!after.empty()) d = after[0] == '/' ? whole(after.substr(1)) : std::nullopt;
  if (!k || !d || *d == 0) return std::nullopt;
  return sign * static_cast<double>(*k) * M_PI / static_cast<double>(*d);
}

}  // namespace dynlab::plot2d
