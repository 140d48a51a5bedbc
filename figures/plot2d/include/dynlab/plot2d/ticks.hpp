// Axis ticks and number formatting: "nice" linear ticks (steps of 1, 2 or 5 × 10^k), decade ticks
// for log axes, and tick labels typeset with a real minus sign (−) and superscript exponents.
//
// Example:
//   Ticks t = linear_ticks(0, 37.48, 5);   // t.major = {0, 10, 20, 30, 40}, t.lo = 0, t.hi = 40
//   Ticks d = log_ticks(1e-15, 1e-10);     // d.major = {1e-15, ..., 1e-10}, minor 2..9 × 10^k
//   format_tick(0.5, 0.5)                  // "0.5";  format_power_of_ten(-12) → "10⁻¹²"
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynlab::plot2d {

/// Major and minor tick positions of an axis and the axis limits they imply.
struct Ticks {
  double lo = 0;                ///< axis minimum (extended to a tick when asked)
  double hi = 1;                ///< axis maximum
  double step = 1;              ///< linear: spacing of majors; log: decades between majors
  std::vector<double> major{};  ///< labelled ticks, ascending, all within [lo, hi]
  std::vector<double> minor{};  ///< unlabelled ticks (log axes: 2..9 × 10^k), within [lo, hi]
};

/// The smallest 1, 2 or 5 × 10^k that is ≥ `raw_step` (> 0): `nice_step(7.5)` is 10,
/// `nice_step(0.3)` is 0.5.
double nice_step(double raw_step);

/// About `target_count` ticks of a nice step over [lo, hi]. With `extend` the limits grow to the
/// enclosing ticks (0..37.48 → 0..40); without, they stay and only ticks inside are returned. A
/// degenerate range (lo == hi) is widened around the value. Throws std::invalid_argument on
/// non-finite input or target_count < 1.
/// Example: `linear_ticks(-2.3, 7.9, 6)` → step 2, majors −4, −2, ..., 8.
Ticks linear_ticks(double lo, double hi, int target_count = 5, bool extend = true);

/// Decade ticks for a log axis over [lo, hi] (both > 0; throws std::invalid_argument otherwise).
/// With `extend` the limits grow to whole decades. At most `max_labels` majors: wide ranges label
/// every 2nd, 3rd, ... decade and mark the others as minors; narrow ones get 2..9 × 10^k minors.
/// Example: `log_ticks(3e-13, 2e-11)` → lo 1e-13, hi 1e-10, majors 1e-13, 1e-12, 1e-11, 1e-10.
Ticks log_ticks(double lo, double hi, int max_labels = 8, bool extend = true);

/// A linear tick label: just enough decimals for `step` (0.25 → 2), a true minus sign, no "−0";
/// very large or small magnitudes as "2.5×10⁻⁴". Example: `format_tick(-0.5, 0.5)` → "−0.5".
std::string format_tick(double value, double step);

/// The labels of one linear axis, consistent with each other: the same number of decimals for
/// all (0.0, 0.5, 1.0), or, for large (≥ 10⁵) or fine (step < 10⁻³) scales, one shared power of
/// ten (0, 0.5×10⁶, 1.0×10⁶; 2×10⁻⁴, 4×10⁻⁴).
/// Example: `format_ticks(t.major, t.step)` → {"0.0", "0.5", "1.0"} for majors 0, 0.5, 1.
std::vector<std::string> format_ticks(const std::vector<double>& values, double step);

/// "10⁻¹²" (Unicode superscripts, no markup needed): `format_power_of_ten(-12)`.
std::string format_power_of_ten(int exponent);

/// printf-style formatting of one number with a validated format (exactly one %f, %e, %g, %E or
/// %G conversion with optional flags, width and precision, plus literal text; std::invalid_argument
/// otherwise). Uses a true minus sign and prints values that round to zero without one.
/// Example: `format_number(-0.00004, "%.4f")` → "0.0000"; `format_number(-1.5, "%.2f N·m")`
/// → "−1.50 N·m".
std::string format_number(double value, std::string_view printf_format);

}  // namespace dynlab::plot2d
