// The layout log: what a figure put where, in the canvas's own points, so that a test can check
// the layout as geometry (no two labels overlap, no label or legend covers plotted data, nothing
// leaves the canvas) instead of comparing pictures. A canvas with a log attached (Canvas::
// set_layout_log) records every text box it draws, with the role its drawer gave it; the plots
// record their data (polylines, filled cells, a 3D figure's projected arm) through log_data.
//
// Example:
//   LayoutLog log;
//   Canvas canvas(Format::svg, {360, 240});
//   canvas.set_layout_log(&log);
//   plot.draw(canvas, {0, 0, 360, 240});
//   for (const std::string& p : layout_problems(log, {0, 0, 360, 240})) std::cout << p << "\n";
#pragma once

#include <string>
#include <vector>

#include "dynlab/plot2d/geometry.hpp"

namespace dynlab::plot2d {

/// What a text box is, for the checks: labels and legends must not cover data; a cell's value
/// sits on its cell by design; a legend's entries sit inside their legend's box.
enum class BoxRole { label, cell_value, legend, legend_entry };

struct LoggedBox {
  Rect box;
  BoxRole role = BoxRole::label;
  std::string text;  ///< the markup (empty for a legend frame)
  double size = 0;   ///< the text's size in the log's points (0 for a legend frame)
};

/// Plotted data: a polyline (one point: a marker) drawn inside `clip` (the plot area).
struct LoggedData {
  std::vector<Point> points;
  Rect clip{};
  double radius = 0;  ///< half the line width or the marker radius, points
};

struct LayoutLog {
  std::vector<LoggedBox> boxes;
  std::vector<LoggedData> data;
  /// Colour bars: the tick values each heat map's bar shows.
  std::vector<std::vector<double>> colorbar_ticks;
};

/// Every problem of the logged layout inside `canvas`, one sentence each (empty: none):
/// a box leaving the canvas, two boxes overlapping by more than `tolerance` points in both
/// directions, a label or legend box crossed by a data segment.
std::vector<std::string> layout_problems(const LayoutLog& log, const Rect& canvas,
                                         double tolerance = 0.5);

}  // namespace dynlab::plot2d
