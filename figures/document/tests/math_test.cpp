// The maths path of the document engine: accents are ink over their base glyph (in displayed
// maths and in body text), pre-scripts stack, d/dt is a stacked fraction, matrices align on the
// decimal point with U+2212, no text is set below 7 pt, and the plain notation loses its "_".
#include <cairo-pdf.h>
#include <cairo.h>

#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "dynlab/document/document.hpp"
#include "dynlab/document/math.hpp"
#include "dynlab/document/pdf_output.hpp"
#include "dynlab/document/plain_math.hpp"
#include "shell_output.hpp"

using dynlab::document::Document;
using dynlab::document::MathBox;
using dynlab::document::MathItem;
using dynlab::document::PageStyle;
using dynlab::document::TextStyle;
using dynlab::document::typeset_math;

using dynlab::test::shell_output;

namespace {

constexpr double scale = 8;  // pixels per point of the test images

/// A white image of a small page region, drawn at `scale` pixels per point.
struct Canvas {
  cairo_surface_t* s;
  Canvas() {
    s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(200 * scale),
                                   static_cast<int>(120 * scale));
    cairo_surface_set_device_scale(s, scale, scale);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_destroy(cr);
  }
  ~Canvas() { cairo_surface_destroy(s); }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  bool ink(int px, int py) const {
    cairo_surface_flush(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    const unsigned char* p = d + py * stride + px * 4;
    return p[0] < 128 && p[1] < 128 && p[2] < 128;
  }
  /// The ink's bounding box in pixels; empty (x0 > x1) when there is none.
  struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  };
  Box ink_box(int y_from = 0, int y_to = 1 << 30) const {
    Box b;
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    for (int y = std::max(0, y_from); y < std::min(h, y_to); ++y)
      for (int x = 0; x < w; ++x)
        if (ink(x, y)) {
          b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
          b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
        }
    return b;
  }
};

/// Draws `markup` as displayed maths at (20, 60) (its baseline) on a fresh canvas.
void draw_math(Canvas& c, const std::string& markup) {
  Document d(c.s, PageStyle{}, true);
  cairo_set_source_rgb(d.cr(), 0, 0, 0);
  const MathBox b = typeset_math(d, markup);
  b.draw(20, 60);
}

/// Draws `markup` as body text with its top-left corner at (20, 40) on a fresh canvas.
void draw_text(Canvas& c, const std::string& markup) {
  Document d(c.s, PageStyle{}, true);
  d.place(markup, TextStyle{}, 20, 40, 150);
}

const std::vector<std::pair<std::string, std::string>> accented = {
    {"θ̇", "θ"}, {"Ω̇", "Ω"}, {"V̇", "V"}, {"ω̇", "ω"}, {"v̇", "v"}, {"θ̈", "θ"}, {"q̇", "q"}, {"Θ̇", "Θ"}, {"Ẑ", "Z"}};

/// The accent of `with` is ink above the base glyph (drawn alone as `without`), over it.
void check_accent(void (*draw)(Canvas&, const std::string&), const std::string& with,
                  const std::string& without) {
  Canvas a, b;
  draw(a, with);
  draw(b, without);
  const Canvas::Box base = b.ink_box();
  REQUIRE(base.x1 > base.x0);
  const Canvas::Box above = a.ink_box(0, base.y0 - 1);  // strictly above the base's ink
  INFO(with << ": base ink x " << base.x0 << ".." << base.x1 << " y from " << base.y0);
  REQUIRE(above.x1 >= above.x0);                        // there is ink above
  const int w = base.x1 - base.x0;
  CHECK(above.y1 < base.y0);
  CHECK(above.x0 >= base.x0 - w / 4);  // and it is over the base, not beside it
  CHECK(above.x1 <= base.x1 + w / 2);
  CHECK(base.y0 - above.y1 < 3 * scale);  // close to it (within 3 pt)
}

}  // namespace

TEST_CASE("each accented symbol of displayed maths shows its accent as ink over its base",
          "[document][math]") {
  for (const auto& [with, without] : accented) check_accent(draw_math, with, without);
  // with scripts around it, as the chapters write it
  check_accent(draw_math, "<sup>A</sup>Ω̇<sub>B</sub>", "<sup>A</sup>Ω<sub>B</sub>");
}

TEST_CASE("each accented symbol of body text shows its accent as ink over its base",
          "[document][math]") {
  for (const auto& [with, without] : accented) check_accent(draw_text, with, without);
}

TEST_CASE("pre-scripts stack before their base, d/dt is a stacked fraction", "[document][math]") {
  auto out = dynlab::document::PdfOutput::discard();
  Document d(out.surface(), PageStyle{}, true);
  const double s = dynlab::document::script_size(dynlab::document::MathFonts::size);
  const MathBox a = typeset_math(d, "A", s), b = typeset_math(d, "B", s), r = typeset_math(d, "R");
  const MathBox pre = typeset_math(d, "<sup>A</sup><sub>B</sub>R");
  CHECK(pre.w < a.w + b.w + r.w - 0.5 * std::min(a.w, b.w));  // A over B, not beside it
  CHECK(pre.w >= std::max(a.w, b.w) + r.w);
  const MathBox frac = typeset_math(d, "d/dt"), inline_d = typeset_math(d, "d / dt");
  CHECK(frac.w < inline_d.w);
  CHECK(frac.asc + frac.desc > 1.6 * (inline_d.asc + inline_d.desc));
  // a slash with spaces around it stays inline
  CHECK(inline_d.asc + inline_d.desc < 1.3 * (r.asc + r.desc));
}

TEST_CASE("pre-scripts in body text stack before their base, as in displayed maths", "[document][math]") {
  // Body text and table cells are Pango layouts, which set <sup>A</sup><sub>B</sub> side by side.
  auto width = [](const std::string& markup) {
    Canvas c;
    draw_text(c, markup);
    const Canvas::Box b = c.ink_box();
    REQUIRE(b.x1 > b.x0);
    return (b.x1 - b.x0) / scale;
  };
  const double pre = width("<sup>A</sup><sub>B</sub>R"), a = width("<sup>A</sup>R"), b = width("<sub>B</sub>R");
  const double side = width("<sup>A</sup>R<sub>B</sub>") ;  // A and B as wide as side by side
  INFO("stacked " << pre << " pt, A R " << a << " pt, B R " << b << " pt, A R B " << side << " pt");
  CHECK(pre <= std::max(a, b) + 0.25);  // B under A: no wider than the wider script with R
  CHECK(pre < side - 2);
  // after an opening bracket and in a run of text too; a script after a letter is a post-script
  CHECK(width("(<sup>A</sup><sub>B</sub>R") < width("(<sup>A</sup>R<sub>B</sub>") - 2);
  CHECK(width("x<sup>A</sup><sub>B</sub>R") > width("x<sup>A</sup>R") + 2);
  // the paragraph path (drawn line by line) stacks them too
  auto paragraph_width = [](const std::string& markup) {
    Canvas c;
    Document d(c.s, PageStyle{}, true);
    d.new_page();
    d.paragraph(markup, "DejaVu Serif 10");
    const Canvas::Box bx = c.ink_box();
    REQUIRE(bx.x1 > bx.x0);
    return (bx.x1 - bx.x0) / scale;
  };
  CHECK(paragraph_width("<sup>A</sup><sub>B</sub>R") < paragraph_width("<sup>A</sup>R<sub>B</sub>") - 2);
}

TEST_CASE("lim has its limit under it, not as a subscript", "[document][math]") {
  auto out = dynlab::document::PdfOutput::discard();
  Document d(out.surface(), PageStyle{}, true);
  const double s = dynlab::document::script_size(dynlab::document::MathFonts::size);
  const MathBox lim = typeset_math(d, "lim"), limit = typeset_math(d, "Δt→0", s);
  const MathBox with = typeset_math(d, "lim<sub>Δt→0</sub>");
  INFO("lim " << lim.w << " pt, limit " << limit.w << " pt, together " << with.w << " pt");
  CHECK(with.w == Approx(std::max(lim.w, limit.w)).margin(1e-9));  // one above the other
  CHECK(with.desc > lim.desc + 0.8 * (limit.asc + limit.desc) * 0.5);  // the limit hangs below
  CHECK(with.asc == Approx(lim.asc).margin(1e-9));
  // a subscript of another word stays a subscript, beside its base
  const MathBox x = typeset_math(d, "x"), xs = typeset_math(d, "x<sub>Δt→0</sub>");
  CHECK(xs.w > x.w + 0.9 * limit.w);
  const MathBox slim = typeset_math(d, "slim<sub>Δt→0</sub>");  // not the word lim
  CHECK(slim.w > typeset_math(d, "slim").w + 0.9 * limit.w);
}

TEST_CASE("a relation sign written as an escaped less-than keeps the rest of the equation, words set upright",
          "[document][math]") {
  auto out = dynlab::document::PdfOutput::discard();
  Document d(out.surface(), PageStyle{}, true);
  const MathBox lt = typeset_math(d, "q &lt; 0"), all = typeset_math(d, "q &lt; 0,  none at rest");
  CHECK(all.w > lt.w + typeset_math(d, "none").w);
  // a word of text is upright, as wide as the upright font sets it (not the italic)
  const MathBox word = typeset_math(d, "rest");
  {
    dynlab::document::LayoutPtr l = d.layout("rest", dynlab::document::MathFonts::upright + " " +
                                       std::to_string(dynlab::document::MathFonts::size), 0);
    CHECK(word.w == Approx(Document::width_of(l.get())).margin(1e-6));
  }
  // a symbol with its accent (two bytes more) is still a symbol: italic, as wide as q̇ in italic
  dynlab::document::LayoutPtr qi = d.layout("q̇", dynlab::document::MathFonts::italic + " " +
                                                     std::to_string(dynlab::document::MathFonts::size), 0);
  CHECK(typeset_math(d, "q̇").w == Approx(Document::width_of(qi.get())).margin(1e-6));
}

TEST_CASE("no text is set below 7 pt, nested scripts included", "[document][math]") {
  auto out = dynlab::document::PdfOutput::discard();
  Document d(out.surface(), PageStyle{});
  d.new_page();
  d.equations({"<sup>i+1</sup>v̇<sub>C<sub>i+1</sub></sub>\t = m<sub>i+1</sub>"}, "1.1");
  d.math_row({MathItem::t("M = "), MathItem::m({{"-1.5", "2"}, {"3", "0.25"}})});
  // Pango's own nested scripts in a table's 8.5 pt text came out at 4.2 pt
  d.table({"Symbol", "Meaning"}, {{"<sup>i</sup>P<sub>C<sub>i</sub></sub>", "centre of mass"}},
          {0.3, 0.7});
  d.paragraph("x<sub>a<sub>b<sub>c</sub></sub></sub>", "DejaVu Sans 9.5");
  REQUIRE(d.smallest_text() > 0);
  CHECK(d.smallest_text() >= dynlab::document::MathFonts::min_size - 1e-9);
}

namespace {


/// pdftotext -bbox's words: text and right edge.
std::vector<std::pair<std::string, double>> words(const std::string& pdf) {
  std::vector<std::pair<std::string, double>> out;
  std::istringstream in(shell_output("pdftotext -bbox " + pdf + " -"));
  std::string l;
  while (std::getline(in, l)) {
    const auto xmax = l.find("xMax=\"");
    const auto open = l.find('>'), close = l.find("</word>");
    if (l.find("<word") == std::string::npos || xmax == std::string::npos) continue;
    out.emplace_back(l.substr(open + 1, close - open - 1), std::stod(l.substr(xmax + 6)));
  }
  return out;
}

}  // namespace

TEST_CASE("a matrix column aligns on the decimal point and prints U+2212", "[document][math]") {
  const std::string pdf = "/tmp/document-math-test-" + std::to_string(::getpid()) + ".pdf";
  {
    auto out = dynlab::document::PdfOutput::file(pdf, {"t", "t", "t", "t"});
    {
      Document d(out.surface(), PageStyle{});
      d.new_page();
      d.math_row({MathItem::t("M = "), MathItem::m({{"-12.50"}, {"3.25"}, {"100.75"}})});
    }
    out.finish();
  }
  const auto ws = words(pdf);
  std::remove(pdf.c_str());
  std::vector<double> right;
  bool minus = false, hyphen = false;
  for (const auto& [text, x] : ws) {
    if (text.find(".") != std::string::npos) right.push_back(x);
    minus = minus || text.find("−12.50") != std::string::npos;
    hyphen = hyphen || text.find('-') != std::string::npos;
  }
  REQUIRE(right.size() == 3);
  CHECK(minus);
  CHECK_FALSE(hyphen);
  // the fractions have two digits each: decimal-aligned, their right edges line up
  CHECK(right[1] == Approx(right[0]).margin(0.3));
  CHECK(right[2] == Approx(right[0]).margin(0.3));
}

TEST_CASE("the plain notation's underscores become subscripts", "[document][math]") {
  using dynlab::document::plain_math_markup;
  CHECK(plain_math_markup("ᴬV̇_BORG + ᴬ_BR ᴮQ") ==
        "<sup>A</sup>V̇<sub>BORG</sub> + <sup>A</sup><sub>B</sub>R <sup>B</sup>Q");
  CHECK(plain_math_markup("τ = J_pᵀ F, F_tip") ==
        "τ = J<sub>p</sub><sup>T</sup> F, F<sub>tip</sub>");
  CHECK(plain_math_markup("a < b & c") == "a &lt; b &amp; c");
  CHECK(plain_math_markup("ⁱ⁺¹ωᵢ₊₁ = ⁱ⁺¹ᵢR") ==
        "<sup>i+1</sup>ω<sub>i+1</sub> = <sup>i+1</sup><sub>i</sub>R");
  // A lone ² or ³ keeps its glyph (the text layer reads "rad/s²"); in a run it is a script.
  CHECK(plain_math_markup("q̈ = d²q/ds² · 1/T² (rad/s²)") == "q̈ = d²q/ds² · 1/T² (rad/s²)");
  CHECK(plain_math_markup("x⁻² + y³ᵀ") == "x<sup>−2</sup> + y<sup>3T</sup>");
}

TEST_CASE("the plain notation as bookmark text: Unicode subscripts where Unicode has them",
          "[document][math]") {
  using dynlab::document::plain_math_text;
  CHECK(plain_math_text("Worked example: the Puma 560 at q_n") == "Worked example: the Puma 560 at qₙ");
  CHECK(plain_math_text("q_r, q_s, τ_2, x_10") == "qᵣ, qₛ, τ₂, x₁₀");
  // no subscript z, no capital subscripts: as written, never half converted
  CHECK(plain_math_text("q_z to q_r") == "q_z to qᵣ");
  CHECK(plain_math_text("V_BORG, F_tip, _, a_") == "V_BORG, Fₜᵢₚ, _, a_");
  CHECK(plain_math_text("Theory") == "Theory");
}
