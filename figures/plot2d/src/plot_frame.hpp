// Private: the frame shared by the figures with axes (layout of title, axis labels, tick labels
// and plot area; axes, ticks and grid; legends; markers).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/plot2d/axes.hpp"
#include "dynlab/plot2d/canvas.hpp"
#include "dynlab/plot2d/style.hpp"
#include "dynlab/plot2d/ticks.hpp"

namespace dynlab::plot2d::detail {

TextStyle tick_text(const Theme& theme);
TextStyle label_text(const Theme& theme);
TextStyle title_text(const Theme& theme);

/// What a numeric axis must show before layout.
struct AxisRequest {
  double data_lo = 0;  ///< finite data range (after any headroom); lo > hi means "no data"
  double data_hi = 1;
  std::optional<double> fixed_lo{};
  std::optional<double> fixed_hi{};
  Scale scale = Scale::linear;
  bool include_zero = false;
  bool integer_steps = false;  ///< counts: never a step below 1
  bool extend = true;          ///< grow to the enclosing ticks
};

/// A numeric axis after layout: ticks, labels and the mapping to canvas coordinates.
struct Axis {
  Ticks ticks{};
  std::vector<std::string> labels{};
  Scale scale = Scale::linear;
  double c_lo = 0;  ///< canvas coordinate of ticks.lo
  double c_hi = 1;  ///< canvas coordinate of ticks.hi
  double map(double v) const;
};

Axis resolve_axis(const AxisRequest& request, int target_count);

struct FrameRequest {
  std::string title{};
  std::string x_label{};
  std::string y_label{};
  AxisRequest y{};
  std::optional<AxisRequest> x{};         ///< numeric x axis, or
  std::vector<std::string> categories{};  ///< categorical x axis
  double right_reserve = 0;               ///< pt kept free right of the plot (outside legend)
  double min_left = 0;                    ///< pt from the area's left edge to the plot, at least
};

struct Frame {
  Rect area{};  ///< the figure's rectangle
  Rect plot{};  ///< the data rectangle
  Axis x{};     ///< numeric x (unused for categories)
  Axis y{};
  bool categorical = false;
  std::vector<double> category_centers{};  ///< canvas x of each category
  double category_slot = 0;                ///< pt per category
};

Frame layout_frame(const Canvas& canvas, const Theme& theme, const Rect& area,
                   const FrameRequest& request);
/// Grid lines (under the data).
void draw_grid(Canvas& canvas, const Theme& theme, const Frame& frame, bool x_grid, bool y_grid);
/// Spines, ticks, tick labels, axis labels, title (over the data).
void draw_axes(Canvas& canvas, const Theme& theme, const Frame& frame, const FrameRequest& request);

/// One legend row.
struct LegendEntry {
  std::string label{};
  Color color{};
  Dash dash = Dash::solid;
  Marker marker = Marker::none;
  double width = 1.5;
  bool line = true;    ///< a line sample (with the marker, if any)
  bool patch = false;  ///< a filled patch instead (bars)
};

Size legend_size(const Canvas& canvas, const Theme& theme, const std::vector<LegendEntry>& entries);
/// The legend box for `place` (not none/best) inside `plot`, or right of it for outside_right.
Rect legend_box(LegendPlace place, const Rect& plot, Size size, const Theme& theme);
/// The inside corner with the lowest `cost`, and that cost.
std::pair<LegendPlace, double> best_legend_place(const Rect& plot, Size size, const Theme& theme,
                                                 const std::function<double(const Rect&)>& cost);
void draw_legend(Canvas& canvas, const Theme& theme, const Rect& box,
                 const std::vector<LegendEntry>& entries);

void draw_marker(cairo_t* cr, Marker marker, Point at, double size, const Color& color);

/// Clips `cr` to `rect` grown by `slack` (caller saves and restores).
void clip_to(cairo_t* cr, const Rect& rect, double slack);

}  // namespace dynlab::plot2d::detail
