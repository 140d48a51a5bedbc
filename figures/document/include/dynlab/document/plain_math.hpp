// The plain maths notation of the grader's tables and of code comments ("ᴬV̇_BORG", "ᴬ_BR",
// "F_tip") as document markup: "_x" becomes a subscript <sub>x</sub>, so no underscore reaches
// the page. After a pre-superscript (ᴬ, ⁱ⁺¹) the subscript is one character (ᴬ_BR: A over B,
// then R); otherwise it runs over letters and digits (V̇_BORG, F_tip). The rest is escaped text.
//
// Example:
//   plain_math_markup("ᴬV̇_Q = ᴬ_BR ᴮQ")  // "ᴬV̇<sub>Q</sub> = ᴬ<sub>B</sub>R ᴮQ"
#pragma once

#include <string>

namespace dynlab::document {

std::string plain_math_markup(const std::string& plain);

}  // namespace dynlab::document
