// Line plots.
#include "dynlab/plot2d/line_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot_frame.hpp"

namespace dynlab::plot2d {

namespace {

bool usable(double v, Scale scale) {
  return std::isfinite(v) && (scale == Scale::linear || v > 0);
}

// The drawable runs of a series: consecutive usable points; an unusable one breaks the line.
std::vector<std::vector<Point>> runs(const Series& s, const detail::Frame& f, Scale xs, Scale ys) {
  std::vector<std::vector<Point>> out(1);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (usable(s.x[i], xs) && usable(s.y[i], ys)) {
      out.back().push_back({f.x.map(s.x[i]), f.y.map(s.y[i])});
    } else if (!out.back().empty()) {
      out.emplace_back();
    }
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

}  // namespace

LinePlot& LinePlot::add(std::string label, std::vector<double> x_values,
                        std::vector<double> y_values, const SeriesStyle& style) {
  if (x_values.size() != y_values.size()) {
    throw std::invalid_argument(
        fmt::format("LinePlot::add: series '{}' has {} x values but {} y "
                    "values",
                    label, x_values.size(), y_values.size()));
  }
  series_.push_back(Series{std::move(label), std::move(x_values), std::move(y_values), style});
  return *this;
}

LinePlot& LinePlot::add_eigen(std::string label, const Eigen::VectorXd& x_values,
                              const Eigen::VectorXd& y_values, const SeriesStyle& style) {
  return add(std::move(label),
             std::vector<double>(x_values.data(), x_values.data() + x_values.size()),
             std::vector<double>(y_values.data(), y_values.data() + y_values.size()), style);
}

void LinePlot::draw(Canvas& canvas, const Rect& area) const {
  detail::FrameRequest req;
  req.title = title;
  req.x_label = x.label;
  req.y_label = y.label;
  detail::AxisRequest xr, yr;
  xr.data_lo = yr.data_lo = 1;
  xr.data_hi = yr.data_hi = 0;  // empty
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!usable(s.x[i], x.scale) || !usable(s.y[i], y.scale)) continue;
      if (xr.data_lo > xr.data_hi) {
        xr.data_lo = xr.data_hi = s.x[i];
        yr.data_lo = yr.data_hi = s.y[i];
      }
      xr.data_lo = std::min(xr.data_lo, s.x[i]);
      xr.data_hi = std::max(xr.data_hi, s.x[i]);
      yr.data_lo = std::min(yr.data_lo, s.y[i]);
      yr.data_hi = std::max(yr.data_hi, s.y[i]);
    }
  }
  xr.fixed_lo = x.min;
  xr.fixed_hi = x.max;
  xr.scale = x.scale;
  yr.fixed_lo = y.min;
  yr.fixed_hi = y.max;
  yr.scale = y.scale;
  req.x = xr;
  req.y = yr;
  req.min_left = min_plot_left;

  std::vector<detail::LegendEntry> entries;
  std::vector<Color> colors;
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    colors.push_back(s.style.color.value_or(series_color(static_cast<int>(i))));
    double w = s.style.width > 0 ? s.style.width : theme.line_width;
    if (!s.label.empty()) {
      entries.push_back({s.label, colors.back(), s.style.dash, s.style.marker, w, s.style.line});
    }
  }
  bool with_legend = legend != LegendPlace::none && !entries.empty();
  Size lsize = with_legend ? detail::legend_size(canvas, theme, entries) : Size{};
  LegendPlace place = legend;
  if (with_legend && place == LegendPlace::outside_right) {
    req.right_reserve = lsize.width + theme.base_size;
  }
  req.right_reserve = std::max(req.right_reserve, min_plot_right);
  detail::Frame frame = detail::layout_frame(canvas, theme, area, req);

  if (with_legend && place == LegendPlace::best) {
    // Count the (densely sampled) data points each inside corner would cover.
    std::vector<Point> samples;
    for (const Series& s : series_) {
      for (const auto& run : runs(s, frame, x.scale, y.scale)) {
        for (std::size_t i = 0; i < run.size(); ++i) {
          samples.push_back(run[i]);
          if (i + 1 == run.size() || !s.style.line) continue;
          Point d = run[i + 1] - run[i];
          int n = static_cast<int>(std::hypot(d.x, d.y) / 3);
          for (int k = 1; k < n; ++k) samples.push_back(run[i] + (double(k) / n) * d);
        }
      }
    }
    auto cost = [&](const Rect& box) {
      Rect grown = box.inset(-2);
      return static_cast<double>(std::count_if(samples.begin(), samples.end(),
                                               [&](Point p) { return grown.contains(p); }));
    };
    auto [corner, covered] = detail::best_legend_place(frame.plot, lsize, theme, cost);
    place = corner;
    if (covered > 0) {  // every corner hides data: move the legend out
      place = LegendPlace::outside_right;
      req.right_reserve = std::max(lsize.width + theme.base_size, min_plot_right);
      frame = detail::layout_frame(canvas, theme, area, req);
    }
  }

  detail::draw_grid(canvas, theme, frame, x.grid, y.grid);
  cairo_t* cr = canvas.cairo();
  cairo_save(cr);
  detail::clip_to(cr, frame.plot, std::max(theme.line_width, theme.marker_size / 2) + 0.5);
  for (std::size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    double w = s.style.width > 0 ? s.style.width : theme.line_width;
    auto parts = runs(s, frame, x.scale, y.scale);
    const double reach = s.style.marker != Marker::none ? theme.marker_size / 2 : 0;
    for (const auto& run : parts) {
      if (s.style.line) canvas.log_data(run, frame.plot, std::max(w / 2, reach));
      if (!s.style.line || reach > 0)
        for (Point p : run) canvas.log_data({p}, frame.plot, reach);
    }
    if (s.style.line) {
      for (const auto& run : parts) canvas.polyline(run, Stroke{colors[i], w, s.style.dash});
    }
    if (s.style.marker != Marker::none) {
      for (const auto& run : parts) {
        for (Point p : run)
          detail::draw_marker(cr, s.style.marker, p, theme.marker_size, colors[i]);
      }
    }
  }
  cairo_restore(cr);
  detail::draw_axes(canvas, theme, frame, req);
  if (with_legend) {
    detail::draw_legend(canvas, theme, detail::legend_box(place, frame.plot, lsize, theme),
                        entries);
  }
}

}  // namespace dynlab::plot2d
