#include "dynlab/document/accents.hpp"

#include <map>
#include <string>

namespace dynlab::document {

namespace {

/// 1 for U+0307, 2 for U+0308, 3 for U+0302 at byte i of s (two bytes each in UTF-8: CC 87,
/// CC 88, CC 82), else 0.
int accent_at(const char* s, std::size_t n, std::size_t i) {
  if (i + 1 >= n || static_cast<unsigned char>(s[i]) != 0xCC) return 0;
  const auto b = static_cast<unsigned char>(s[i + 1]);
  return b == 0x87 ? 1 : b == 0x88 ? 2 : b == 0x82 ? 3 : 0;
}

bool continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

/// A glyph's place: its cluster's first and last byte, its ink box in layout coordinates, its
/// font size and slant, and how many glyphs the cluster has.
struct Placed {
  int first = 0, end = 0, glyphs = 0;
  double x = 0, top = 0, w = 0, h = 0, size = 0;
  bool italic = false;
};

/// Every cluster's first glyph, keyed by the cluster's first byte.
std::map<int, Placed> clusters(PangoLayout* layout) {
  std::map<int, Placed> out;
  PangoLayoutIter* it = pango_layout_get_iter(layout);
  do {
    PangoLayoutRun* run = pango_layout_iter_get_run_readonly(it);
    if (!run) continue;
    PangoRectangle logical;
    pango_layout_iter_get_run_extents(it, nullptr, &logical);
    const int baseline = pango_layout_iter_get_baseline(it);
    PangoFontDescription* fd = pango_font_describe_with_absolute_size(run->item->analysis.font);
    const double size = static_cast<double>(pango_font_description_get_size(fd)) / PANGO_SCALE;
    const bool italic = pango_font_description_get_style(fd) != PANGO_STYLE_NORMAL;
    pango_font_description_free(fd);
    const PangoGlyphString* gs = run->glyphs;
    int x = logical.x;
    for (int g = 0; g < gs->num_glyphs; ++g) {
      const PangoGlyphInfo& gi = gs->glyphs[g];
      const int byte = run->item->offset + gs->log_clusters[g];
      auto [pos, fresh] = out.try_emplace(byte);
      Placed& p = pos->second;
      ++p.glyphs;
      if (fresh) {
        PangoRectangle ink;
        pango_font_get_glyph_extents(run->item->analysis.font, gi.glyph, &ink, nullptr);
        const double s = PANGO_SCALE;
        p.first = byte;
        p.x = (x + gi.geometry.x_offset + ink.x) / s;
        p.top = (baseline + gi.geometry.y_offset + ink.y) / s;
        p.w = ink.width / s;
        p.h = ink.height / s;
        p.size = size;
        p.italic = italic;
      }
      x += gi.geometry.width;
    }
  } while (pango_layout_iter_next_run(it));
  pango_layout_iter_free(it);
  return out;
}

}  // namespace

void hide_combining_accents(PangoLayout* layout) {
  const char* text = pango_layout_get_text(layout);
  const std::size_t n = std::char_traits<char>::length(text);
  PangoAttrList* attrs = pango_layout_get_attributes(layout);
  attrs = attrs ? pango_attr_list_copy(attrs) : pango_attr_list_new();
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!accent_at(text, n, i)) continue;
    // 257 of 65535 (0.4%): invisible, yet the mark stays in the PDF's text layer (Cairo drops
    // text below 256 as clear).
    PangoAttribute* a = pango_attr_foreground_alpha_new(257);
    a->start_index = static_cast<guint>(i);
    a->end_index = static_cast<guint>(i + 2);
    pango_attr_list_insert(attrs, a);
    any = true;
  }
  if (any) pango_layout_set_attributes(layout, attrs);
  pango_attr_list_unref(attrs);
}

std::vector<AccentMark> accent_marks(PangoLayout* layout) {
  const char* text = pango_layout_get_text(layout);
  const std::size_t n = std::char_traits<char>::length(text);
  std::vector<AccentMark> out;
  std::map<int, Placed> placed;
  bool measured = false;
  int dots_above = 0;  // accents already stacked over the current base
  int base = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const int kind = accent_at(text, n, i);
    if (!kind) {
      if (!continuation(static_cast<unsigned char>(text[i]))) {
        base = static_cast<int>(i);
        dots_above = 0;
      }
      continue;
    }
    if (base < 0) continue;
    if (!measured) placed = clusters(layout), measured = true;
    // The cluster holding the base: the last one that starts at or before it.
    auto c = placed.upper_bound(base);
    if (c == placed.begin()) continue;
    --c;
    const Placed& p = c->second;
    // One glyph for base and mark: the font composed them (ẋ), the accent is already ink.
    const auto next = std::next(c);
    const int cluster_end = next == placed.end() ? static_cast<int>(n) : next->first;
    if (p.glyphs == 1 && static_cast<int>(i) < cluster_end) continue;
    const double slant = p.italic ? 0.13 * p.h : 0;  // the top of an italic leans right
    AccentMark m;
    m.x = p.x + p.w / 2 + slant;
    m.base_top = p.top - 0.28 * p.size * dots_above;
    m.size = p.size;
    m.italic = p.italic;
    m.dots = kind;
    out.push_back(m);
    ++dots_above;
    ++i;
  }
  return out;
}

std::vector<Dot> accent_dots(const AccentMark& m) {
  if (m.dots == 3) return {};  // a hat: accent_hat
  // the gap below the dot, as it looks: STIX Italic's ink box reaches above its outlines
  const double gap = (m.italic ? 0.2 : 0.1) * m.size;
  const double r = 0.062 * m.size, y = m.base_top - gap - r;
  if (m.dots == 1) return {{m.x, y, r}};
  const double half = 0.14 * m.size;
  return {{m.x - half, y, r}, {m.x + half, y, r}};
}

void draw_accent_marks(cairo_t* cr, const std::vector<AccentMark>& marks, double dx, double dy,
                       double from, double to) {
  cairo_save(cr);
  cairo_new_path(cr);
  for (const AccentMark& m : marks) {
    if (m.base_top < from || m.base_top >= to) continue;
    if (m.dots == 3) {  // a hat: a chevron, its stroke as wide as the dots
      const double half = 0.2 * m.size, rise = 0.14 * m.size, y = dy + m.base_top - 0.1 * m.size;
      cairo_save(cr);
      cairo_set_line_width(cr, 0.055 * m.size);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
      cairo_move_to(cr, dx + m.x - half, y);
      cairo_line_to(cr, dx + m.x, y - rise);
      cairo_line_to(cr, dx + m.x + half, y);
      cairo_stroke(cr);
      cairo_restore(cr);
      continue;
    }
    for (const Dot& d : accent_dots(m)) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, dx + d.x, dy + d.y, d.r, 0, 6.283185307179586);
    }
  }
  cairo_fill(cr);
  cairo_restore(cr);
}

void draw_accents(cairo_t* cr, PangoLayout* layout, double x, double y) {
  const std::vector<AccentMark> marks = accent_marks(layout);
  if (!marks.empty()) draw_accent_marks(cr, marks, x, y, -1e9, 1e9);
}

}  // namespace dynlab::document
