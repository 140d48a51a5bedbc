// Nice ticks (1-2-5 steps, decades) and the formatting of tick labels and numbers.
#include "dynlab/plot2d/ticks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dynlab::plot2d {

namespace {

constexpr const char* minus_sign = "\u2212";

// A step m × 10^e, kept as integers so tick values are computed as k·m / 10^−e, which rounds
// to the nearest double of the decimal (0.3, never 0.30000000000000004).
struct Step {
  int mantissa = 1;  // 1, 2 or 5
  int exponent = 0;
  double value() const { return mantissa * std::pow(10.0, exponent); }
  double times(long long k) const {
    double m = static_cast<double>(k) * mantissa;
    return exponent >= 0 ? m * std::pow(10.0, exponent) : m / std::pow(10.0, -exponent);
  }
};

Step make_nice_step(double raw) {
  int e = static_cast<int>(std::floor(std::log10(raw)));
  double frac = raw / std::pow(10.0, e);
  constexpr double slack = 1 + 1e-9;
  if (frac <= 1 * slack) return {1, e};
  if (frac <= 2 * slack) return {2, e};
  if (frac <= 5 * slack) return {5, e};
  return {1, e + 1};
}

void replace_hyphens(std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '-') {
      out += minus_sign;
    } else {
      out += c;
    }
  }
  s = out;
}

}  // namespace

double nice_step(double raw_step) {
  if (!(raw_step > 0) || !std::isfinite(raw_step)) {
    throw std::invalid_argument(
        fmt::format("nice_step: the raw step must be positive and finite, "
                    "not {}",
                    raw_step));
  }
  return make_nice_step(raw_step).value();
}

Ticks linear_ticks(double lo, double hi, int target_count, bool extend) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument(
        fmt::format("linear_ticks: the range [{}, {}] is not finite", lo, hi));
  }
  if (target_count < 1) {
    throw std::invalid_argument(
        fmt::format("linear_ticks: target_count must be at least 1, not {}", target_count));
  }
  if (lo > hi) std::swap(lo, hi);
  if (lo == hi) {
    double half = lo == 0 ? 1 : std::abs(lo) * 0.1;
    lo -= half;
    hi += half;
  }
  Step step = make_nice_step((hi - lo) / target_count);
  double s = step.value();
  constexpr double tol = 1e-9;
  long long k_lo, k_hi;
  if (extend) {
    k_lo = static_cast<long long>(std::floor(lo / s + tol));
    k_hi = static_cast<long long>(std::ceil(hi / s - tol));
  } else {
    k_lo = static_cast<long long>(std::ceil(lo / s - tol));
    k_hi = static_cast<long long>(std::floor(hi / s + tol));
  }
  Ticks t;
  t.step = s;
  for (long long k = k_lo; k <= k_hi; ++k) t.major.push_back(step.times(k));
  if (extend) {
    t.lo = step.times(k_lo);
    t.hi = step.times(k_hi);
  } else {
    t.lo = lo;
    t.hi = hi;
  }
  return t;
}

Ticks log_ticks(double lo, double hi, int max_labels, bool extend) {
  if (!(lo > 0) || !(hi > 0) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw std::invalid_argument(fmt::format(
        "log_ticks: a log axis needs positive finite limits, not [{:g}, {:g}]", lo, hi));
  }
  if (max_labels < 2) {
    throw std::invalid_argument(
        fmt::format("log_ticks: max_labels must be at least 2, not {}", max_labels));
  }
  if (lo > hi) std::swap(lo, hi);
  constexpr double tol = 1e-9;
  int e_lo = static_cast<int>(std::floor(std::log10(lo) + tol));
  int e_hi = static_cast<int>(std::ceil(std::log10(hi) - tol));
  if (e_hi == e_lo) ++e_hi;
  int decades = e_hi - e_lo;
  int k = std::max(1, (decades + max_labels - 2) / (max_labels - 1));  // ceil(decades / (n − 1))
  auto floor_div = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  if (extend) {
    e_lo = floor_div(e_lo, k) * k;
    e_hi = -floor_div(-e_hi, k) * k;
  }
  Ticks t;
  t.step = k;
  t.lo = extend ? std::pow(10.0, e_lo) : lo;
  t.hi = extend ? std::pow(10.0, e_hi) : hi;
  auto inside = [&](double v) { return v >= t.lo * (1 - tol) && v <= t.hi * (1 + tol); };
  for (int e = e_lo - 1; e <= e_hi; ++e) {
    double decade = std::pow(10.0, e);
    bool major = (e - floor_div(e, k) * k) == 0;
    if (major && inside(decade)) t.major.push_back(decade);
    if (!major && inside(decade)) t.minor.push_back(decade);
    if (k == 1) {
      for (int m = 2; m <= 9; ++m) {
        if (inside(m * decade)) t.minor.push_back(m * decade);
      }
    }
  }
  return t;
}

std::string format_power_of_ten(int exponent) {
  static const char* const digits[] = {"\u2070", "\u00B9", "\u00B2", "\u00B3", "\u2074",
                                       "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string out = "10";
  if (exponent < 0) out += "\u207B";
  std::string decimal = std::to_string(std::abs(exponent));
  for (char c : decimal) out += digits[c - '0'];
  return out;
}

std::string format_tick(double value, double step) {
  if (!std::isfinite(value)) return value != value ? "NaN" : (value > 0 ? "∞" : "−∞");
  if (!(step > 0) || !std::isfinite(step)) step = std::abs(value) > 0 ? std::abs(value) : 1;
  if (std::abs(value) < step * 1e-9) return "0";
  int step_exp = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  // The step's first significant digit may sit one decimal further (2.5 × 10^k never occurs, but
  // a caller-chosen step like 0.25 does).
  double scaled = step / std::pow(10.0, step_exp);
  int extra = std::abs(scaled - std::round(scaled)) > 1e-6 ? 1 : 0;
  int decimals = std::max(0, -step_exp + extra);
  std::string s;
  if (decimals > 4 || std::abs(value) >= 1e6) {
    int e = static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-9));
    double mantissa = value / std::pow(10.0, e);
    int mdec = std::max(0, e - step_exp + extra);
    s = fmt::format("{:.{}f}", mantissa, mdec) + "×" + format_power_of_ten(e);
  } else {
    s = fmt::format("{:.{}f}", value, decimals);
  }
  replace_hyphens(s);
  return s;
}

std::vector<std::string> format_ticks(const std::vector<double>& values, double step) {
  std::vector<std::string> out;
  if (values.empty()) return out;
  double biggest = 0;
  for (double v : values) {
    if (std::isfinite(v)) biggest = std::max(biggest, std::abs(v));
  }
  if (!(step > 0) || !std::isfinite(step)) step = biggest > 0 ? biggest : 1;
  int step_exp = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  double scaled = step / std::pow(10.0, step_exp);
  int extra = std::abs(scaled - std::round(scaled)) > 1e-6 ? 1 : 0;  // e.g. a step of 0.25
  bool scientific = biggest >= 1e5 || step_exp < -3;
  int e = scientific && biggest > 0 ? static_cast<int>(std::floor(std::log10(biggest) + 1e-9)) : 0;
  int decimals = std::max(0, e - step_exp + extra);
  std::string power = scientific ? "×" + format_power_of_ten(e) : "";
  for (double v : values) {
    if (!std::isfinite(v)) {
      out.push_back(format_tick(v, step));
      continue;
    }
    if (std::abs(v) < step * 1e-9) v = 0;
    double m = v / std::pow(10.0, e);
    std::string s = fmt::format("{:.{}f}", m, decimals);
    if (v == 0 && scientific) {
      s = "0";
    } else {
      s += power;
    }
    replace_hyphens(s);
    out.push_back(s);
  }
  return out;
}

std::string format_number(double value, std::string_view printf_format) {
  // Split into literal prefix, one conversion, literal suffix; "%%" is a literal percent sign.
  std::string prefix, spec, suffix;
  bool found = false;
  auto fail = [&](const char* why) {
    return std::invalid_argument(fmt::format(
        "format_number: '{}' is not a valid number format ({}); use one conversion such as "
        "\"%.3f\", \"%8.2e\" or \"%g N·m\"",
        printf_format, why));
  };
  for (std::size_t i = 0; i < printf_format.size(); ++i) {
    char c = printf_format[i];
    std::string& literal = found ? suffix : prefix;
    if (c != '%') {
      literal += c;
      continue;
    }
    if (i + 1 < printf_format.size() && printf_format[i + 1] == '%') {
      literal += '%';
      ++i;
      continue;
    }
    if (found) throw fail("more than one conversion");
    std::size_t j = i + 1;
    while (j < printf_format.size() &&
           std::string_view("-+ #0").find(printf_format[j]) != std::string_view::npos) {
      ++j;
    }
    while (j < printf_format.size() && std::isdigit(static_cast<unsigned char>(printf_format[j]))) {
      ++j;
    }
    if (j < printf_format.size() && printf_format[j] == '.') {
      ++j;
      while (j < printf_format.size() &&
             std::isdigit(static_cast<unsigned char>(printf_format[j]))) {
        ++j;
      }
    }
    if (j >= printf_format.size() ||
        std::string_view("fFeEgG").find(printf_format[j]) == std::string_view::npos) {
      throw fail("the conversion must end in f, e, g, E or G");
    }
    spec = std::string(printf_format.substr(i, j - i + 1));
    found = true;
    i = j;
  }
  if (!found) throw fail("no conversion");
  auto print = [&spec](double v) {
    char buffer[128];
    int n = std::snprintf(buffer, sizeof buffer, spec.c_str(), v);
    return std::string(buffer, static_cast<std::size_t>(std::clamp(n, 0, 127)));
  };
  std::string number = print(value);
  if (std::signbit(value) && print(-value) == print(0.0)) number = print(0.0);
  replace_hyphens(number);
  return prefix + number + suffix;
}

}  // namespace dynlab::plot2d
