#include "pdf_writer.hpp"

#include <cairo-pdf.h>
#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>

namespace dynlab::ethics::detail {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

bool valid_markup(const std::string& markup) {
  GError* error = nullptr;
  const gboolean ok = pango_parse_markup(markup.c_str(), static_cast<int>(markup.size()), 0,
                                         nullptr, nullptr, nullptr, &error);
  if (error) g_error_free(error);
  return ok != 0;
}

std::string markdown_inline(const std::string& text) {
  // Pairs of **, *, _ and ` on the escaped text; anything unpaired is left as typed.
  std::string s = escape_markup(text);
  const auto pair = [&](const std::string& mark, const char* open, const char* close) {
    std::string out;
    std::size_t pos = 0;
    while (true) {
      const auto a = s.find(mark, pos);
      if (a == std::string::npos) break;
      const auto b = s.find(mark, a + mark.size());
      if (b == std::string::npos || b == a + mark.size()) break;
      out += s.substr(pos, a - pos) + open + s.substr(a + mark.size(), b - a - mark.size()) + close;
      pos = b + mark.size();
    }
    out += s.substr(pos);
    s = out;
  };
  pair("**", "<b>", "</b>");
  pair("`", "<tt>", "</tt>");
  pair("*", "<i>", "</i>");
  return valid_markup(s) ? s : escape_markup(text);
}

PdfWriter::PdfWriter(const std::string& title, std::string footer_text)
    : footer_(std::move(footer_text)) {
  surface_ = cairo_pdf_surface_create_for_stream(append, &bytes_, page_width, page_height);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot create a PDF surface");
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "dynlab ethics-reflection");
  cr_ = cairo_create(surface_);
}

PdfWriter::~PdfWriter() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

PangoLayout* PdfWriter::layout(const std::string& markup, const Font& font, double w) const {
  PangoLayout* l = pango_cairo_create_layout(cr_);
  PangoContext* ctx = pango_layout_get_context(l);
  pango_cairo_context_set_resolution(ctx, 72);  // pangocairo assumes 96 dpi: 12 pt would be 16
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  pango_cairo_context_set_font_options(ctx, fo);
  cairo_font_options_destroy(fo);
  pango_layout_context_changed(l);
  PangoFontDescription* desc = pango_font_description_from_string(font.family.c_str());
  pango_font_description_set_absolute_size(desc, font.size * PANGO_SCALE);
  pango_font_description_set_weight(desc, font.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_font_description_set_style(desc, font.italic ? PANGO_STYLE_ITALIC : PANGO_STYLE_NORMAL);
  pango_layout_set_font_description(l, desc);
  pango_font_description_free(desc);
  pango_layout_set_width(l, static_cast<int>((w > 0 ? w : width()) * PANGO_SCALE));
  pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_spacing(l, static_cast<int>(font.size * 0.25 * PANGO_SCALE));
  if (valid_markup(markup))
    pango_layout_set_markup(l, markup.c_str(), -1);
  else
    pango_layout_set_text(l, markup.c_str(), -1);
  return l;
}

void PdfWriter::place(const std::string& markup, const Font& font, double x, double y, double w) {
  PangoLayout* l = layout(markup, font, w);
  cairo_set_source_rgb(cr_, font.r, font.g, font.b);
  cairo_move_to(cr_, x, y);
  pango_cairo_show_layout(cr_, l);
  g_object_unref(l);
}

double PdfWriter::measure(const std::string& markup, const Font& font, double w) const {
  PangoLayout* l = layout(markup, font, w);
  int pw = 0, ph = 0;
  pango_layout_get_size(l, &pw, &ph);
  g_object_unref(l);
  return static_cast<double>(ph) / PANGO_SCALE;
}

double PdfWriter::text(const std::string& markup, const Font& font, double space_after,
                       double indent, double w) {
  PangoLayout* l = layout(markup, font, w > 0 ? w : width() - indent);
  cairo_set_source_rgb(cr_, font.r, font.g, font.b);
  PangoLayoutIter* it = pango_layout_get_iter(l);
  double page_origin = y_;  // where the layout's top is (or would be) on this page
  double consumed = 0;      // layout height placed on earlier pages
  double used = 0;
  do {
    PangoRectangle logical;
    pango_layout_iter_get_line_extents(it, nullptr, &logical);
    const double top = static_cast<double>(logical.y) / PANGO_SCALE;
    const double h = static_cast<double>(logical.height) / PANGO_SCALE;
    double line_y = page_origin + top - consumed;
    if (line_y + h > page_height - margin_bottom && line_y > margin_top + 0.5) {
      new_page();  // this line starts the next page
      page_origin = y_;
      consumed = top;
      line_y = y_;
    }
    const double baseline = static_cast<double>(pango_layout_iter_get_baseline(it)) / PANGO_SCALE;
    cairo_set_source_rgb(cr_, font.r, font.g, font.b);
    cairo_move_to(cr_, margin_x + indent + static_cast<double>(logical.x) / PANGO_SCALE,
                  line_y + baseline - top);
    pango_cairo_show_layout_line(cr_, pango_layout_iter_get_line_readonly(it));
    used = line_y + h - page_origin;
  } while (pango_layout_iter_next_line(it));
  pango_layout_iter_free(it);
  g_object_unref(l);
  y_ = page_origin + used + space_after;
  return used;
}

void PdfWriter::skip(double dy) {
  if (y_ + dy > page_height - margin_bottom)
    new_page();
  else
    y_ += dy;
}

void PdfWriter::need(double height) {
  if (y_ + height > page_height - margin_bottom && y_ > margin_top) new_page();
}

void PdfWriter::new_page() {
  footer();
  cairo_show_page(cr_);
  ++page_;
  y_ = margin_top;
}

void PdfWriter::block(double height, const std::function<void(cairo_t*, double, double)>& draw) {
  need(height);
  cairo_save(cr_);
  draw(cr_, margin_x, y_);
  cairo_restore(cr_);
  y_ += height;
}

void PdfWriter::footer() {
  const double saved = y_;
  Font f{7, false, false, 0.45, 0.45, 0.45};
  PangoLayout* l = layout(escape_markup(fmt::format("{}  ·  page {}", footer_, page_)), f, width());
  pango_layout_set_alignment(l, PANGO_ALIGN_RIGHT);
  cairo_set_source_rgb(cr_, f.r, f.g, f.b);
  cairo_move_to(cr_, margin_x, page_height - margin_bottom + 24);
  pango_cairo_show_layout(cr_, l);
  g_object_unref(l);
  y_ = saved;
}

std::string PdfWriter::finish() {
  if (!finished_) {
    footer();
    cairo_show_page(cr_);
    cairo_destroy(cr_);
    cr_ = nullptr;
    cairo_surface_finish(surface_);
    const cairo_status_t status = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    finished_ = true;
    if (status != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("PDF output failed: ") + cairo_status_to_string(status));
  }
  return bytes_;
}

}  // namespace dynlab::ethics::detail
