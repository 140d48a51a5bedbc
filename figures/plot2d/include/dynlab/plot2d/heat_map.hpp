// Heat maps of a matrix (e.g. the mass matrix M(q), or the error of a student's M): cells coloured
// by a diverging map centred at zero when the data has both signs (zero is then meaningful), by a
// sequential map over the data's range when it is one-signed, the value printed in each cell, row and column labels, and a
// colour bar.
//
// Example:
//   HeatMap map;
//   map.values = M;                                     // Eigen::MatrixXd, 6 × 6
//   map.title = "M(q<sub>n</sub>) [kg·m²]";
//   map.row_labels = map.column_labels = {"1", "2", "3", "4", "5", "6"};
//   map.cell_format = "%.3f";
//   save_figure(map, "mass_matrix.svg", {360, 300});
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/plot2d/colormap.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/plot2d/style.hpp"

namespace dynlab::plot2d {

/// Which colour map a heat map uses. `automatic`: diverging around 0 when the finite values have
/// both signs, sequential over their range when they are one-signed.
enum class ColorScale { automatic, diverging, sequential };

/// A matrix drawn as coloured cells.
class HeatMap : public Figure {
 public:
  Eigen::MatrixXd values{};               ///< NaN cells are drawn hatched grey with no number
  std::string title{};                    ///< markup, empty for none
  std::vector<std::string> row_labels{};  ///< markup, left of the rows (empty or one per row)
  std::vector<std::string>
      column_labels{};               ///< markup, above the columns (empty or one per column)
  std::string cell_format = "%.3f";  ///< printf-style; empty prints no numbers
  std::optional<double> limit{};     ///< diverging scale ±limit; unset: max |value|
  /// Sequential scale [lo, hi] (e.g. shared by panels); unset: the data's range, widened to the
  /// colour bar's outer ticks.
  std::optional<double> range_lo{}, range_hi{};
  ColorScale scale = ColorScale::automatic;
  DivergingColormap colormap{};
  SequentialColormap sequential{};
  bool colorbar = true;
  std::string colorbar_label{};  ///< markup beside the colour bar, e.g. "kg·m²"
  bool square_cells = true;      ///< false stretches cells to fill the area
  Theme theme{};

  /// The ± limit the colours use (`limit` or max |value|; 1 for an all-zero matrix):
  /// `double L = map.color_limit();`
  double color_limit() const;
  /// Whether the colours diverge around zero (`scale`, or for automatic the data's signs).
  bool diverging() const;
  /// The values at the ends of the colour scale: ±color_limit() if diverging, else the range.
  std::pair<double, double> color_range() const;
  /// The colour bar's tick values (at least 3 for any range).
  std::vector<double> colorbar_ticks() const;
  /// The colour of cell (row, col): `Color c = map.cell_color(0, 1);`
  Color cell_color(Eigen::Index row, Eigen::Index col) const;

  /// Draws the map inside `area` (throws std::invalid_argument on a label count mismatch or an
  /// empty matrix): `map.draw(canvas, {0, 0, 360, 300});`
  void draw(Canvas& canvas, const Rect& area) const override;
};

}  // namespace dynlab::plot2d
