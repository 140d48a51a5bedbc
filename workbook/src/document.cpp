#include "document.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace dynlab::workbook {

namespace {
struct LayoutDeleter {
  void operator()(PangoLayout* l) const { g_object_unref(l); }
};
using LayoutPtr = std::unique_ptr<PangoLayout, LayoutDeleter>;
}  // namespace

Document::Document(cairo_surface_t* surface, bool dry, std::string edition_label)
    : surface_(surface), cr_(cairo_create(surface)), pango_(pango_cairo_create_context(cr_)),
      dry_(dry), edition_label_(std::move(edition_label)) {
  pango_cairo_context_set_resolution(pango_, 72);
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  pango_cairo_context_set_font_options(pango_, fo);
  cairo_font_options_destroy(fo);
}

Document::~Document() {
  g_object_unref(pango_);
  cairo_destroy(cr_);
}

PangoLayout* Document::layout(const std::string& markup, const std::string& font, double width,
                              PangoAlignment align) {
  PangoLayout* l = pango_layout_new(pango_);
  PangoFontDescription* fd = pango_font_description_from_string(font.c_str());
  pango_layout_set_font_description(l, fd);
  pango_font_description_free(fd);
  if (width > 0) {
    pango_layout_set_width(l, static_cast<int>(width * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
  }
  pango_layout_set_alignment(l, align);
  pango_layout_set_markup(l, markup.c_str(), -1);
  return l;
}

double Document::height_of(PangoLayout* l) {
  int w = 0, h = 0;
  pango_layout_get_size(l, &w, &h);
  return static_cast<double>(h) / PANGO_SCALE;
}

double Document::width_of(PangoLayout* l) {
  int w = 0, h = 0;
  pango_layout_get_size(l, &w, &h);
  return static_cast<double>(w) / PANGO_SCALE;
}

void Document::show(PangoLayout* l, double x, double y) {
  cairo_move_to(cr_, x, y);
  pango_cairo_show_layout(cr_, l);
}

void Document::new_page(bool plain) {
  if (page_ > 0) cairo_show_page(cr_);
  ++page_;
  y_ = margin_t;
  if (plain) return;
  decorate();
  // Figures that floated open the page, in their order, as many as fit.
  while (!floats_.empty() && y_ + figure_block_height(floats_.front().h, floats_.front().caption) <= bottom()) {
    place_figure(floats_.front());
    floats_.pop_front();
  }
}

void Document::flush_floats() {
  place_leads(0);
  while (!floats_.empty()) {
    if (y_ + figure_block_height(floats_.front().h, floats_.front().caption) <= bottom()) {
      place_figure(floats_.front());
      floats_.pop_front();
    } else {
      new_page();  // places the next ones; each fits an empty page
    }
  }
}

void Document::decorate() {
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, 0.35, 0.35, 0.35);
  LayoutPtr h(layout(escape_markup(header_), "DejaVu Sans 8", 0));
  show(h.get(), left(), 38);
  LayoutPtr e(layout(escape_markup("dynlab workbook · Lecture 14 · " + edition_label_), "DejaVu Sans 8", 0));
  show(e.get(), right() - width_of(e.get()), 38);
  cairo_set_line_width(cr_, 0.5);
  cairo_move_to(cr_, left(), 52);
  cairo_line_to(cr_, right(), 52);
  cairo_stroke(cr_);
  LayoutPtr p(layout(std::to_string(page_), "DejaVu Sans 9", 0));
  show(p.get(), (page_w - width_of(p.get())) / 2, page_h - 42);
  cairo_restore(cr_);
}

void Document::ensure(double height) {
  if (!leads_.empty()) return place_leads(height);
  if (y_ + height <= bottom()) return;
  new_page();
  // Floating figures opened the page and left too little room: they get the page to themselves.
  if (y_ + height > bottom() && height <= bottom() - margin_t) new_page();
}

void Document::chapter_heading(const std::string& number, const std::string& title,
                               const std::string& dest) {
  flush_floats();  // a chapter's figures stay in the chapter
  new_page();
  y_ += 30;
  cairo_save(cr_);
  if (!dry_) cairo_tag_begin(cr_, CAIRO_TAG_DEST, ("name='" + dest + "'").c_str());
  cairo_set_source_rgb(cr_, 0.12, 0.27, 0.50);
  LayoutPtr n(layout(escape_markup(number), "DejaVu Sans Bold 13", 0));
  show(n.get(), left(), y_);
  y_ += height_of(n.get()) + 4;
  LayoutPtr t(layout(escape_markup(title), "DejaVu Sans Bold 22", width()));
  show(t.get(), left(), y_);
  y_ += height_of(t.get()) + 6;
  if (!dry_) cairo_tag_end(cr_, CAIRO_TAG_DEST);
  cairo_set_line_width(cr_, 1.2);
  cairo_move_to(cr_, left(), y_);
  cairo_line_to(cr_, right(), y_);
  cairo_stroke(cr_);
  cairo_restore(cr_);
  y_ += 16;
}

void Document::section(const std::string& title, const std::string& dest) {
  place_leads(0);
  leads_.push_back({true, title, dest, 0});  // drawn with the block that follows it
}

double Document::leads_height() {
  double h = 0;
  for (const auto& l : leads_) {
    if (l.heading) {
      LayoutPtr t(layout(escape_markup(l.text), "DejaVu Sans Bold 12.5", width()));
      h += 8 + height_of(t.get()) + 6;
    } else {
      h += paragraph_height(l.text, l.dest_or_font, l.indent);
    }
  }
  return h;
}

void Document::place_leads(double following) {
  if (leads_.empty()) return;
  // Never a heading or a lead-in alone at the foot of a page: they go where the next block goes.
  const double h = leads_height();
  const std::vector<Lead> leads = std::move(leads_);
  leads_.clear();
  ensure(h + std::max(following, 30.0));
  for (const auto& l : leads) {
    if (l.heading)
      draw_heading(l.text, l.dest_or_font);
    else
      draw_paragraph(l.text, l.dest_or_font, l.indent);
  }
}

void Document::draw_heading(const std::string& title, const std::string& dest) {
  LayoutPtr t(layout(escape_markup(title), "DejaVu Sans Bold 12.5", width()));
  y_ += 8;
  cairo_save(cr_);
  if (!dest.empty() && !dry_) cairo_tag_begin(cr_, CAIRO_TAG_DEST, ("name='" + dest + "'").c_str());
  cairo_set_source_rgb(cr_, 0.12, 0.27, 0.50);
  show(t.get(), left(), y_);
  if (!dest.empty() && !dry_) cairo_tag_end(cr_, CAIRO_TAG_DEST);
  cairo_restore(cr_);
  y_ += height_of(t.get()) + 6;
}

double Document::paragraph_height(const std::string& markup, const std::string& font,
                                  double indent) {
  LayoutPtr l(layout(markup, font, width() - indent));
  pango_layout_set_spacing(l.get(), 2 * PANGO_SCALE);
  double h = 0;
  PangoLayoutIter* it = pango_layout_get_iter(l.get());
  do {
    PangoRectangle logical;
    pango_layout_iter_get_line_extents(it, nullptr, &logical);
    h += static_cast<double>(logical.height) / PANGO_SCALE + 2;
  } while (pango_layout_iter_next_line(it));
  pango_layout_iter_free(it);
  return h + 5;
}

void Document::paragraph(const std::string& markup, const std::string& font, double indent) {
  const auto last = markup.find_last_not_of(" \n");
  if (last != std::string::npos && markup[last] == ':') {
    leads_.push_back({false, markup, font, indent});
    return;
  }
  draw_paragraph(markup, font, indent);
}

void Document::draw_paragraph(const std::string& markup, const std::string& font, double indent) {
  LayoutPtr l(layout(markup, font, width() - indent));
  pango_layout_set_spacing(l.get(), 2 * PANGO_SCALE);
  {  // at least two lines (or the whole paragraph) together at the foot of a page
    const int lines = pango_layout_get_line_count(l.get());
    const double line_h = height_of(l.get()) / std::max(1, lines);
    ensure(std::min(lines, 2) * (line_h + 2));
  }
  PangoLayoutIter* it = pango_layout_get_iter(l.get());
  do {
    PangoRectangle logical;
    pango_layout_iter_get_line_extents(it, nullptr, &logical);
    const double top = static_cast<double>(logical.y) / PANGO_SCALE;
    const double h = static_cast<double>(logical.height) / PANGO_SCALE;
    const double base = static_cast<double>(pango_layout_iter_get_baseline(it)) / PANGO_SCALE;
    if (y_ + h > bottom()) new_page();
    cairo_move_to(cr_, left() + indent + static_cast<double>(logical.x) / PANGO_SCALE,
                  y_ + (base - top));
    pango_cairo_show_layout_line(cr_, pango_layout_iter_get_line_readonly(it));
    y_ += h + 2;
  } while (pango_layout_iter_next_line(it));
  pango_layout_iter_free(it);
  y_ += 5;
}

void Document::bullets(const std::vector<std::string>& items, const std::string& font) {
  for (const auto& item : items) {
    LayoutPtr l(layout(item, font, width() - 16));
    ensure(std::min(height_of(l.get()), 40.0));
    LayoutPtr dot(layout("•", font, 0));
    show(dot.get(), left() + 4, y_);
    draw_paragraph(item, font, 16);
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
  if (all + caption_h < bottom() - 70) ensure(all + caption_h + 8);
  else ensure(hh + 3 * first + caption_h);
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

double Document::figure_block_height(double h, const std::string& caption) {
  LayoutPtr cap(layout(caption, "DejaVu Sans 8.5", width() * 0.9, PANGO_ALIGN_CENTER));
  return 4 + h + 6 + height_of(cap.get()) + 12;
}

void Document::figure(const FigureArt& art, const std::string& caption, double width_fraction) {
  double w = width() * width_fraction;
  const double aspect = art.width > 0 && art.height > 0 ? art.height / art.width : 0.6;
  if (art.raster && art.width > 0) w = std::min(w, art.width * 72 / min_dpi);
  double h = w * aspect;
  if (h > max_figure_height()) {
    h = max_figure_height();
    w = h / aspect;
  }
  Float f{&art, caption, w, h};
  const double block = figure_block_height(h, caption);
  const double heading = leads_height();  // a waiting heading or lead-in goes first
  if (floats_.empty()) {
    const double room = bottom() - y_ - heading;
    double s = 1;
    if (block > room) s = (room - (block - h)) / h;  // shrink to the rest of the page?
    if (s >= figure_shrink_limit) {
      place_leads(block * s);
      f.w *= s;
      f.h *= s;
      place_figure(f);
      return;
    }
  }
  floats_.push_back(std::move(f));  // the text goes on; the figure opens the next page
}

void Document::place_figure(const Float& f) {
  LayoutPtr cap(layout(f.caption, "DejaVu Sans 8.5", width() * 0.9, PANGO_ALIGN_CENTER));
  const double ch = height_of(cap.get());
  const double x = left() + (width() - f.w) / 2;
  y_ += 4;
  if (!dry_) {
    if (f.art->draw) {
      f.art->draw(cr_, x, y_, f.w, f.h);
    } else {
      cairo_save(cr_);
      cairo_set_source_rgb(cr_, 0.6, 0.6, 0.6);
      cairo_rectangle(cr_, x, y_, f.w, f.h);
      cairo_stroke(cr_);
      LayoutPtr m(layout("(figure not available)", sans_font, 0));
      show(m.get(), x + 10, y_ + 10);
      cairo_restore(cr_);
    }
  }
  y_ += f.h + 6;
  show(cap.get(), left() + width() * 0.05, y_);
  y_ += ch + 12;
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

void Document::box(const std::string& title, const std::vector<std::string>& paragraphs, double r,
                   double g, double b) {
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
  cairo_set_source_rgb(cr_, r, g, b);
  cairo_rectangle(cr_, left(), y_, width(), h);
  cairo_fill_preserve(cr_);
  cairo_set_source_rgb(cr_, r * 0.6, g * 0.6, b * 0.6);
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
  const double step = 19;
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

}  // namespace dynlab::workbook
