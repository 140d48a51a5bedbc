// The layout log and its checks: text boxes are logged where they are drawn (whatever the
// transform), the checks find an overlap, a label over data and a box off the canvas, and heat
// maps choose their colour scale by the data's signs and show at least three colour-bar ticks.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/plot2d/plot2d.hpp"

using namespace dynlab::plot2d;

TEST_CASE("a canvas logs its text boxes in its own points, under any transform", "[layout]") {
  LayoutLog log;
  Canvas canvas(Format::png, {200, 100});  // 144 dpi: device pixels are half points
  canvas.set_layout_log(&log);
  const Rect drawn = canvas.draw_text("label", {10, 20}, Anchor::top_left, TextStyle{9});
  cairo_translate(canvas.cairo(), 50, 0);
  cairo_scale(canvas.cairo(), 0.5, 0.5);
  canvas.draw_text("half", {0, 0}, Anchor::top_left, TextStyle{9});
  REQUIRE(log.boxes.size() == 2);
  CHECK(log.boxes[0].box.x == Approx(drawn.x).margin(1e-9));
  CHECK(log.boxes[0].box.width == Approx(drawn.width).margin(1e-9));
  CHECK(log.boxes[1].box.x == Approx(50).margin(1e-9));
  CHECK(log.boxes[1].box.height == Approx(0.5 * canvas.measure_text("half", TextStyle{9}).height).epsilon(1e-9));
}

TEST_CASE("layout_problems finds overlaps, covered data and boxes off the canvas", "[layout]") {
  const Rect page{0, 0, 100, 100};
  LayoutLog log;
  log.boxes.push_back({{10, 10, 20, 10}, BoxRole::label, "a"});
  log.boxes.push_back({{50, 10, 20, 10}, BoxRole::label, "b"});
  CHECK(layout_problems(log, page).empty());

  LayoutLog overlap = log;
  overlap.boxes.push_back({{25, 15, 20, 10}, BoxRole::label, "c"});  // over a
  REQUIRE(layout_problems(overlap, page).size() == 1);
  CHECK_THAT(layout_problems(overlap, page)[0], Catch::Matchers::Contains("overlaps"));

  LayoutLog off = log;
  off.boxes.push_back({{95, 50, 20, 10}, BoxRole::label, "d"});
  REQUIRE(layout_problems(off, page).size() == 1);
  CHECK_THAT(layout_problems(off, page)[0], Catch::Matchers::Contains("leaves the canvas"));

  LayoutLog covered = log;
  covered.data.push_back({{{0, 15}, {100, 15}}, page, 0.5});  // a line through a and b
  CHECK(layout_problems(covered, page).size() == 2);
  LayoutLog clipped = log;
  clipped.data.push_back({{{0, 15}, {100, 15}}, {0, 30, 100, 70}, 0.5});  // drawn only below 30
  CHECK(layout_problems(clipped, page).empty());

  LayoutLog cells = log;  // a cell's value on its cell, a legend's entry in its legend: allowed
  cells.boxes.push_back({{12, 12, 5, 5}, BoxRole::cell_value, "1"});
  cells.boxes.push_back({{48, 8, 30, 20}, BoxRole::legend, ""});
  cells.boxes.push_back({{80, 40, 10, 5}, BoxRole::legend_entry, "x"});
  cells.boxes.push_back({{81, 42, 10, 5}, BoxRole::legend_entry, "y"});
  // The cell value overlaps label a, the legend overlaps label b, the two entries each other.
  CHECK(layout_problems(cells, page).size() == 3);
}

TEST_CASE("a line plot logs its series and legend, a legend placed over data is found",
          "[layout]") {
  LinePlot plot;
  std::vector<double> x, y;
  for (int i = 0; i <= 50; ++i) {
    x.push_back(i / 50.0);
    y.push_back(0.95);  // a flat line near the top of the plot
  }
  plot.add("flat", x, y);
  plot.add("other", x, std::vector<double>(x.size(), 0.0));
  plot.legend = LegendPlace::top_right;
  LayoutLog log;
  Canvas canvas(Format::svg, {300, 200});
  canvas.set_layout_log(&log);
  plot.draw(canvas, {0, 0, 300, 200});
  CHECK(log.data.size() >= 2);
  const auto problems = layout_problems(log, {0, 0, 300, 200});
  bool legend_on_data = false;
  for (const std::string& p : problems) legend_on_data |= p.find("legend") != std::string::npos;
  // The axis ends at 1, so the top-right legend lies on the line at 0.95.
  CHECK(legend_on_data);

  plot.legend = LegendPlace::best;
  LayoutLog best;
  Canvas again(Format::svg, {300, 200});
  again.set_layout_log(&best);
  plot.draw(again, {0, 0, 300, 200});
  CHECK(layout_problems(best, {0, 0, 300, 200}).empty());
}

TEST_CASE("heat maps: sequential for one-signed data, diverging around zero, 3+ bar ticks",
          "[layout][heatmap]") {
  HeatMap map;
  map.values = Eigen::MatrixXd::Constant(3, 3, 2.0);
  map.values(1, 1) = 5.5;
  CHECK_FALSE(map.diverging());
  auto [lo, hi] = map.color_range();
  CHECK(lo <= 2.0);
  CHECK(hi >= 5.5);
  CHECK(lo > 0);  // the range is the data's, not ±max
  // Distinct values get distinct colours (a ±5 diverging map made them all the same red).
  const Color a = map.cell_color(0, 0), b = map.cell_color(1, 1);
  CHECK(std::abs(a.luminance() - b.luminance()) > 0.3);

  map.values(0, 0) = -1;
  CHECK(map.diverging());
  CHECK(map.color_range().first == Approx(-map.color_range().second));
  map.scale = ColorScale::sequential;
  CHECK_FALSE(map.diverging());

  // Every limit from 10⁻⁴ to 10⁴ (and awkward ones between) gives at least three ticks.
  HeatMap any;
  any.values = Eigen::MatrixXd::Identity(2, 2);
  for (double limit = 1e-4; limit < 1e4; limit *= 1.37) {
    any.limit = limit;
    any.values(0, 1) = -limit;
    INFO("limit " << limit);
    CHECK(any.colorbar_ticks().size() >= 3);
  }
  HeatMap positive;
  positive.values = Eigen::MatrixXd::Constant(2, 2, 3.0);
  for (double top = 3.0001; top < 3000; top *= 1.41) {
    positive.values(0, 0) = top;
    INFO("range 3 .. " << top);
    CHECK(positive.colorbar_ticks().size() >= 3);
  }
}
