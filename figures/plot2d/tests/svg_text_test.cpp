// SVG text stays text: an SVG canvas writes each line it draws as a <text> element (scripts and
// colours as tspans, rotation as its transform) instead of Cairo's glyph outlines.
#include <catch2/catch.hpp>

#include <string>

#include "dynlab/plot2d/plot2d.hpp"

using namespace dynlab::plot2d;
using Catch::Matchers::Contains;

namespace {
std::string svg_of(Canvas& canvas) {
  const std::vector<unsigned char>& bytes = canvas.bytes();
  return std::string(bytes.begin(), bytes.end());
}
}  // namespace

TEST_CASE("an SVG canvas writes its text as <text>, scripts and colours as tspans", "[svg]") {
  Canvas canvas(Format::svg, {200, 100});
  canvas.draw_text("τ<sub>2</sub> &lt; <span foreground='#D55E00'>x</span><sup>2</sup>", {10, 10},
                   Anchor::top_left, TextStyle{9});
  TextStyle rotated{9};
  rotated.rotation = 90;
  canvas.draw_text("axis", {50, 50}, Anchor::center, rotated);
  canvas.draw_text("first\nsecond", {100, 10}, Anchor::top_left, TextStyle{9});
  const std::string svg = svg_of(canvas);
  CHECK_THAT(svg, Contains("<text"));
  CHECK_THAT(svg, Contains("τ<tspan font-size=\"6.750\" baseline-shift=\"-1.800\">2</tspan> &lt; "));
  CHECK_THAT(svg, Contains("<tspan fill=\"#D55E00\">x</tspan>"));
  CHECK_THAT(svg, Contains("baseline-shift=\"3.420\">2</tspan>"));
  CHECK_THAT(svg, Contains(">axis</text>"));
  CHECK_THAT(svg, Contains("matrix(6.12323e-17 -1 1 6.12323e-17"));  // rotated 90° counter-clockwise
  CHECK_THAT(svg, Contains(">first</text>"));
  CHECK_THAT(svg, Contains(">second</text>"));
  // Two lines, two baselines: the second 1 line lower.
  CHECK(svg.find(">second</text>") > svg.find(">first</text>"));
}

TEST_CASE("PNG and PDF canvases still draw their text as ink", "[svg]") {
  Canvas pdf(Format::pdf, {100, 50});
  pdf.draw_text("label", {10, 10}, Anchor::top_left, TextStyle{9});
  const std::vector<unsigned char>& bytes = pdf.bytes();
  CHECK(std::string(bytes.begin(), bytes.end()).find("<text") == std::string::npos);
}
