#include "dynlab/plot2d/pango_context.hpp"

#include <pango/pangocairo.h>

namespace dynlab::plot2d {

void PangoContextDeleter::operator()(PangoContext* context) const {
  if (context) g_object_unref(context);
}

PangoContextPtr make_pango_context(cairo_t* cr) {
  PangoContextPtr context(pango_cairo_create_context(cr));
  pango_cairo_context_set_resolution(context.get(), 72);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context.get(), options);
  cairo_font_options_destroy(options);
  pango_context_set_round_glyph_positions(context.get(), FALSE);
  return context;
}

}  // namespace dynlab::plot2d
