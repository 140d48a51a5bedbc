// Angles as a lecturer writes them: an exact multiple of π as "π/2", "−π/4", "3π/4", "π", "0";
// any other angle as a decimal. The one angle formatter of the presentation layer: the 3D pose
// captions print the model's named configurations through it, so no caption holds a typed copy.
//
// "Exact" means within an explicit tolerance: |x − kπ/d| ≤ absolute + relative·|x|. The model
// reader's "pi/2" is π/2 to the last bit, and a product such as "3*pi/4" is within a few ulps.
//
// Example:
//   format_angle(M_PI / 2)    // "π/2"
//   format_angle(-M_PI / 4)   // "−π/4"
//   format_angle(3 * M_PI)    // "3π"
//   format_angle(0.5)         // "0.5"
//   parse_angle("−3π/4")      // −2.35619…
#pragma once

#include <optional>
#include <string>

namespace dynlab::plot2d {

struct AngleTolerance {
  double absolute = 1e-12;  ///< rad
  double relative = 1e-12;  ///< of |x|
};

/// The denominators written as fractions of π: π/2, π/3, π/4, π/6, π/12 (and their multiples).
inline constexpr int angle_denominators[] = {1, 2, 3, 4, 6, 12};

/// `radians` as "kπ/d" in lowest terms when it is one (within `tolerance`), else as a decimal of
/// `significant` digits. The minus sign is the typographic U+2212. Throws std::invalid_argument
/// for a non-finite angle or fewer than 1 or more than 17 significant digits.
std::string format_angle(double radians, int significant = 6, AngleTolerance tolerance = {});

/// The inverse: "π/2", "−3π/4", "-π", "2π", "0", or a decimal ("0.5", "−1.2"); nullopt for
/// anything else. format_angle's output parses back to its angle (within the tolerance, or the
/// decimal's digits).
std::optional<double> parse_angle(const std::string& text);

}  // namespace dynlab::plot2d
