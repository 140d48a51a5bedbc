// Displayed mathematics: a small layout of our own on top of Pango. The input is the markup the
// chapters already write (<sup>, <sub>, combining accents U+0307/U+0308, "d/dt"); the output is
// a box that knows its width, its height above and below the baseline, and how to draw itself.
//   - letters are set in an italic maths font (STIX), digits, operators and the names of
//     functions (lim, rne, sin, …) and of points (BORG) upright;
//   - a <sup>/<sub> right after a symbol is its script; one that opens a symbol (at the start,
//     after a space, an operator or an opening bracket) is a pre-script, and a pre-superscript and
//     a pre-subscript stack over each other, right-aligned against their base (ᴬ_B R);
//   - "num/den" without spaces around the slash is a stacked fraction (d/dt, ∂ℒ/∂Θ̇);
//   - a subscript of "lim" is its limit, centred under it (lim over Δt→0);
//   - a hyphen-minus is the minus sign U+2212;
//   - accents are drawn by the document engine as ink over their base (accents.hpp).
// Scripts are 70% of the size of their base, never below min_size.
//
// Example:
//   MathBox b = typeset_math(d, "<sup>A</sup>Ω̇<sub>B</sub> = d/dt <sup>A</sup>Ω<sub>B</sub>", 11);
//   b.draw(x, baseline);
#pragma once

#include <functional>
#include <string>

namespace dynlab::document {

class Document;

struct MathBox {
  double w = 0, asc = 0, desc = 0;  ///< points: width, above and below the baseline
  std::function<void(double x, double baseline)> draw;
};

struct MathFonts {
  static inline const std::string italic = "STIXGeneral Italic";
  static inline const std::string upright = "STIXGeneral";
  static constexpr double size = 11;     ///< displayed maths beside a 10 pt serif body
  static constexpr double min_size = 7;  ///< no script smaller
  static constexpr double script_scale = 0.7;
};

/// Typesets `markup` at `size` points; draws with `d`'s layouts into `d`'s page.
MathBox typeset_math(Document& d, const std::string& markup, double size = MathFonts::size);

/// The script size of `size`.
double script_size(double size);

}  // namespace dynlab::document
