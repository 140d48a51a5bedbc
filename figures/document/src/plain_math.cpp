#include "dynlab/document/plain_math.hpp"

#include <map>

#include "dynlab/util/escape.hpp"

namespace dynlab::document {

namespace {

bool alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/// The Unicode superscript and subscript characters of the notation and what they stand for.
const std::map<std::string, std::string>& superscripts() {
  static const std::map<std::string, std::string> m = {
      {"⁰", "0"}, {"¹", "1"}, {"²", "2"}, {"³", "3"}, {"⁴", "4"}, {"⁵", "5"}, {"⁶", "6"},
      {"⁷", "7"}, {"⁸", "8"}, {"⁹", "9"}, {"⁺", "+"}, {"⁻", "−"}, {"ⁱ", "i"}, {"ʲ", "j"},
      {"ⁿ", "n"}, {"ᵀ", "T"}, {"ᴬ", "A"}, {"ᴮ", "B"}, {"ᶜ", "C"}, {"ᴰ", "D"}, {"ᵁ", "U"}};
  return m;
}
const std::map<std::string, std::string>& subscripts() {
  static const std::map<std::string, std::string> m = {
      {"₀", "0"}, {"₁", "1"}, {"₂", "2"}, {"₃", "3"}, {"₄", "4"}, {"₅", "5"}, {"₆", "6"},
      {"₇", "7"}, {"₈", "8"}, {"₉", "9"}, {"₊", "+"}, {"₋", "−"}, {"ᵢ", "i"}, {"ⱼ", "j"},
      {"ₙ", "n"}, {"ₚ", "p"}};
  return m;
}

std::size_t utf8_length(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x80 ? 1 : u < 0xE0 ? 2 : u < 0xF0 ? 3 : 4;
}


/// ch, at plain[i], is ² or ³ with no other superscript character right before or after it.
bool lone_square_or_cube(const std::string& plain, std::size_t i, const std::string& ch) {
  if (ch != "²" && ch != "³") return false;
  const std::size_t next = i + ch.size();
  if (next < plain.size() && superscripts().count(plain.substr(next, utf8_length(plain[next])))) return false;
  if (i == 0) return true;
  std::size_t prev = i - 1;  // back to the lead byte of the character before
  while (prev > 0 && (static_cast<unsigned char>(plain[prev]) & 0xC0) == 0x80) --prev;
  return superscripts().count(plain.substr(prev, i - prev)) == 0;
}

}  // namespace

std::string plain_math_markup(const std::string& plain) {
  std::string out;
  enum { text, sup, sub } open = text;  // the script run being written
  bool after_sup = false;               // the last thing written was a superscript run
  auto set = [&](decltype(open) next) {
    if (open == next) return;
    if (open != text) out += open == sup ? "</sup>" : "</sub>";
    if (next != text) out += next == sup ? "<sup>" : "<sub>";
    open = next;
  };
  for (std::size_t i = 0; i < plain.size();) {
    const std::string ch = plain.substr(i, utf8_length(plain[i]));
    if (lone_square_or_cube(plain, i, ch)) {
      // A lone ² or ³ (rad/s², d²q, G²Jm) keeps its own glyph: the ink is the same, and the text
      // layer keeps "rad/s²" instead of "rad/s2" (the unit style the pages are checked for).
      set(text);
      out += ch;
      i += ch.size();
      after_sup = false;
      continue;
    }
    if (const auto s = superscripts().find(ch); s != superscripts().end()) {
      set(sup);
      out += s->second;
      i += ch.size();
      after_sup = true;
      continue;
    }
    if (const auto s = subscripts().find(ch); s != subscripts().end()) {
      set(sub);
      out += s->second;
      i += ch.size();
      after_sup = false;
      continue;
    }
    if (ch == "_" && i + 1 < plain.size() && alnum(plain[i + 1])) {
      // after a pre-superscript (ᴬ_BR) one character; otherwise a run (V̇_BORG, F_tip)
      std::size_t e = i + 2;
      if (!after_sup)
        while (e < plain.size() && alnum(plain[e])) ++e;
      set(sub);
      out += escape_markup(plain.substr(i + 1, e - i - 1));
      set(text);
      i = e;
      after_sup = false;
      continue;
    }
    set(text);
    out += escape_markup(ch);
    i += ch.size();
    after_sup = false;
  }
  set(text);
  return out;
}

}  // namespace dynlab::document
