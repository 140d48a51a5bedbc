// The layout of every figure, as geometry: each figure drawn with a layout log attached records
// its text boxes and its data; no two boxes overlap, no label or legend covers data, nothing
// leaves the canvas, every heat map's colour bar has at least 3 ticks, each 3D view's arm fills
// at least 60 % of the view's shorter side with a margin, and jtraj's panels share their x-axis.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "dynlab/figures/figures.hpp"
#include "dynlab/plot2d/layout_log.hpp"
#include "dynlab/plot2d/type_scale.hpp"

using namespace dynlab;

namespace {

figures::Context& layout_context() {
  static figures::Context* ctx = new figures::Context(0.3);  // small renders: the layout scales with the page
  return *ctx;
}

/// The figure drawn on an SVG canvas of its natural size, with everything it logged.
plot2d::LayoutLog logged(const figures::FigureSpec& spec, plot2d::Rect& page) {
  figures::Context& ctx = layout_context();
  const plot2d::Size size = figures::natural_size(spec, ctx);
  page = {0, 0, size.width, size.height};
  auto figure = figures::build(ctx, spec.name);
  plot2d::LayoutLog log;
  plot2d::Canvas canvas(plot2d::Format::svg, size);
  canvas.set_layout_log(&log);
  figure->draw(canvas, page);
  return log;
}

plot2d::Rect bounds(const std::vector<plot2d::Point>& points) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const plot2d::Point& p : points) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

TEST_CASE("every figure: no overlapping labels, no label over data, nothing off the canvas",
          "[figures][layout]") {
  for (const figures::FigureSpec& spec : figures::registry()) {
    plot2d::Rect page;
    const plot2d::LayoutLog log = logged(spec, page);
    INFO(spec.name);
    CHECK(!log.boxes.empty());
    CHECK(!log.data.empty());
    const std::vector<std::string> problems = plot2d::layout_problems(log, page);
    std::string all;
    for (const std::string& p : problems) all += "\n  " + p;
    INFO("problems:" << all);
    CHECK(problems.empty());
  }
}

TEST_CASE("one type scale: no text under 7 pt, 3D captions at least 8 pt when printed",
          "[figures][layout]") {
  for (const figures::FigureSpec& spec : figures::registry()) {
    plot2d::Rect page;
    const plot2d::LayoutLog log = logged(spec, page);
    INFO(spec.name);
    // A plot is printed at its natural size; a render at the print width of 3D figures.
    const double to_print =
        spec.kind == figures::Kind::plot ? 1 : figures::render_print_width_pt / page.width;
    for (const plot2d::LoggedBox& b : log.boxes) {
      if (b.size == 0) continue;
      INFO("'" << b.text << "' at " << b.size * to_print << " pt");
      CHECK(b.size * to_print >=
            (spec.kind == figures::Kind::plot ? plot2d::min_text_pt : plot2d::min_render_text_pt) - 1e-9);
    }
  }
}

TEST_CASE("every heat map has a colour bar with at least 3 ticks", "[figures][layout]") {
  // How many heat maps each figure draws.
  const std::map<std::string, std::size_t> maps{
      {"inertia-qn", 1}, {"payload-effect", 3}, {"inertia-q2q3", 2}, {"coriolis-qn", 1}};
  for (const auto& [name, count] : maps) {
    plot2d::Rect page;
    const plot2d::LayoutLog log = logged(figures::find(name), page);
    INFO(name);
    CHECK(log.colorbar_ticks.size() == count);
    for (const std::vector<double>& ticks : log.colorbar_ticks) CHECK(ticks.size() >= 3);
  }
}

TEST_CASE("each 3D view's subject fills at least 60 % of its shorter side, with a margin",
          "[figures][layout]") {
  for (const figures::FigureSpec& spec : figures::registry()) {
    if (spec.kind != figures::Kind::render) continue;
    plot2d::Rect page;
    const plot2d::LayoutLog log = logged(spec, page);
    INFO(spec.name);
    REQUIRE(!log.data.empty());
    for (const plot2d::LoggedData& view : log.data) {
      const plot2d::Rect box = bounds(view.points), frame = view.clip;
      const double shorter = std::min(frame.width, frame.height);
      INFO("projected box " << box.x << ", " << box.y << ", " << box.width << " x " << box.height
                            << " in view " << frame.x << ", " << frame.y << ", " << frame.width
                            << " x " << frame.height);
      CHECK(std::max(box.width, box.height) >= 0.6 * shorter);
      const double margin = 0.02 * shorter;
      CHECK(box.x >= frame.x + margin);
      CHECK(box.y >= frame.y + margin);
      CHECK(box.right() <= frame.right() - margin);
      CHECK(box.bottom() <= frame.bottom() - margin);
    }
  }
}

TEST_CASE("jtraj's three panels share their x-axis", "[figures][layout]") {
  plot2d::Rect page;
  const plot2d::LayoutLog log = logged(figures::find("jtraj"), page);
  REQUIRE(!log.data.empty());
  const plot2d::Rect first = log.data.front().clip;
  int panels = 0;
  double last_y = -1;
  for (const plot2d::LoggedData& d : log.data) {
    CHECK(d.clip.x == Approx(first.x).margin(0.01));
    CHECK(d.clip.width == Approx(first.width).margin(0.01));
    if (d.clip.y != last_y) ++panels;
    last_y = d.clip.y;
  }
  CHECK(panels == 3);
}

TEST_CASE("the type scale's default resolution is the canvas's", "[figures][layout]") {
  CHECK(plot2d::CanvasOptions{}.dpi == plot2d::default_dpi);
}
