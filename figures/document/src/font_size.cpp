#include "dynlab/document/font_size.hpp"

#include <algorithm>

namespace dynlab::document {

double smallest_font_size(PangoLayout* layout) {
  double smallest = 0;
  PangoLayoutIter* it = pango_layout_get_iter(layout);
  do {
    PangoLayoutRun* run = pango_layout_iter_get_run_readonly(it);
    if (!run || run->glyphs->num_glyphs == 0) continue;
    PangoFontDescription* fd = pango_font_describe_with_absolute_size(run->item->analysis.font);
    const double size = static_cast<double>(pango_font_description_get_size(fd)) / PANGO_SCALE;
    pango_font_description_free(fd);
    smallest = smallest == 0 ? size : std::min(smallest, size);
  } while (pango_layout_iter_next_run(it));
  pango_layout_iter_free(it);
  return smallest;
}

}  // namespace dynlab::document
