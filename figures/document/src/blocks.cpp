// The display blocks: bullets, equations, matrices, tables, boxes, answer lines, code.
#include <algorithm>

#include "dynlab/document/document.hpp"
#include "dynlab/document/math.hpp"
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
  std::vector<MathBox> lhs, rhs;
  double wl = 0, wr = 0, total = 0;
  std::vector<double> ascents, heights;
  for (const auto& line : lines) {
    const auto tab = line.find('\t');
    lhs.push_back(typeset_math(*this, tab == std::string::npos ? "" : line.substr(0, tab)));
    rhs.push_back(typeset_math(*this, tab == std::string::npos ? line : line.substr(tab + 1)));
    wl = std::max(wl, lhs.back().w);
    wr = std::max(wr, rhs.back().w);
    const double asc = std::max(lhs.back().asc, rhs.back().asc);
    ascents.push_back(asc);
    heights.push_back(asc + std::max(lhs.back().desc, rhs.back().desc) + 4);
    total += heights.back();
  }
  ensure(total + 10);
  y_ += 4;
  const double avail = width() - 40;
  const double x0 = left() + std::max(0.0, (avail - wl - wr) / 2);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double base = y_ + ascents[i];
    lhs[i].draw(x0 + wl - lhs[i].w, base);
    rhs[i].draw(x0 + wl, base);
    if (i == 0 && !number.empty()) {
      LayoutPtr n(layout("(" + number + ")", body_font, 0));
      show(n.get(), right() - width_of(n.get()),
           base - static_cast<double>(pango_layout_get_baseline(n.get())) / PANGO_SCALE);
    }
    y_ += heights[i];
  }
  y_ += 6;
}

void Document::math_row(const std::vector<MathItem>& items, const std::string& number) {
  const double axis = 0.25 * MathFonts::size;  // the maths axis: matrices centre on it
  std::vector<MathBox> texts(items.size());
  std::vector<double> ws;
  double total_w = 0, up = 0, down = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    double w = 0, h = 0;
    if (items[i].rows.empty()) {
      texts[i] = typeset_math(*this, items[i].text);
      w = texts[i].w;
      up = std::max(up, texts[i].asc - axis);
      down = std::max(down, texts[i].desc + axis);
    } else {
      draw_matrix(items[i].rows, 0, 0, &w, &h, false);
      up = std::max(up, h / 2);
      down = std::max(down, h / 2);
    }
    ws.push_back(w + 4);
    total_w += w + 4;
  }
  const double max_h = up + down;
  ensure(max_h + 14);
  y_ += 5;
  const double ymid = y_ + up;
  double x = left() + std::max(0.0, (width() - 40 - total_w) / 2);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].rows.empty()) {
      texts[i].draw(x, ymid + axis);
    } else {
      double w = 0, h = 0;
      draw_matrix(items[i].rows, x, ymid, &w, &h, true);
    }
    x += ws[i];
  }
  if (!number.empty()) {
    LayoutPtr n(layout("(" + number + ")", body_font, 0));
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
