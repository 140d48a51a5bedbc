// The frame of plots with axes: layout, axes, grid, legend, markers.
#include "plot_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dynlab::plot2d::detail {

namespace {
constexpr double pi = 3.14159265358979323846;
const Color zero_line_color = Color::hex(0xA0A0A0);
const Color legend_border = Color::hex(0xC8C8C8);

void drop_outside(Ticks& t) {
  double lo = std::min(t.lo, t.hi), hi = std::max(t.lo, t.hi);
  double tol = (hi - lo) * 1e-9;
  auto outside = [&](double v) { return v < lo - tol || v > hi + tol; };
  t.major.erase(std::remove_if(t.major.begin(), t.major.end(), outside), t.major.end());
  t.minor.erase(std::remove_if(t.minor.begin(), t.minor.end(), outside), t.minor.end());
}
}  // namespace

TextStyle tick_text(const Theme& theme) {
  TextStyle s{theme.tick_size, theme.text};
  s.family = theme.font_family;
  return s;
}
TextStyle label_text(const Theme& theme) {
  TextStyle s{theme.base_size, theme.text};
  s.family = theme.font_family;
  return s;
}
TextStyle title_text(const Theme& theme) {
  TextStyle s{theme.title_size, theme.text};
  s.family = theme.font_family;
  return s;
}

double Axis::map(double v) const {
  double t;
  if (scale == Scale::log) {
    t = (std::log10(v) - std::log10(ticks.lo)) / (std::log10(ticks.hi) - std::log10(ticks.lo));
  } else {
    t = (v - ticks.lo) / (ticks.hi - ticks.lo);
  }
  return c_lo + t * (c_hi - c_lo);
}

Axis resolve_axis(const AxisRequest& request, int target_count) {
  Axis axis;
  axis.scale = request.scale;
  bool log = request.scale == Scale::log;
  double lo = request.data_lo, hi = request.data_hi;
  if (!(lo <= hi)) {  // no data
    lo = log ? 1 : 0;
    hi = log ? 10 : 1;
  }
  if (request.include_zero && !log) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  if (request.fixed_lo) lo = *request.fixed_lo;
  if (request.fixed_hi) hi = *request.fixed_hi;
  if (lo > hi) std::swap(lo, hi);
  bool both_fixed = request.fixed_lo && request.fixed_hi;
  bool extend = request.extend && !both_fixed;
  target_count = std::max(target_count, 2);
  if (log) {
    if (!(lo > 0)) lo = hi > 0 ? hi / 10 : 1;
    if (!(hi > 0)) hi = lo * 10;
    axis.ticks = log_ticks(lo, hi, target_count, extend);
  } else {
    axis.ticks = linear_ticks(lo, hi, target_count, extend);
    if (request.integer_steps && axis.ticks.step < 1) {
      int n = std::max(1, static_cast<int>(std::ceil(hi - lo)));
      axis.ticks = linear_ticks(lo, hi, n, extend);
    }
  }
  if (request.fixed_lo) axis.ticks.lo = *request.fixed_lo;
  if (request.fixed_hi) axis.ticks.hi = *request.fixed_hi;
  if (axis.ticks.lo > axis.ticks.hi) std::swap(axis.ticks.lo, axis.ticks.hi);
  drop_outside(axis.ticks);
  if (log) {
    for (double v : axis.ticks.major) {
      axis.labels.push_back(format_power_of_ten(static_cast<int>(std::lround(std::log10(v)))));
    }
  } else {
    axis.labels = format_ticks(axis.ticks.major, axis.ticks.step);
  }
  return axis;
}

Frame layout_frame(const Canvas& canvas, const Theme& theme, const Rect& area,
                   const FrameRequest& request) {
  Frame f;
  f.area = area;
  TextStyle ts = tick_text(theme), ls = label_text(theme), tt = title_text(theme);
  double pad = theme.padding;
  double tick_h = canvas.measure_text("0", ts).height;
  double top = area.y + pad, bottom = area.bottom() - pad;
  double left = area.x + pad, right = area.right() - pad - request.right_reserve;
  if (!request.title.empty()) {
    top += canvas.measure_text(request.title, tt).height + 0.5 * theme.base_size;
  }
  if (!request.x_label.empty()) {
    bottom -= canvas.measure_text(request.x_label, ls).height + 0.25 * theme.base_size;
  }
  f.categorical = !request.x;
  double xtick_h = tick_h;
  if (f.categorical) {
    xtick_h = 0;
    for (const std::string& c : request.categories) {
      xtick_h = std::max(xtick_h, canvas.measure_text(c, ls).height);
    }
    bottom -= 3 + xtick_h;
  } else {
    bottom -= theme.tick_length + 2 + xtick_h;
  }
  top += tick_h / 2;  // the top y tick label is centred on the top of the plot
  double plot_h = std::max(bottom - top, 10.0);

  int y_target;
  if (request.y.scale == Scale::log) {
    y_target = std::clamp(static_cast<int>(plot_h / (tick_h * 1.6)), 2, 9);
  } else {
    y_target = std::clamp(static_cast<int>(plot_h / (theme.tick_size * 4.5)), 2, 8);
  }
  f.y = resolve_axis(request.y, y_target);
  double ytick_w = 0;
  for (const std::string& l : f.y.labels)
    ytick_w = std::max(ytick_w, canvas.measure_text(l, ts).width);
  if (!request.y_label.empty()) {
    left += canvas.measure_text(request.y_label, ls).height + 0.3 * theme.base_size;
  }
  left += ytick_w + 2.5 + theme.tick_length;
  left = std::max(left, area.x + request.min_left);
  f.plot = Rect{left, top, std::max(right - left, 10.0), plot_h};

  if (f.categorical) {
    std::size_t n = std::max<std::size_t>(request.categories.size(), 1);
    f.category_slot = f.plot.width / static_cast<double>(n);
    for (std::size_t i = 0; i < request.categories.size(); ++i) {
      f.category_centers.push_back(f.plot.x + (static_cast<double>(i) + 0.5) * f.category_slot);
    }
  } else {
    // As many x ticks as fit without labels touching.
    int target = std::clamp(static_cast<int>(f.plot.width / (theme.tick_size * 7)), 2, 10);
    std::vector<double> widths;
    for (; target >= 1; --target) {
      f.x = resolve_axis(*request.x, target);
      f.x.c_lo = f.plot.x;
      f.x.c_hi = f.plot.right();
      widths.clear();
      for (const std::string& l : f.x.labels) widths.push_back(canvas.measure_text(l, ts).width);
      bool fits = true;
      for (std::size_t i = 1; i < widths.size(); ++i) {
        double space = f.x.map(f.x.ticks.major[i]) - f.x.map(f.x.ticks.major[i - 1]);
        if (space < (widths[i] + widths[i - 1]) / 2 + theme.tick_size) fits = false;
      }
      if (fits) break;
    }
    if (!widths.empty()) {
      // Keep the outermost labels inside the figure.
      double last = f.x.map(f.x.ticks.major.back()) + widths.back() / 2;
      double over = last - (area.right() - pad - request.right_reserve);
      if (over > 0) f.plot.width = std::max(f.plot.width - over, 10.0);
      double first = f.x.map(f.x.ticks.major.front()) - widths.front() / 2;
      double under = (area.x + pad) - first;
      if (under > 0) {
        f.plot.x += under;
        f.plot.width = std::max(f.plot.width - under, 10.0);
      }
    }
  }
  f.x.c_lo = f.plot.x;
  f.x.c_hi = f.plot.right();
  f.y.c_lo = f.plot.bottom();
  f.y.c_hi = f.plot.y;
  return f;
}

void draw_grid(Canvas& canvas, const Theme& theme, const Frame& frame, bool x_grid, bool y_grid) {
  Stroke grid{theme.grid, theme.grid_width};
  const Rect& p = frame.plot;
  if (y_grid) {
    for (double v : frame.y.ticks.major) {
      double y = frame.y.map(v);
      if (std::abs(y - p.bottom()) < 0.5) continue;  // the spine is there
      canvas.line({p.x, y}, {p.right(), y}, grid);
    }
  }
  if (x_grid && !frame.categorical) {
    for (double v : frame.x.ticks.major) {
      double x = frame.x.map(v);
      if (std::abs(x - p.x) < 0.5) continue;
      canvas.line({x, p.y}, {x, p.bottom()}, grid);
    }
  }
  if (frame.y.scale == Scale::linear && frame.y.ticks.lo < 0 && frame.y.ticks.hi > 0) {
    double y = frame.y.map(0);
    canvas.line({p.x, y}, {p.right(), y}, Stroke{zero_line_color, theme.grid_width * 1.4});
  }
}

void draw_axes(Canvas& canvas, const Theme& theme, const Frame& frame,
               const FrameRequest& request) {
  TextStyle ts = tick_text(theme), ls = label_text(theme), tt = title_text(theme);
  Stroke axis{theme.axis, theme.axis_width};
  const Rect& p = frame.plot;
  const Rect& a = frame.area;
  double half = theme.axis_width / 2;
  canvas.line({p.x, p.y}, {p.x, p.bottom() + half}, axis);
  canvas.line({p.x - half, p.bottom()}, {p.right(), p.bottom()}, axis);

  for (std::size_t i = 0; i < frame.y.ticks.major.size(); ++i) {
    double y = frame.y.map(frame.y.ticks.major[i]);
    canvas.line({p.x - theme.tick_length, y}, {p.x, y}, axis);
    canvas.draw_text(frame.y.labels[i], {p.x - theme.tick_length - 2.5, y}, Anchor::right, ts);
  }
  for (double v : frame.y.ticks.minor) {
    double y = frame.y.map(v);
    canvas.line({p.x - theme.tick_length * 0.55, y}, {p.x, y}, axis);
  }
  if (frame.categorical) {
    for (std::size_t i = 0; i < frame.category_centers.size(); ++i) {
      canvas.draw_text(request.categories[i], {frame.category_centers[i], p.bottom() + 3},
                       Anchor::top, ls);
    }
  } else {
    for (std::size_t i = 0; i < frame.x.ticks.major.size(); ++i) {
      double x = frame.x.map(frame.x.ticks.major[i]);
      canvas.line({x, p.bottom()}, {x, p.bottom() + theme.tick_length}, axis);
      canvas.draw_text(frame.x.labels[i], {x, p.bottom() + theme.tick_length + 2}, Anchor::top, ts);
    }
    for (double v : frame.x.ticks.minor) {
      double x = frame.x.map(v);
      canvas.line({x, p.bottom()}, {x, p.bottom() + theme.tick_length * 0.55}, axis);
    }
  }
  if (!request.x_label.empty()) {
    canvas.draw_text(request.x_label, {p.x + p.width / 2, a.bottom() - theme.padding},
                     Anchor::bottom, ls);
  }
  if (!request.y_label.empty()) {
    TextStyle rotated = ls;
    rotated.rotation = 90;
    canvas.draw_text(request.y_label, {a.x + theme.padding, p.y + p.height / 2}, Anchor::top,
                     rotated);
  }
  if (!request.title.empty()) {
    double w = canvas.measure_text(request.title, tt).width;
    double cx = p.x + p.width / 2;
    // Centred over the plot, but never beyond the figure's edges.
    cx = std::clamp(cx, a.x + theme.padding + w / 2, a.right() - theme.padding - w / 2);
    if (w > a.width - 2 * theme.padding) cx = a.x + a.width / 2;
    canvas.draw_text(request.title, {cx, a.y + theme.padding}, Anchor::top, tt);
  }
}

namespace {
struct LegendMetrics {
  double pad, sample, gap, row_gap;
};
LegendMetrics legend_metrics(const Theme& theme) {
  return {theme.base_size * 0.5, theme.base_size * 2.2, theme.base_size * 0.5,
          theme.base_size * 0.15};
}
}  // namespace

Size legend_size(const Canvas& canvas, const Theme& theme,
                 const std::vector<LegendEntry>& entries) {
  LegendMetrics m = legend_metrics(theme);
  TextStyle ls = label_text(theme);
  double w = 0, h = 0;
  for (const LegendEntry& e : entries) {
    TextExtents t = canvas.measure_text(e.label, ls);
    w = std::max(w, t.width);
    h += t.height + m.row_gap;
  }
  h -= entries.empty() ? 0 : m.row_gap;
  return {2 * m.pad + m.sample + m.gap + w, 2 * m.pad * 0.8 + h};
}

Rect legend_box(LegendPlace place, const Rect& plot, Size size, const Theme& theme) {
  double inset = theme.base_size * 0.6;
  double l = plot.x + inset, r = plot.right() - inset - size.width;
  double t = plot.y + inset, b = plot.bottom() - inset - size.height;
  switch (place) {
    case LegendPlace::top_left:
      return {l, t, size.width, size.height};
    case LegendPlace::bottom_left:
      return {l, b, size.width, size.height};
    case LegendPlace::bottom_right:
      return {r, b, size.width, size.height};
    case LegendPlace::outside_right:
      return {plot.right() + theme.base_size, plot.y, size.width, size.height};
    default:
      return {r, t, size.width, size.height};
  }
}

std::pair<LegendPlace, double> best_legend_place(const Rect& plot, Size size, const Theme& theme,
                                                 const std::function<double(const Rect&)>& cost) {
  std::pair<LegendPlace, double> best{LegendPlace::top_right,
                                      std::numeric_limits<double>::infinity()};
  for (LegendPlace place : {LegendPlace::top_right, LegendPlace::top_left,
                            LegendPlace::bottom_right, LegendPlace::bottom_left}) {
    double c = cost(legend_box(place, plot, size, theme));
    if (c < best.second) best = {place, c};
  }
  return best;
}

void draw_legend(Canvas& canvas, const Theme& theme, const Rect& box,
                 const std::vector<LegendEntry>& entries) {
  LegendMetrics m = legend_metrics(theme);
  TextStyle ls = label_text(theme);
  canvas.rectangle(box, theme.background.with_alpha(0.92), Stroke{legend_border, 0.5});
  canvas.log_box(box, BoxRole::legend, "legend");
  const BoxRole was = canvas.set_text_role(BoxRole::legend_entry);
  double y = box.y + m.pad * 0.8;
  cairo_t* cr = canvas.cairo();
  for (const LegendEntry& e : entries) {
    TextExtents t = canvas.measure_text(e.label, ls);
    double cy = y + t.height / 2;
    double x0 = box.x + m.pad;
    if (e.patch) {
      double s = std::min(t.height * 0.75, m.sample);
      canvas.rectangle({x0 + (m.sample - s * 1.4) / 2, cy - s / 2, s * 1.4, s}, e.color, {});
    } else {
      if (e.line) canvas.line({x0, cy}, {x0 + m.sample, cy}, Stroke{e.color, e.width, e.dash});
      if (e.marker != Marker::none) {
        draw_marker(cr, e.marker, {x0 + m.sample / 2, cy}, theme.marker_size, e.color);
      }
    }
    canvas.draw_text(e.label, {x0 + m.sample + m.gap, cy}, Anchor::left, ls);
    y += t.height + m.row_gap;
  }
  canvas.set_text_role(was);
}

void draw_marker(cairo_t* cr, Marker marker, Point at, double size, const Color& color) {
  if (marker == Marker::none) return;
  double r = size / 2;
  cairo_save(cr);
  cairo_new_path(cr);
  set_color(cr, color);
  switch (marker) {
    case Marker::circle:
      cairo_arc(cr, at.x, at.y, r, 0, 2 * pi);
      cairo_fill(cr);
      break;
    case Marker::square:
      r *= 0.88;
      cairo_rectangle(cr, at.x - r, at.y - r, 2 * r, 2 * r);
      cairo_fill(cr);
      break;
    case Marker::triangle:
      r *= 1.15;
      cairo_move_to(cr, at.x, at.y - r);
      cairo_line_to(cr, at.x + r * 0.866, at.y + r * 0.5);
      cairo_line_to(cr, at.x - r * 0.866, at.y + r * 0.5);
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
    case Marker::diamond:
      r *= 1.2;
      cairo_move_to(cr, at.x, at.y - r);
      cairo_line_to(cr, at.x + r * 0.75, at.y);
      cairo_line_to(cr, at.x, at.y + r);
      cairo_line_to(cr, at.x - r * 0.75, at.y);
      cairo_close_path(cr);
      cairo_fill(cr);
      break;
    case Marker::cross:
      cairo_set_line_width(cr, size * 0.25);
      cairo_move_to(cr, at.x - r, at.y - r);
      cairo_line_to(cr, at.x + r, at.y + r);
      cairo_move_to(cr, at.x - r, at.y + r);
      cairo_line_to(cr, at.x + r, at.y - r);
      cairo_stroke(cr);
      break;
    case Marker::plus:
      r *= 1.15;
      cairo_set_line_width(cr, size * 0.25);
      cairo_move_to(cr, at.x - r, at.y);
      cairo_line_to(cr, at.x + r, at.y);
      cairo_move_to(cr, at.x, at.y - r);
      cairo_line_to(cr, at.x, at.y + r);
      cairo_stroke(cr);
      break;
    case Marker::none:
      break;
  }
  cairo_restore(cr);
}

void clip_to(cairo_t* cr, const Rect& rect, double slack) {
  cairo_new_path(cr);
  cairo_rectangle(cr, rect.x - slack, rect.y - slack, rect.width + 2 * slack,
                  rect.height + 2 * slack);
  cairo_clip(cr);
}

}  // namespace dynlab::plot2d::detail
