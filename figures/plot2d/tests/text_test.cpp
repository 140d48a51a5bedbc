// Text: sizes on PDF (72 dpi, not pangocairo's 96), markup, scripts, anchoring.
#include <cairo-pdf.h>
#include <pango/pangocairo.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynlab/plot2d/canvas.hpp"
#include "dynlab/plot2d/ticks.hpp"
#include "dynlab/util/escape.hpp"
#include "image_checks.hpp"

using namespace dynlab::plot2d;
using Catch::Matchers::Contains;

// DejaVu Sans: ascent + descent = (1901 + 483) / 2048 em, cap height 1493 / 2048 em.
constexpr double line_em = 2384.0 / 2048.0;
constexpr double cap_em = 1493.0 / 2048.0;

TEST_CASE("DejaVu Sans is installed (the library's font)", "[text]") {
  PangoFontMap* map = pango_cairo_font_map_get_default();
  PangoFontFamily** families = nullptr;
  int n = 0;
  pango_font_map_list_families(map, &families, &n);
  bool found = false;
  for (int i = 0; i < n; ++i)
    found = found || std::string(pango_font_family_get_name(families[i])) == "DejaVu Sans";
  g_free(families);
  CHECK(found);
}

TEST_CASE("12 pt text on a PDF surface is 12 pt, not 16", "[text]") {
  Canvas pdf(Format::pdf, {200, 100});
  TextExtents e = pdf.measure_text("Hx", TextStyle{12});
  // A 12 pt em: the logical height is DejaVu's line height of 1.164 em (14.0 pt); at 96 dpi it
  // would be 18.6 pt.
  CHECK(e.height == Approx(12 * line_em).margin(0.25));
  CHECK(e.height < 16);
  TextExtents h = pdf.measure_text("H", TextStyle{12});
  CHECK(h.ink.height == Approx(12 * cap_em).margin(0.25));  // cap height 8.75 pt
  CHECK(e.baseline == Approx(12 * 1901.0 / 2048.0).margin(0.25));

  // The same on a caller's PDF context (the workbook's pages) and on PNG and SVG canvases.
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(nullptr, nullptr, 595, 842);
  cairo_t* cr = cairo_create(surface);
  {
    Canvas page = Canvas::wrap(cr);
    CHECK(page.measure_text("Hx", TextStyle{12}).height == Approx(e.height).epsilon(0.01));
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  for (Format f : {Format::png, Format::svg}) {
    Canvas c(f, {200, 100});
    CHECK(c.measure_text("Hx", TextStyle{12}).height == Approx(e.height).epsilon(0.01));
    CHECK(c.measure_text("τ₂ [N·m]", TextStyle{12}).width ==
          Approx(pdf.measure_text("τ₂ [N·m]", TextStyle{12}).width).epsilon(0.01));
  }
}

TEST_CASE("the PDF file itself sets 12 pt glyphs (checked with pdftotext)", "[text][files]") {
  REQUIRE(std::system("pdftotext -v >/dev/null 2>&1") == 0);  // poppler-utils: scripts/install-deps
  namespace fs = std::filesystem;
  fs::path dir = plot2d_test::scratch_dir();
  Canvas pdf(Format::pdf, {300, 100});
  pdf.draw_text("Torque", {20, 20}, Anchor::top_left, TextStyle{12});
  pdf.save(dir / "t.pdf");
  std::string cmd = "pdftotext -bbox " + (dir / "t.pdf").string() + " " + (dir / "t.html").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::stringstream html;
  html << std::ifstream(dir / "t.html").rdbuf();
  std::string s = html.str();
  auto number = [&](const std::string& key) {
    std::size_t p = s.find(key + "=\"");
    REQUIRE(p != std::string::npos);
    return std::stod(s.substr(p + key.size() + 2));
  };
  // Poppler's word box spans the font's ascent to descent: 1.164 × the size in points.
  double height = number("yMax") - number("yMin");
  CHECK(height == Approx(12 * line_em).margin(0.5));
  CHECK(number("xMin") == Approx(20).margin(1.5));
  fs::remove_all(dir);
}

TEST_CASE("markup: sub/superscripts shrink and shift on every surface", "[text]") {
  for (Format f : {Format::png, Format::pdf}) {
    Canvas c(f, {100, 100});
    TextStyle s{12};
    TextExtents plain = c.measure_text("x2", s);
    TextExtents sub = c.measure_text("x<sub>2</sub>", s);
    TextExtents sup = c.measure_text("x<sup>2</sup>", s);
    CHECK(sub.width < plain.width - 1);  // a smaller "2"
    // Ink relative to the baseline (the logical box grows with the scripts).
    auto top = [](const TextExtents& e) { return e.ink.y - e.baseline; };
    auto bottom = [](const TextExtents& e) { return e.ink.bottom() - e.baseline; };
    CHECK(bottom(sub) > bottom(plain) + 1);  // below the baseline
    CHECK(top(sup) < top(plain) - 1);        // above the digits' top
    TextExtents nested = c.measure_text("x<sup>a<sup>b</sup></sup>", s);
    CHECK(top(nested) < top(sup));
  }
}

TEST_CASE("malformed markup is an exception naming the markup", "[text]") {
  Canvas c(Format::png, {50, 50});
  CHECK_THROWS_WITH(c.measure_text("τ<sub>2", TextStyle{}),
                    Contains("invalid Pango markup") && Contains("τ<sub>2"));
  CHECK_THROWS_AS(c.draw_text("a & b", {0, 0}, Anchor::center, TextStyle{}), std::invalid_argument);
  CHECK_NOTHROW(c.draw_text(dynlab::escape_markup("a & b"), {0, 0}, Anchor::center, TextStyle{}));
}

TEST_CASE("draw_text puts the named anchor of the box at the point", "[text]") {
  Canvas c(Format::png, {200, 200});
  TextStyle s{10};
  TextExtents e = c.measure_text("Label", s);
  Rect tl = c.draw_text("Label", {10, 20}, Anchor::top_left, s);
  CHECK(tl.x == Approx(10));
  CHECK(tl.y == Approx(20));
  CHECK(tl.width == Approx(e.width));
  Rect br = c.draw_text("Label", {100, 100}, Anchor::bottom_right, s);
  CHECK(br.right() == Approx(100));
  CHECK(br.bottom() == Approx(100));
  Rect bl = c.draw_text("Label", {50, 50}, Anchor::baseline, s);
  CHECK(bl.y + e.baseline == Approx(50));
  CHECK(bl.center().x == Approx(50));
  TextStyle up = s;
  up.rotation = 90;
  Rect r = c.draw_text("Label", {100, 100}, Anchor::center, up);
  CHECK(r.width == Approx(e.height));
  CHECK(r.height == Approx(e.width));
  CHECK(r.center().x == Approx(100));
  // Outward: the box never covers the point, whatever the direction.
  for (Point d : {Point{1, 0}, Point{0, -1}, Point{-1, 1}, Point{0.3, 0.9}}) {
    Point at{100, 100};
    Rect o = c.draw_text_outward("F<sub>2</sub>", at, d, 2, s);
    CHECK_FALSE(o.inset(0.01).contains(at));
  }
}

TEST_CASE("anchor helpers", "[text]") {
  CHECK(anchor_facing({1, 0}) == Anchor::left);
  CHECK(anchor_facing({0, -1}) == Anchor::bottom);
  CHECK(anchor_facing({1, -1}) == Anchor::bottom_left);
  CHECK(anchor_facing({-1, 0.1}) == Anchor::right);
  CHECK(anchor_facing({0, 1}) == Anchor::top);
  CHECK(anchor_facing({0, 0}) == Anchor::center);
  Rect box{10, 20, 100, 50};
  CHECK(anchor_point(box, Anchor::bottom_right).x == 110);
  CHECK(anchor_point(box, Anchor::bottom_right).y == 70);
  CHECK(anchor_point(box, Anchor::center).y == 45);
  CHECK(anchor_point(box, Anchor::baseline_left, 12).y == 32);
}
