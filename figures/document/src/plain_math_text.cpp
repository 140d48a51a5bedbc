// The plain maths notation as plain text for places that take no markup (PDF bookmarks): "_n"
// becomes the Unicode subscript ₙ; a subscript with a character Unicode has no subscript for
// (q_z, V_BORG: there is no subscript z, and no capital one) stays as it is written.
#include <map>

#include "dynlab/document/plain_math.hpp"

namespace dynlab::document {

namespace {

bool alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

/// Every character that has a Unicode subscript form, and that form.
const std::map<char, std::string>& subscript_forms() {
  static const std::map<char, std::string> m = {
      {'0', "₀"}, {'1', "₁"}, {'2', "₂"}, {'3', "₃"}, {'4', "₄"}, {'5', "₅"}, {'6', "₆"},
      {'7', "₇"}, {'8', "₈"}, {'9', "₉"}, {'a', "ₐ"}, {'e', "ₑ"}, {'h', "ₕ"}, {'i', "ᵢ"},
      {'j', "ⱼ"}, {'k', "ₖ"}, {'l', "ₗ"}, {'m', "ₘ"}, {'n', "ₙ"}, {'o', "ₒ"}, {'p', "ₚ"},
      {'r', "ᵣ"}, {'s', "ₛ"}, {'t', "ₜ"}, {'u', "ᵤ"}, {'v', "ᵥ"}, {'x', "ₓ"}};
  return m;
}

/// `run` in subscript characters, or "" if one of them has no subscript form.
std::string subscript(const std::string& run) {
  std::string out;
  for (char c : run) {
    const auto s = subscript_forms().find(c);
    if (s == subscript_forms().end()) return "";
    out += s->second;
  }
  return out;
}

}  // namespace

std::string plain_math_text(const std::string& plain) {
  std::string out;
  for (std::size_t i = 0; i < plain.size();) {
    if (plain[i] == '_' && i + 1 < plain.size() && alnum(plain[i + 1])) {
      std::size_t e = i + 1;
      while (e < plain.size() && alnum(plain[e])) ++e;
      const std::string run = plain.substr(i + 1, e - i - 1);
      const std::string sub = subscript(run);
      out += sub.empty() ? "_" + run : sub;
      i = e;
      continue;
    }
    out += plain[i++];
  }
  return out;
}

}  // namespace dynlab::document
