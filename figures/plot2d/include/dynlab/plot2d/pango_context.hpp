// The presentation layer's one Pango setup: the text of plots, of the workbook's pages and of the
// ethics PDF is laid out by a context made here, so a 10 pt string is 10 pt everywhere and the
// same markup breaks the same way on PNG, SVG and PDF.
//
// Example:
//   plot2d::PangoContextPtr pango = plot2d::make_pango_context(cr);
//   PangoLayout* l = pango_layout_new(pango.get());
#pragma once

#include <cairo.h>

#include <memory>

// Pango's own declaration (pango/pango-context.h), so that this header needs no Pango include.
typedef struct _PangoContext PangoContext;

namespace dynlab::plot2d {

/// Releases a context made by make_pango_context (g_object_unref).
struct PangoContextDeleter {
  void operator()(PangoContext* context) const;
};
using PangoContextPtr = std::unique_ptr<PangoContext, PangoContextDeleter>;

/// A Pango context for drawing into `cr`, whose user space is points: 72 units per inch
/// (pangocairo's default of 96 would make 12 pt 16 pt), no hinting and unrounded glyph positions,
/// so that a layout measures the same on every surface. Before laying out into a `cr` whose
/// transformation changed, call pango_cairo_update_context(cr, context).
PangoContextPtr make_pango_context(cairo_t* cr);

}  // namespace dynlab::plot2d
