// Pre-scripts in running text and table cells: a pre-superscript and a pre-subscript of one
// symbol (the lecture's ᴬ_B R, "<sup>A</sup><sub>B</sub>R") stacked over each other and
// right-aligned against their base, as the maths path sets them in displayed equations. Pango
// sets the two scripts side by side ("A B R"), so after it has laid the text out, the glyphs of
// the pair are moved: the second script goes under the first and the pair takes the width of
// the wider one. The text stays as it was (the PDF's text layer still reads "ABR").
// A pair is two script runs (a raise and a lower, either order) with nothing between them, that
// open a symbol (at the start, after a space, an opening bracket or an operator) and are
// followed by its base.
//
// Example:
//   LayoutPtr l = d.layout("turned by <sup>A</sup><sub>B</sub>R", font, width);
//   stack_pre_scripts(l.get());      // once laid out, before drawing (a second call does nothing)
//   pango_cairo_show_layout(cr, l.get());
#pragma once

#include <pango/pango.h>

namespace dynlab::document {

/// Stacks every pre-script pair of the laid-out `layout` (see above); returns how many.
int stack_pre_scripts(PangoLayout* layout);

}  // namespace dynlab::document
