#include "dynlab/document/markup.hpp"

#include <pango/pango.h>

#include <algorithm>
#include <vector>

#include "dynlab/util/escape.hpp"

namespace dynlab::document {

bool valid_markup(const std::string& markup) {
  GError* error = nullptr;
  const gboolean ok = pango_parse_markup(markup.c_str(), static_cast<int>(markup.size()), 0,
                                         nullptr, nullptr, nullptr, &error);
  if (error) g_error_free(error);
  return ok != 0;
}

std::string sized_scripts(const std::string& markup, double size, double min_size) {
  struct Level {
    double size, rise;
  };
  std::vector<Level> open{{size, 0}};
  std::string out;
  std::size_t i = 0;
  auto span = [&](const Level& l) {
    return "<span size=\"" + std::to_string(static_cast<long>(l.size * 1024)) + "\" rise=\"" +
           std::to_string(static_cast<long>(l.rise * 1024)) + "\">";
  };
  while (i < markup.size()) {
    const bool sup = markup.compare(i, 5, "<sup>") == 0, sub = markup.compare(i, 5, "<sub>") == 0;
    if (sup || sub) {
      const Level& outer = open.back();
      const double s = std::max(min_size, outer.size * 0.7);
      open.push_back({s, outer.rise + (sup ? 0.38 : -0.2) * outer.size});
      out += span(open.back());
      i += 5;
      continue;
    }
    if ((markup.compare(i, 6, "</sup>") == 0 || markup.compare(i, 6, "</sub>") == 0) &&
        open.size() > 1) {
      open.pop_back();
      out += "</span>";
      i += 6;
      continue;
    }
    out += markup[i++];
  }
  return out;
}

namespace {

/// Each pair of `mark` in `s` becomes open ... close; an unpaired mark stays as it is.
std::string pair_marks(const std::string& s, const std::string& mark, const char* open,
                       const char* close) {
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const auto a = s.find(mark, pos);
    if (a == std::string::npos) break;
    const auto b = s.find(mark, a + mark.size());
    if (b == std::string::npos || b == a + mark.size()) break;
    out += s.substr(pos, a - pos) + open + s.substr(a + mark.size(), b - a - mark.size()) + close;
    pos = b + mark.size();
  }
  return out + s.substr(pos);
}

}  // namespace

std::string markdown_inline(const std::string& text) {
  std::string s = escape_markup(text);
  s = pair_marks(s, "**", "<b>", "</b>");
  s = pair_marks(s, "`", "<tt>", "</tt>");
  s = pair_marks(s, "*", "<i>", "</i>");
  return valid_markup(s) ? s : escape_markup(text);
}

}  // namespace dynlab::document
