// Heat maps of matrices.
#include "dynlab/plot2d/heat_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/plot2d/ticks.hpp"
#include "plot_frame.hpp"

namespace dynlab::plot2d {

double HeatMap::color_limit() const {
  if (limit && *limit > 0) return *limit;
  double m = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    double v = values.data()[i];
    if (std::isfinite(v)) m = std::max(m, std::abs(v));
  }
  return m > 0 ? m : 1;
}

namespace {

/// The finite values' minimum and maximum (0, 0 for none).
std::pair<double, double> finite_range(const Eigen::MatrixXd& values) {
  double lo = 1e300, hi = -1e300;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values.data()[i];
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return lo > hi ? std::pair{0.0, 0.0} : std::pair{lo, hi};
}

/// Ticks over [lo, hi], at least three: more are asked for until a nice step gives three.
Ticks three_or_more(double lo, double hi, bool extend) {
  Ticks t;
  for (int target = 4; target <= 12; ++target) {
    t = linear_ticks(lo, hi, target, extend);
    if (t.major.size() >= 3) return t;
  }
  t.lo = lo;
  t.hi = hi;
  t.step = (hi - lo) / 2;
  t.major = {lo, (lo + hi) / 2, hi};
  return t;
}

}  // namespace

bool HeatMap::diverging() const {
  if (scale != ColorScale::automatic) return scale == ColorScale::diverging;
  const auto [lo, hi] = finite_range(values);
  return lo < 0 && hi > 0;
}

std::pair<double, double> HeatMap::color_range() const {
  if (diverging()) return {-color_limit(), color_limit()};
  auto [lo, hi] = finite_range(values);
  if (range_lo) lo = *range_lo;
  if (range_hi) hi = *range_hi;
  if (range_lo && range_hi) return {lo, hi};
  const Ticks t = three_or_more(lo, hi, true);
  return {range_lo ? lo : t.lo, range_hi ? hi : t.hi};
}

std::vector<double> HeatMap::colorbar_ticks() const {
  const auto [lo, hi] = color_range();
  return three_or_more(lo, hi, false).major;
}

Color HeatMap::cell_color(Eigen::Index row, Eigen::Index col) const {
  if (diverging()) return colormap.at(values(row, col), color_limit());
  const auto [lo, hi] = color_range();
  return sequential.at(values(row, col), lo, hi);
}

void HeatMap::draw(Canvas& canvas, const Rect& area) const {
  Eigen::Index rows = values.rows(), cols = values.cols();
  if (rows == 0 || cols == 0) throw std::invalid_argument("HeatMap: the matrix is empty");
  if (!row_labels.empty() && static_cast<Eigen::Index>(row_labels.size()) != rows) {
    throw std::invalid_argument(
        fmt::format("HeatMap: {} row labels for {} rows", row_labels.size(), rows));
  }
  if (!column_labels.empty() && static_cast<Eigen::Index>(column_labels.size()) != cols) {
    throw std::invalid_argument(
        fmt::format("HeatMap: {} column labels for {} columns", column_labels.size(), cols));
  }
  TextStyle ls = detail::label_text(theme), ts = detail::tick_text(theme),
            tt = detail::title_text(theme);
  double pad = theme.padding;
  const auto [c_lo, c_hi] = color_range();
  const bool two_signed = diverging();

  double top = area.y + pad;
  if (!title.empty()) top += canvas.measure_text(title, tt).height + 0.5 * theme.base_size;
  double col_h = 0, row_w = 0;
  for (const std::string& l : column_labels)
    col_h = std::max(col_h, canvas.measure_text(l, ls).height);
  for (const std::string& l : row_labels) row_w = std::max(row_w, canvas.measure_text(l, ls).width);
  if (col_h > 0) col_h += 3;
  if (row_w > 0) row_w += 5;

  // Colour bar: bar, ticks with labels, rotated label.
  double bar_w = std::max(8.0, theme.base_size * 1.1), bar_gap = theme.base_size * 1.2;
  double tick_h = canvas.measure_text("0", ts).height;
  double cb_total = 0;
  std::vector<double> cb_ticks;
  std::vector<std::string> cb_labels;
  double cb_label_w = 0, cb_title_h = 0;
  if (colorbar) {
    cb_ticks = colorbar_ticks();
    cb_labels = format_ticks(cb_ticks, cb_ticks.size() > 1 ? cb_ticks[1] - cb_ticks[0] : 1);
    for (const std::string& l : cb_labels) {
      cb_label_w = std::max(cb_label_w, canvas.measure_text(l, ts).width);
    }
    if (!colorbar_label.empty()) cb_title_h = canvas.measure_text(colorbar_label, ls).height + 4;
    cb_total = bar_gap + bar_w + theme.tick_length + 2 + cb_label_w + cb_title_h;
  }

  double avail_x = area.x + pad + row_w;
  double avail_y = top + col_h + (colorbar ? tick_h / 2 : 0);
  double avail_w = area.right() - pad - cb_total - avail_x;
  double avail_h = area.bottom() - pad - (colorbar ? tick_h / 2 : 0) - avail_y;
  if (avail_w < 4 || avail_h < 4) {
    throw std::invalid_argument(
        fmt::format("HeatMap: a {} × {} pt rectangle is too small for a "
                    "{} × {} map",
                    area.width, area.height, rows, cols));
  }
  double cw = avail_w / static_cast<double>(cols), ch = avail_h / static_cast<double>(rows);
  if (square_cells) cw = ch = std::min(cw, ch);
  double grid_w = cw * static_cast<double>(cols), grid_h = ch * static_cast<double>(rows);
  // Centre the block (row labels, grid, colour bar) horizontally.
  double block = row_w + grid_w + cb_total;
  double gx = area.x + (area.width - block) / 2 + row_w;
  double gy = avail_y + (avail_h - grid_h) / 2;

  // Cell numbers: one size for all, shrunk to fit the cells.
  std::vector<std::string> texts;
  TextStyle cs = ts;
  if (!cell_format.empty()) {
    double widest = 0;
    for (Eigen::Index i = 0; i < rows; ++i) {
      for (Eigen::Index j = 0; j < cols; ++j) {
        texts.push_back(std::isfinite(values(i, j)) ? format_number(values(i, j), cell_format)
                                                    : "");
        widest = std::max(widest, canvas.measure_text(texts.back(), cs).width);
      }
    }
    double fit = widest > 0 ? cs.size * (cw - 4) / widest : cs.size;
    cs.size = std::clamp(std::min({fit, cs.size, ch * 0.45}), 4.5, cs.size);
  }

  cairo_t* cr = canvas.cairo();
  Stroke separator{theme.background, 0.75};
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      Rect cell{gx + static_cast<double>(j) * cw, gy + static_cast<double>(i) * ch, cw, ch};
      double v = values(i, j);
      Color fill = cell_color(i, j);
      canvas.rectangle(cell, fill, separator);
      canvas.log_data({{cell.x, cell.y}, {cell.right(), cell.y}, {cell.right(), cell.bottom()},
                       {cell.x, cell.bottom()}, {cell.x, cell.y}},
                      cell.inset(-1));
      if (std::isnan(v)) {  // hatched: no value
        cairo_save(cr);
        detail::clip_to(cr, cell, 0);
        for (double k = -cell.height; k < cell.width; k += 4) {
          canvas.line({cell.x + k, cell.bottom()}, {cell.x + k + cell.height, cell.y},
                      Stroke{Color::hex(0x777777), 0.4});
        }
        cairo_restore(cr);
      }
      if (!texts.empty()) {
        TextStyle s = cs;
        s.color = fill.luminance() < 0.3 ? white : theme.text;
        const BoxRole was = canvas.set_text_role(BoxRole::cell_value);
        canvas.draw_text(texts[static_cast<std::size_t>(i * cols + j)], cell.center(),
                         Anchor::center, s);
        canvas.set_text_role(was);
      }
    }
  }
  for (std::size_t i = 0; i < row_labels.size(); ++i) {
    canvas.draw_text(row_labels[i], {gx - 5, gy + (static_cast<double>(i) + 0.5) * ch},
                     Anchor::right, ls);
  }
  for (std::size_t j = 0; j < column_labels.size(); ++j) {
    canvas.draw_text(column_labels[j], {gx + (static_cast<double>(j) + 0.5) * cw, gy - 3},
                     Anchor::bottom, ls);
  }
  if (!title.empty()) {
    double w = canvas.measure_text(title, tt).width;
    double cx = std::clamp(gx + grid_w / 2, area.x + pad + w / 2, area.right() - pad - w / 2);
    if (w > area.width - 2 * pad) cx = area.center().x;
    canvas.draw_text(title, {cx, area.y + pad}, Anchor::top, tt);
  }

  if (colorbar) {
    Rect bar{gx + grid_w + bar_gap, gy, bar_w, grid_h};
    cairo_pattern_t* gradient = cairo_pattern_create_linear(0, bar.bottom(), 0, bar.y);
    constexpr int stops = 32;
    for (int k = 0; k <= stops; ++k) {
      double t = double(k) / stops;
      Color c = two_signed ? colormap(2 * t - 1) : sequential(t);
      cairo_pattern_add_color_stop_rgba(gradient, t, c.r, c.g, c.b, c.a);
    }
    cairo_save(cr);
    cairo_new_path(cr);
    cairo_rectangle(cr, bar.x, bar.y, bar.width, bar.height);
    cairo_set_source(cr, gradient);
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_pattern_destroy(gradient);
    Stroke edge{theme.axis, theme.axis_width * 0.7};
    canvas.rectangle(bar, {}, edge);
    if (canvas.layout_log()) canvas.layout_log()->colorbar_ticks.push_back(cb_ticks);
    for (std::size_t k = 0; k < cb_ticks.size(); ++k) {
      double y = bar.bottom() - (cb_ticks[k] - c_lo) / (c_hi - c_lo) * bar.height;
      canvas.line({bar.right(), y}, {bar.right() + theme.tick_length, y}, edge);
      canvas.draw_text(cb_labels[k], {bar.right() + theme.tick_length + 2, y}, Anchor::left, ts);
    }
    if (!colorbar_label.empty()) {
      TextStyle r = ls;
      r.rotation = 90;
      double x = bar.right() + theme.tick_length + 2 + cb_label_w + 4;
      canvas.draw_text(colorbar_label, {x, bar.y + bar.height / 2}, Anchor::top, r);
    }
  }
}

}  // namespace dynlab::plot2d
