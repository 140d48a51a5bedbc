// The plain maths notation of the grader's tables and of the figures' captions ("ᴬV̇_BORG",
// "ᴬ_BR", "F_tip", "ⁱ⁺¹ωᵢ₊₁") as document markup: "_x" becomes a subscript <sub>x</sub>, so no
// underscore reaches the page, and the Unicode super- and subscript letters (ᴬ ⁱ ⁺ ᵀ ᵢ ₊ ₁) become
// <sup>/<sub> runs, which the engine sets at a readable size (those glyphs are drawn at about
// half the text size). After a pre-superscript (ᴬ, ⁱ⁺¹) "_" takes one character (ᴬ_BR: A over
// B, then R); otherwise it runs over letters and digits (V̇_BORG, F_tip). The rest is escaped.
//
// Example:
//   plain_math_markup("ᴬV̇_Q = ᴬ_BR")  // "<sup>A</sup>V̇<sub>Q</sub> = <sup>A</sup><sub>B</sub>R"
#pragma once

#include <string>

namespace dynlab::document {

std::string plain_math_markup(const std::string& plain);

/// The same notation as plain text, for what takes no markup (a PDF bookmark): "q_n" becomes
/// "qₙ"; a subscript with a character Unicode has no subscript for stays as written ("q_z").
///   plain_math_text("at q_n, from q_z")  // "at qₙ, from q_z"
std::string plain_math_text(const std::string& plain);

}  // namespace dynlab::document
