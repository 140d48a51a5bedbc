// Line plots: several series over shared axes with nice ticks, optional log y axis, markers,
// legend, grid and title. Points with NaN y (or y ≤ 0 on a log axis) break the line, so a
// difference that is exactly 0 shows as a gap rather than falling off the axis.
//
// Example (torques along a trajectory):
//   LinePlot plot;
//   plot.title = "Joint torques along jtraj(q<sub>z</sub>, q<sub>r</sub>)";
//   plot.x.label = "t [s]";
//   plot.y.label = "τ [N·m]";
//   plot.add("τ<sub>1</sub>", t, tau1);
//   plot.add("τ<sub>2</sub>", t, tau2, SeriesStyle{{}, Dash::dashed});
//   save_figure(plot, "tau.pdf", {360, 220});
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/plot2d/axes.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/plot2d/style.hpp"

namespace dynlab::plot2d {

/// How a series is drawn. Unset colour: `series_color(index)`; width 0: the theme's line width;
/// Dash::solid with `line = false` draws markers only.
struct SeriesStyle {
  std::optional<Color> color{};
  Dash dash = Dash::solid;
  Marker marker = Marker::none;
  double width = 0;
  bool line = true;
};

/// One data series: legend label (markup; empty keeps it out of the legend) and points.
struct Series {
  std::string label{};
  std::vector<double> x{};
  std::vector<double> y{};
  SeriesStyle style{};
};

/// A line plot. Configure through the public members, add series, then draw or save.
class LinePlot : public Figure {
 public:
  std::string title{};                     ///< markup, empty for none
  AxisOptions x{};                         ///< horizontal axis
  AxisOptions y{};                         ///< vertical axis; Scale::log for tiny errors (≈1e-12)
  LegendPlace legend = LegendPlace::best;  ///< shown when some series has a label
  /// The plot area starts at least this many points from the left edge of the figure's area:
  /// stacked panels given the same value have their axes line up. 0: as the tick labels need.
  double min_plot_left = 0;
  /// The same on the right: at least this many points kept right of the plot area (where an
  /// outside legend goes). Stacked panels given equal values and outside legends no wider than
  /// it share their x-axis.
  double min_plot_right = 0;
  Theme theme{};

  /// Adds a series; x and y must have the same length (std::invalid_argument naming the series
  /// otherwise). Example: `plot.add("τ<sub>1</sub>", t, tau1);`
  LinePlot& add(std::string label, std::vector<double> x_values, std::vector<double> y_values,
                const SeriesStyle& style = {});
  /// Adds a series from Eigen vectors, e.g. columns of a trajectory: `plot.add("q₂", t, Q.col(1));`
  LinePlot& add_eigen(std::string label, const Eigen::VectorXd& x_values,
                      const Eigen::VectorXd& y_values, const SeriesStyle& style = {});
  /// The series added so far: `plot.series().size()`.
  const std::vector<Series>& series() const { return series_; }

  /// Draws axes, grid, series and legend inside `area`: `plot.draw(canvas, {0, 0, 360, 220});`
  void draw(Canvas& canvas, const Rect& area) const override;

 private:
  std::vector<Series> series_{};
};

}  // namespace dynlab::plot2d
