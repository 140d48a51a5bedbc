// The flow: pages, their frame, text layout, paragraphs and the blocks that wait for the next.
#include "dynlab/document/document.hpp"

#include <cairo-pdf.h>

#include <algorithm>

#include "dynlab/document/accents.hpp"
#include "dynlab/document/font_size.hpp"
#include "dynlab/document/markup.hpp"
#include "dynlab/document/plain_math.hpp"
#include "dynlab/document/pre_scripts.hpp"
#include "dynlab/util/escape.hpp"

namespace dynlab::document {

namespace {

/// A code name of at most this many characters is kept on one line, its hyphens included.
constexpr std::size_t unbroken_code_chars = 24;

/// Code (<tt>) never gets a hyphen Pango invents ("joint_torques_from_for-ce"), and a short code
/// name is not broken at all, not even at its own hyphen ("make-" / "cases").
std::string code_without_breaks(const std::string& markup) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t open; (open = markup.find("<tt>", at)) != std::string::npos;) {
    const std::size_t close = markup.find("</tt>", open);
    if (close == std::string::npos) break;
    const std::string code = markup.substr(open + 4, close - open - 4);
    const bool short_name = code.find(' ') == std::string::npos && code.find('<') == std::string::npos &&
                            code.size() <= unbroken_code_chars;
    out += markup.substr(at, open - at) + "<tt><span insert_hyphens=\"false\"" +
           (short_name ? " allow_breaks=\"false\"" : "") + ">" + code + "</span></tt>";
    at = close + 5;
  }
  return out + markup.substr(at);
}

}  // namespace

Document::Document(cairo_surface_t* surface, PageStyle style, bool dry)
    : surface_(surface),
      cr_(cairo_create(surface)),
      pango_(plot2d::make_pango_context(cr_)),
      style_(std::move(style)),
      dry_(dry) {}

Document::~Document() {
  pango_.reset();  // before its cairo_t
  cairo_destroy(cr_);
}

LayoutPtr Document::layout(const std::string& markup, const std::string& font, double width,
                           PangoAlignment align) {
  LayoutPtr l(pango_layout_new(pango_.get()));
  PangoFontDescription* fd = pango_font_description_from_string(font.c_str());
  pango_layout_set_font_description(l.get(), fd);
  const double size = static_cast<double>(pango_font_description_get_size(fd)) / PANGO_SCALE;
  pango_font_description_free(fd);
  if (width > 0) {
    pango_layout_set_width(l.get(), static_cast<int>(width * PANGO_SCALE));
    pango_layout_set_wrap(l.get(), PANGO_WRAP_WORD_CHAR);
  }
  pango_layout_set_alignment(l.get(), align);
  if (!valid_markup(markup))
    pango_layout_set_text(l.get(), markup.c_str(), -1);
  else if (markup.find("<su") == std::string::npos)
    pango_layout_set_markup(l.get(), code_without_breaks(markup).c_str(), -1);
  else  // scripts of an explicit size, never below 7 pt
    pango_layout_set_markup(l.get(), code_without_breaks(sized_scripts(markup, size)).c_str(), -1);
  hide_combining_accents(l.get());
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
  stack_pre_scripts(l);
  cairo_move_to(cr_, x, y);
  pango_cairo_show_layout(cr_, l);
  draw_accents(cr_, l, x, y);
  note_sizes(l);
}

void Document::note_sizes(PangoLayout* l) { note_size(smallest_font_size(l)); }

void Document::note_size(double size, bool raster) {
  if (!(size > 0)) return;
  if (smallest_text_ == 0 || size < smallest_text_) smallest_text_ = size;
  if (raster && (smallest_raster_text_ == 0 || size < smallest_raster_text_)) smallest_raster_text_ = size;
}

LayoutPtr Document::text_layout(const std::string& markup, const TextStyle& style) {
  LayoutPtr l = layout(markup, style.font, style.width > 0 ? style.width : width() - style.indent);
  pango_layout_set_spacing(l.get(), static_cast<int>(style.leading * PANGO_SCALE));
  return l;
}

void Document::place(const std::string& markup, const TextStyle& style, double x, double y,
                     double w) {
  TextStyle s = style;
  s.width = w;
  LayoutPtr l = text_layout(markup, s);
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, style.colour.r, style.colour.g, style.colour.b);
  show(l.get(), x, y);
  cairo_restore(cr_);
}

double Document::measure(const std::string& markup, const TextStyle& style) {
  return height_of(text_layout(markup, style).get());
}

// --- pages ---

void Document::new_page(bool plain) {
  if (page_ > 0) cairo_show_page(cr_);
  ++page_;
  y_ = top();
  if (plain) return;
  decorate();
  // Figures that floated open the page, in their order, as many as fit.
  while (!floats_.empty() &&
         y_ + figure_block_height(floats_.front().h, floats_.front().caption) <= bottom()) {
    place_figure(floats_.front());
    floats_.pop_front();
  }
}

void Document::decorate() {
  cairo_save(cr_);
  running_header();
  footer();
  cairo_restore(cr_);
}

void Document::running_header() {
  if (header_.empty() && style_.header_right.empty()) return;
  cairo_set_source_rgb(cr_, 0.35, 0.35, 0.35);
  LayoutPtr h = layout(escape_markup(header_), "DejaVu Sans 8", 0);
  show(h.get(), left(), top() - 32);
  LayoutPtr e = layout(escape_markup(style_.header_right), "DejaVu Sans 8", 0);
  show(e.get(), right() - width_of(e.get()), top() - 32);
  cairo_set_line_width(cr_, 0.5);
  cairo_move_to(cr_, left(), top() - 18);
  cairo_line_to(cr_, right(), top() - 18);
  cairo_stroke(cr_);
}

void Document::footer() {
  if (style_.footer.empty()) {
    cairo_set_source_rgb(cr_, 0.35, 0.35, 0.35);
    LayoutPtr p = layout(std::to_string(page_), "DejaVu Sans 9", 0);
    show(p.get(), (page_w - width_of(p.get())) / 2, page_h - 42);
    return;
  }
  cairo_set_source_rgb(cr_, 0.45, 0.45, 0.45);
  LayoutPtr f = layout(escape_markup(style_.footer + "  ·  page " + std::to_string(page_)),
                       "DejaVu Sans 7", width(), PANGO_ALIGN_RIGHT);
  show(f.get(), left(), bottom() + 24);
}

void Document::ensure(double height) {
  if (!leads_.empty()) return place_leads(height);
  if (y_ + height <= bottom() || (page_ > 0 && y_ <= top() && floats_.empty())) return;
  new_page();
  // Floating figures opened the page and left too little room: they get the page to themselves.
  if (y_ + height > bottom() && height <= bottom() - top()) new_page();
}

void Document::skip(double height) {
  if (y_ + height > bottom())
    new_page();
  else
    y_ += height;
}

void Document::block(double height,
                     const std::function<void(cairo_t* cr, double x, double y)>& draw) {
  ensure(height);
  cairo_save(cr_);
  draw(cr_, left(), y_);
  cairo_restore(cr_);
  y_ += height;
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

// --- headings and paragraphs ---

void Document::chapter_heading(const std::string& number, const std::string& title,
                               const std::string& dest) {
  flush_floats();  // a chapter's figures stay in the chapter
  new_page();
  y_ += 30;
  cairo_save(cr_);
  if (!dry_) cairo_tag_begin(cr_, CAIRO_TAG_DEST, ("name='" + dest + "'").c_str());
  cairo_set_source_rgb(cr_, 0.12, 0.27, 0.50);
  LayoutPtr n = layout(escape_markup(number), "DejaVu Sans Bold 13", 0);
  show(n.get(), left(), y_);
  y_ += height_of(n.get()) + 4;
  LayoutPtr t = layout(plain_math_markup(title), "DejaVu Sans Bold 22", width());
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
  flush_floats();  // a figure stays in the section that refers to it
  leads_.push_back({true, title, dest, {}});  // drawn with the block that follows it
}

double Document::leads_height() {
  double h = 0;
  for (const auto& l : leads_) {
    if (l.heading) {
      LayoutPtr t = layout(plain_math_markup(l.text), "DejaVu Sans Bold 12.5", width());
      h += 8 + height_of(t.get()) + 6;
    } else {
      h += paragraph_height(l.text, l.style);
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
      draw_heading(l.text, l.dest);
    else
      draw_paragraph(l.text, l.style);
  }
}

void Document::draw_heading(const std::string& title, const std::string& dest) {
  LayoutPtr t = layout(plain_math_markup(title), "DejaVu Sans Bold 12.5", width());
  y_ += 8;
  cairo_save(cr_);
  if (!dest.empty() && !dry_) cairo_tag_begin(cr_, CAIRO_TAG_DEST, ("name='" + dest + "'").c_str());
  cairo_set_source_rgb(cr_, 0.12, 0.27, 0.50);
  show(t.get(), left(), y_);
  if (!dest.empty() && !dry_) cairo_tag_end(cr_, CAIRO_TAG_DEST);
  cairo_restore(cr_);
  y_ += height_of(t.get()) + 6;
}

TextStyle Document::body_style(const std::string& font, double indent) const {
  TextStyle s;
  s.font = font;
  s.indent = indent;
  return s;
}

double Document::paragraph_height(const std::string& markup, const TextStyle& style) {
  return measure(markup, style) + style.space_after;
}

double Document::paragraph_height(const std::string& markup, const std::string& font,
                                  double indent) {
  return paragraph_height(markup, body_style(font, indent));
}

void Document::paragraph(const std::string& markup, const std::string& font, double indent) {
  paragraph(markup, body_style(font, indent));
}

double Document::paragraph(const std::string& markup, const TextStyle& style) {
  const auto last = markup.find_last_not_of(" \n");
  if (style.colon_leads_in && last != std::string::npos && markup[last] == ':') {
    leads_.push_back({false, markup, "", style});
    return y_;
  }
  return draw_paragraph(markup, style);
}

double Document::draw_paragraph(const std::string& markup, const TextStyle& style) {
  LayoutPtr l = text_layout(markup, style);
  {  // `keep_lines` lines (or the whole paragraph) together at the foot of a page
    const int lines = pango_layout_get_line_count(l.get());
    const double line_h = height_of(l.get()) / std::max(1, lines);
    ensure(std::min(lines, style.keep_lines) * (line_h + style.leading));
  }
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, style.colour.r, style.colour.g, style.colour.b);
  double first_top = -1;
  note_sizes(l.get());
  stack_pre_scripts(l.get());
  const std::vector<AccentMark> marks = accent_marks(l.get());
  PangoLayoutIter* it = pango_layout_get_iter(l.get());
  do {
    PangoRectangle logical;
    pango_layout_iter_get_line_extents(it, nullptr, &logical);
    const double top_of_line = static_cast<double>(logical.y) / PANGO_SCALE;
    const double h = static_cast<double>(logical.height) / PANGO_SCALE;
    const double base = static_cast<double>(pango_layout_iter_get_baseline(it)) / PANGO_SCALE;
    if (first_top >= 0) y_ += style.leading;
    if (y_ + h > bottom() && y_ > top() + 0.5) new_page();
    if (first_top < 0) first_top = y_;
    cairo_move_to(cr_, left() + style.indent + static_cast<double>(logical.x) / PANGO_SCALE,
                  y_ + (base - top_of_line));
    pango_cairo_show_layout_line(cr_, pango_layout_iter_get_line_readonly(it));
    if (!marks.empty())
      draw_accent_marks(cr_, marks, left() + style.indent, y_ - top_of_line, top_of_line,
                        top_of_line + h);
    y_ += h;
  } while (pango_layout_iter_next_line(it));
  pango_layout_iter_free(it);
  cairo_restore(cr_);
  y_ += style.space_after;
  return first_top;
}

// --- links and bookmarks ---

void Document::begin_link(const std::string& dest) {
  if (!dry_) cairo_tag_begin(cr_, CAIRO_TAG_LINK, ("dest='" + dest + "'").c_str());
}

void Document::end_link() {
  if (!dry_) cairo_tag_end(cr_, CAIRO_TAG_LINK);
}

int Document::outline(int parent, const std::string& title, const std::string& dest, bool open) {
  if (dry_) return 0;
  return cairo_pdf_surface_add_outline(
      surface_, parent, plain_math_text(title).c_str(), ("dest='" + dest + "'").c_str(),
      open ? CAIRO_PDF_OUTLINE_FLAG_OPEN : static_cast<cairo_pdf_outline_flags_t>(0));
}

}  // namespace dynlab::document
