// Combining accents (U+0307 dot, U+0308 two dots, U+0302 hat) drawn as ink over their base glyph. Pango places
// them badly or not at all over Greek and italic letters (θ̇, Ω̇ come out as θ, Ω; the dots of V̇,
// ω̇ land beside the letter), so the engine keeps the marks in the text (the PDF's text layer
// still reads "θ̇"), makes them transparent, and draws each accent itself from the base glyph's
// ink box: centred over it (shifted by the slant of an italic), a fixed gap above its top.
//
// Example:
//   hide_combining_accents(layout);           // after pango_layout_set_markup
//   pango_cairo_show_layout(cr, layout);
//   draw_accents(cr, layout, x, y);           // the layout's top-left corner at (x, y)
#pragma once

#include <cairo.h>
#include <pango/pango.h>

#include <vector>

namespace dynlab::document {

/// One accent to draw, in the layout's coordinates (points, y down from its top).
struct AccentMark {
  double x = 0;         ///< horizontal centre of the accent
  double base_top = 0;  ///< top of the base glyph's ink
  double size = 0;      ///< font size of the base glyph (points)
  bool italic = false;  ///< the base is italic (its reported ink top sits higher than its ink)
  int dots = 1;         ///< 1: U+0307, 2: U+0308, 3: U+0302 (a hat)
};

/// Makes every U+0307/U+0308/U+0302 of the layout's text transparent (they stay in the text).
void hide_combining_accents(PangoLayout* layout);

/// The accents of the layout's text that Pango did not compose into one glyph with their base.
std::vector<AccentMark> accent_marks(PangoLayout* layout);

/// The centre (x, y) of each dot of `mark`, and its radius.
struct Dot {
  double x, y, r;
};
std::vector<Dot> accent_dots(const AccentMark& mark);

/// Draws those of `marks` whose base top lies in [from, to) (layout coordinates), each moved
/// by (dx, dy), in the current source colour.
void draw_accent_marks(cairo_t* cr, const std::vector<AccentMark>& marks, double dx, double dy,
                       double from, double to);

/// Draws the accents of a layout placed with its top-left corner at (x, y), in the current
/// source colour.
void draw_accents(cairo_t* cr, PangoLayout* layout, double x, double y);

}  // namespace dynlab::document
