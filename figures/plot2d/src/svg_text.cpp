// Pango markup lines as SVG <text> with <tspan>s, appended to Cairo's SVG.
#include "svg_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace dynlab::plot2d::detail {

namespace {

/// The value of attribute `name` in a tag's text ("span foreground='#FF00FF'"), or "".
std::string attribute(std::string_view tag, std::string_view name) {
  const std::size_t at = tag.find(name);
  if (at == std::string_view::npos) return {};
  std::size_t q = tag.find_first_of("'\"", at + name.size());
  if (q == std::string_view::npos) return {};
  const char quote = tag[q];
  const std::size_t end = tag.find(quote, q + 1);
  if (end == std::string_view::npos) return {};
  return std::string(tag.substr(q + 1, end - q - 1));
}

}  // namespace

std::string svg_tspans(std::string_view markup, double size) {
  // Scripts as in the canvas: 0.75 of the parent size, sub 0.2 em down, sup 0.38 em up.
  std::string out;
  std::vector<double> sizes{size};
  std::size_t i = 0;
  while (i < markup.size()) {
    if (markup[i] != '<') {
      const std::size_t next = markup.find('<', i);
      out.append(markup.substr(i, next == std::string_view::npos ? std::string_view::npos : next - i));
      i = next == std::string_view::npos ? markup.size() : next;
      continue;
    }
    const std::size_t close = markup.find('>', i);
    if (close == std::string_view::npos) break;
    const std::string_view tag = markup.substr(i + 1, close - i - 1);
    i = close + 1;
    if (!tag.empty() && tag[0] == '/') {
      out += "</tspan>";
      if (sizes.size() > 1) sizes.pop_back();
      continue;
    }
    const double parent = sizes.back();
    const std::string name(tag.substr(0, tag.find(' ')));
    if (name == "sub" || name == "sup") {
      const double shift = name == "sub" ? -0.2 * parent : 0.38 * parent;
      sizes.push_back(0.75 * parent);
      out += fmt::format("<tspan font-size=\"{:.3f}\" baseline-shift=\"{:.3f}\">", 0.75 * parent, shift);
    } else {
      sizes.push_back(parent);
      if (name == "b")
        out += "<tspan font-weight=\"bold\">";
      else if (name == "i")
        out += "<tspan font-style=\"italic\">";
      else if (const std::string colour = attribute(tag, "foreground"); !colour.empty())
        out += "<tspan fill=\"" + colour + "\">";
      else
        out += "<tspan>";
    }
  }
  return out;
}

std::string with_svg_text(std::string_view svg, const std::vector<SvgTextLine>& lines) {
  const std::size_t end = svg.rfind("</svg>");
  if (end == std::string_view::npos || lines.empty()) return std::string(svg);
  std::string out(svg.substr(0, end));
  out += "<g id=\"text\" xml:space=\"preserve\" style=\"white-space:pre\">\n";
  for (const SvgTextLine& l : lines) {
    const auto c = [](double v) { return static_cast<int>(std::lround(v * 255)); };
    out += fmt::format(
        "<text transform=\"matrix({:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g})\" x=\"{:.3f}\" "
        "y=\"{:.3f}\" font-family=\"{}\" font-size=\"{:.3f}\"{}{} fill=\"#{:02X}{:02X}{:02X}\"{}>{}"
        "</text>\n",
        l.matrix[0], l.matrix[1], l.matrix[2], l.matrix[3], l.matrix[4], l.matrix[5], l.x,
        l.baseline, l.family, l.size, l.bold ? " font-weight=\"bold\"" : "",
        l.italic ? " font-style=\"italic\"" : "", c(l.r), c(l.g), c(l.b),
        l.a < 1 ? fmt::format(" fill-opacity=\"{:.3f}\"", l.a) : "", svg_tspans(l.markup, l.size));
  }
  out += "</g>\n";
  out.append(svg.substr(end));
  return out;
}

}  // namespace dynlab::plot2d::detail
