// The display blocks: bullets, equations, matrices, tables, boxes, answer lines, code.
#include <algorithm>

#include "dynlab/document/document.hpp"
#include "dynlab/util/escape.hpp"

namespace dynlab::document {

void Document::bullets(const std::vector<std::string>& items, const std::string& font) {
  for (const auto& item : items) {
    LayoutPtr l(layout(item, font, width() - 16));
    ensure(std::min(height_of(l.get()), 40.0));
    LayoutPtr dot(layout("•", font, 0));
    show(dot.get(), left() + 4, y_);
    draw_paragraph(item, body_style(font, 16));
    y_ -= 3;
  }
  y_ += 3;
}

void Document::equations(const std::vector<std::string>& lines, const std::string& number) {
  std::vector<LayoutPtr> lhs, rhs;
  double wl = 0, wr = 0, total = 0;
  std::vector<double> heights;
  for (const auto& line : lines) {
    const auto tab = line.find('\t');
    lhs.emplace_back(layout(tab == std::string::npos ? "" : line.substr(0, tab), math_font, 0));
    rhs.emplace_back(layout(tab == std::string::npos ? line : line.substr(tab + 1), math_font, 0));
    wl = std::max(wl, width_of(lhs.back().get()));
    wr = std::max(wr, width_of(rhs.back().get()));
    const double h = std::max(height_of(lhs.back().get()), height_of(rhs.back().get())) + 5;
    heights.push_back(h);
    total += h;
  }
  ensure(total + 10);
  y_ += 4;
  const double avail = width() - 40;
  const double x0 = left() + std::max(0.0, (avail - wl - wr) / 2);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    show(lhs[i].get(), x0 + wl - width_of(lhs[i].get()), y_);
    show(rhs[i].get(), x0 + wl, y_);
    if (i == 0 && !number.empty()) {
      LayoutPtr n(layout("(" + number + ")", sans_font, 0));
      show(n.get(), right() - width_of(n.get()), y_ + 1);
    }
    y_ += heights[i];
  }
  y_ += 6;
}

void Document::draw_matrix(const std::vector<std::vector<std::string>>& rows, double x, double ymid,
                           double* w_out, double* h_out, bool draw) {
  const std::size_t nr = rows.size();
  std::size_t nc = 0;
  for (const auto& r : rows) nc = std::max(nc, r.size());
  std::vector<std::vector<LayoutPtr>> cells(nr);
  std::vector<double> cw(nc, 0.0);
  double rh = 0;
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < nc; ++j) {
      cells[i].emplace_back(layout(j < rows[i].size() ? rows[i][j] : "", math_font, 0));
      cw[j] = std::max(cw[j], width_of(cells[i][j].get()));
      rh = std::max(rh, height_of(cells[i][j].get()));
    }
  rh += 2;
  const double gap = 12, pad = 6;
  double w = 2 * pad;
  for (double c : cw) w += c;
  w += gap * static_cast<double>(nc > 0 ? nc - 1 : 0);
  const double h = rh * static_cast<double>(nr) + 4;
  *w_out = w;
  *h_out = h;
  if (!draw) return;
  const double top = ymid - h / 2;
  double cx = x + pad;
  for (std::size_t j = 0; j < nc; ++j) {
    for (std::size_t i = 0; i < nr; ++i) {
      const double cwid = width_of(cells[i][j].get());
      show(cells[i][j].get(), cx + (cw[j] - cwid) / 2, top + 2 + rh * static_cast<double>(i));
    }
    cx += cw[j] + gap;
  }
  cairo_save(cr_);
  cairo_set_line_width(cr_, 0.9);
  const double serif = 4;
  cairo_move_to(cr_, x + serif, top);
  cairo_line_to(cr_, x, top);
  cairo_line_to(cr_, x, top + h);
  cairo_line_to(cr_, x + serif, top + h);
  cairo_move_to(cr_, x + w - serif, top);
  cairo_line_to(cr_, x + w, top);
  cairo_line_to(cr_, x + w, top + h);
  cairo_line_to(cr_, x + w - serif, top + h);
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

void Document::math_row(const std::vector<MathItem>& items, const std::string& number) {
  std::vector<double> ws, hs;
  double total_w = 0, max_h = 0;
  for (const auto& item : items) {
    double w = 0, h = 0;
    if (item.rows.empty()) {
      LayoutPtr l(layout(item.text, math_font, 0));
      w = width_of(l.get());
      h = height_of(l.get());
    } else {
      draw_matrix(item.rows, 0, 0, &w, &h, false);
    }
    ws.push_back(w + 4);
    hs.push_back(h);
    total_w += w + 4;
    max_h = std::max(max_h, h);
  }
  ensure(max_h + 14);
  y_ += 5;
  const double ymid = y_ + max_h / 2;
  double x = left() + std::max(0.0, (width() - 40 - total_w) / 2);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].rows.empty()) {
      LayoutPtr l(layout(items[i].text, math_font, 0));
      show(l.get(), x, ymid - hs[i] / 2);
    } else {
      double w = 0, h = 0;
      draw_matrix(items[i].rows, x, ymid, &w, &h, true);
    }
    x += ws[i];
  }
  if (!number.empty()) {
    LayoutPtr n(layout("(" + number + ")", sans_font, 0));
    show(n.get(), right() - width_of(n.get()), ymid - height_of(n.get()) / 2);
  }
  y_ += max_h + 9;
}

void Document::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows,
                     const std::vector<double>& widths, const std::string& caption) {
  const double pad = 3.5;
  auto measure = [&](const std::vector<std::string>& cells, const std::string& font) {
    double h = 0;
    for (std::size_t j = 0; j < cells.size() && j < widths.size(); ++j) {
      LayoutPtr l(layout(cells[j], font, widths[j] * width() - 2 * pad));
      h = std::max(h, height_of(l.get()));
    }
    return h + 2 * pad;
  };
  auto draw_row = [&](const std::vector<std::string>& cells, const std::string& font, double h,
                      bool head) {
    double x = left();
    cairo_save(cr_);
    if (head) {
      cairo_set_source_rgb(cr_, 0.88, 0.91, 0.96);
      cairo_rectangle(cr_, left(), y_, width(), h);
      cairo_fill(cr_);
    }
    cairo_restore(cr_);
    for (std::size_t j = 0; j < cells.size() && j < widths.size(); ++j) {
      LayoutPtr l(layout(cells[j], font, widths[j] * width() - 2 * pad));
      show(l.get(), x + pad, y_ + pad);
      x += widths[j] * width();
    }
    cairo_save(cr_);
    cairo_set_line_width(cr_, head ? 0.8 : 0.3);
    cairo_set_source_rgb(cr_, 0.4, 0.4, 0.4);
    cairo_move_to(cr_, left(), y_ + h);
    cairo_line_to(cr_, right(), y_ + h);
    cairo_stroke(cr_);
    cairo_restore(cr_);
    y_ += h;
  };
  const std::string hf = "DejaVu Sans Bold 8.5", bf = "DejaVu Sans 8.5";
  const double hh = measure(header, hf);
  double caption_h = 0;
  LayoutPtr cap(layout(caption, "DejaVu Sans Oblique 8.5", width()));
  if (!caption.empty()) caption_h = height_of(cap.get()) + 6;
  double first = rows.empty() ? 0 : measure(rows[0], bf);
  double all = hh;
  for (const auto& r : rows) all += measure(r, bf);
  // Keep the table together when it fits on a page; else at least the header and 3 rows.
  if (all + caption_h < bottom() - 70)
    ensure(all + caption_h + 8);
  else
    ensure(hh + 3 * first + caption_h);
  if (!caption.empty()) {
    show(cap.get(), left(), y_);
    y_ += caption_h;
  }
  cairo_save(cr_);
  cairo_set_line_width(cr_, 0.8);
  cairo_move_to(cr_, left(), y_);
  cairo_line_to(cr_, right(), y_);
  cairo_stroke(cr_);
  cairo_restore(cr_);
  draw_row(header, hf, hh, true);
  for (const auto& r : rows) {
    const double h = measure(r, bf);
    if (y_ + h > bottom()) {
      new_page();
      draw_row(header, hf, hh, true);
    }
    draw_row(r, bf, h, false);
  }
  y_ += 10;
}

double Document::box_height(const std::string& title, const std::vector<std::string>& paragraphs) {
  const double pad = 9, inner = width() - 2 * pad;
  LayoutPtr t(layout(escape_markup(title), "DejaVu Sans Bold 10", inner));
  double h = height_of(t.get()) + 5 + 2 * pad;
  for (const auto& p : paragraphs) {
    LayoutPtr l(layout(p, sans_font, inner));
    pango_layout_set_spacing(l.get(), 1 * PANGO_SCALE);
    h += height_of(l.get()) + 4;
  }
  return h + 10;
}

void Document::box(const std::string& title, const std::vector<std::string>& paragraphs, Rgb fill) {
  const double pad = 9, inner = width() - 2 * pad;
  LayoutPtr t(layout(escape_markup(title), "DejaVu Sans Bold 10", inner));
  std::vector<LayoutPtr> ls;
  double h = height_of(t.get()) + 5 + 2 * pad;
  for (const auto& p : paragraphs) {
    ls.emplace_back(layout(p, sans_font, inner));
    pango_layout_set_spacing(ls.back().get(), 1 * PANGO_SCALE);
    h += height_of(ls.back().get()) + 4;
  }
  ensure(h + 6);
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, fill.r, fill.g, fill.b);
  cairo_rectangle(cr_, left(), y_, width(), h);
  cairo_fill_preserve(cr_);
  cairo_set_source_rgb(cr_, fill.r * 0.6, fill.g * 0.6, fill.b * 0.6);
  cairo_set_line_width(cr_, 0.8);
  cairo_stroke(cr_);
  cairo_restore(cr_);
  double yy = y_ + pad;
  show(t.get(), left() + pad, yy);
  yy += height_of(t.get()) + 5;
  for (auto& l : ls) {
    show(l.get(), left() + pad, yy);
    yy += height_of(l.get()) + 4;
  }
  y_ += h + 10;
}

void Document::answer_lines(int lines) {
  const double step = answer_line_step;
  for (int i = 0; i < lines; ++i) {
    ensure(step);
    y_ += step;
    cairo_save(cr_);
    cairo_set_source_rgb(cr_, 0.7, 0.7, 0.7);
    cairo_set_line_width(cr_, 0.4);
    cairo_move_to(cr_, left() + 10, y_);
    cairo_line_to(cr_, right(), y_);
    cairo_stroke(cr_);
    cairo_restore(cr_);
  }
  y_ += 10;
}

void Document::code(const std::string& text) {
  LayoutPtr l(layout(escape_markup(text), mono_font, width() - 16));
  const double h = height_of(l.get()) + 10;
  ensure(h + 4);
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, 0.95, 0.95, 0.95);
  cairo_rectangle(cr_, left(), y_, width(), h);
  cairo_fill(cr_);
  cairo_restore(cr_);
  show(l.get(), left() + 8, y_ + 5);
  y_ += h + 8;
}

}  // namespace dynlab::document
