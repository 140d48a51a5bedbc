#include "dynlab/document/plain_math.hpp"

#include "dynlab/util/escape.hpp"

namespace dynlab::document {

namespace {

bool alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/// True when the UTF-8 text ends with a modifier letter or superscript used as a pre-index
/// (ᴬ ᴮ ᶜ ⁱ ⁰-⁹ ⁺ ⁻ …): U+1D2C-U+1D6A, U+1D9C-U+1DBF, U+2070-U+207F, ¹ ² ³.
bool ends_with_superscript(const std::string& s) {
  std::size_t i = s.size();
  while (i > 0 && (static_cast<unsigned char>(s[i - 1]) & 0xC0) == 0x80) --i;
  if (i == 0) return false;
  --i;
  const std::string last = s.substr(i);
  if (last == "¹" || last == "²" || last == "³") return true;
  if (last.size() != 3) return false;
  const auto b0 = static_cast<unsigned char>(last[0]), b1 = static_cast<unsigned char>(last[1]),
             b2 = static_cast<unsigned char>(last[2]);
  const unsigned cp = ((b0 & 0x0Fu) << 12) | ((b1 & 0x3Fu) << 6) | (b2 & 0x3Fu);
  return (cp >= 0x1D2C && cp <= 0x1D6A) || (cp >= 0x1D9C && cp <= 0x1DBF) ||
         (cp >= 0x2070 && cp <= 0x207F);
}

}  // namespace

std::string plain_math_markup(const std::string& plain) {
  std::string out, pending;  // pending: text not yet escaped
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (plain[i] != '_' || i + 1 >= plain.size() || !alnum(plain[i + 1])) {
      pending += plain[i];
      continue;
    }
    const bool one = ends_with_superscript(pending);
    out += escape_markup(pending);
    pending.clear();
    std::size_t e = i + 1;
    if (one)
      e = i + 2;
    else
      while (e < plain.size() && alnum(plain[e])) ++e;
    out += "<sub>" + escape_markup(plain.substr(i + 1, e - i - 1)) + "</sub>";
    i = e - 1;
  }
  return out + escape_markup(pending);
}

}  // namespace dynlab::document
