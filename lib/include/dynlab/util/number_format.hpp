// The one way dynlab shows a number: the calculator, lessons, figures, the workbook, the grader's
// reports and the ethics room all print through it, so the same quantity reads the same
// everywhere. The policy, in the style of MATLAB's "format short":
//   - digits: 4 decimals by default; an explicit count of decimals or of significant digits where
//     another is needed (a parameter as typed, a score, an error bound);
//   - zero: an exact zero prints as "0" (in the toolbox style), and a value that prints as all
//     zeros never shows a minus ("0.0000", never "-0.0000"); a value below a given scale's
//     clipping threshold counts as an exact zero (for feedback beside a tolerance);
//   - non-finite: "inf", "-inf", "NaN";
//   - minus: "-" for terminals and files, or the typographic "−" (U+2212) for typeset text.
// Vectors and matrices print element by element through the same rule.
//
// Example:
//   format_number(-1e-17)                                 // "0.0000"
//   format_number(0)                                      // "0"
//   format_number(31.63993)                               // "31.6399"
//   format_number(9.81, NumberStyle::shortest())          // "9.81"
//   format_number(-1.5, NumberStyle::decimals(2).typeset())  // "−1.50"
//   format_row(Eigen::Vector3d(1, -2, 0), NumberStyle::shortest(), ", ")  // "1, -2, 0"
#pragma once

#include <Eigen/Core>
#include <string>

namespace dynlab {

/// How one number is shown. Build it with a named constructor and refine it:
/// `NumberStyle::decimals(2).typeset()`.
struct NumberStyle {
  enum class Digits {
    toolbox,      ///< `count` decimals, an exact zero as "0" (MATLAB "format short")
    decimals,     ///< `count` decimals always, zero included ("0.00"): scores, tables
    significant,  ///< `count` significant digits, the shortest form ("%g" style)
  };
  Digits digits = Digits::toolbox;
  int count = 4;
  bool true_minus = false;     ///< "−" instead of "-"
  double zero_threshold = 0;   ///< |x| < zero_threshold prints as an exact zero

  /// MATLAB "format short": 4 decimals, exact zero "0". The default.
  static NumberStyle toolbox(int decimals = 4);
  /// Exactly `places` decimals, zero included.
  static NumberStyle decimals(int places);
  /// `digits` significant digits, trailing zeros dropped ("%.<digits>g").
  static NumberStyle significant(int digits);
  /// A parameter as a person types it: 9.81, 0.4, 12, 2.5e-05 (6 significant digits).
  static NumberStyle shortest();

  /// The same style with the typographic minus sign (figures, the workbook's prose).
  NumberStyle typeset() const;
  /// The same style, with values smaller than relative·|scale| shown as an exact zero.
  NumberStyle clipped_relative_to(double scale, double relative = 1e-9) const;
};

/// One number in `style` (see the policy at the top of this file).
std::string format_number(double value, const NumberStyle& style = {});

/// The elements of a vector or matrix (row by row) in `style`, joined by `separator`.
std::string format_row(const Eigen::Ref<const Eigen::MatrixXd>& values, const NumberStyle& style = {},
                       const std::string& separator = " ");

/// A matrix as the toolbox prints it: right-aligned columns, each at least 3 wider than its
/// widest entry, rows indented by two spaces, one line per row.
std::string format_columns(const Eigen::Ref<const Eigen::MatrixXd>& m, const NumberStyle& style = {});

}  // namespace dynlab
