// The size at which a layout's text is actually set: Pango's <sup>, <sub> and <small> shrink the
// font description's size, so the smallest run is asked of the shaped fonts, not of the markup.
//
// Example:
//   const double pt = smallest_font_size(layout);  // 8.33 for "x<sub>i</sub>" at 10 pt
#pragma once

#include <pango/pango.h>

namespace dynlab::document {

/// The smallest font size (points, at 72 units per inch) of a run of visible text in `layout`;
/// 0 when it has no text.
double smallest_font_size(PangoLayout* layout);

}  // namespace dynlab::document
