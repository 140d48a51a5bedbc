// Private: SVG text that stays text. Cairo's SVG surface turns every glyph into a path, so a
// figure's labels could be neither selected nor edited; an SVG canvas instead records each line
// of text it is asked to draw (its markup, font, and where its baseline lies on the page) and
// writes them as <text> elements into the finished SVG.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace dynlab::plot2d::detail {

struct SvgTextLine {
  std::string markup;  ///< one line of Pango markup
  std::string family;
  double size = 9;  ///< pt (user units)
  bool bold = false, italic = false;
  double r = 0, g = 0, b = 0, a = 1;
  double matrix[6] = {1, 0, 0, 1, 0, 0};  ///< user → page (SVG user units): xx yx xy yy x0 y0
  double x = 0, baseline = 0;             ///< the line's start in that frame
};

/// One line of Pango markup (<sub>, <sup>, <b>, <i>, <span foreground=…>) as SVG tspans.
std::string svg_tspans(std::string_view markup, double size);

/// The SVG document with the lines appended as <text> elements before its closing tag.
std::string with_svg_text(std::string_view svg, const std::vector<SvgTextLine>& lines);

}  // namespace dynlab::plot2d::detail
