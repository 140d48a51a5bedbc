// Pango markup for the document engine: whether a string is valid markup, and inline Markdown
// (**bold**, *italic*, `code`) of a student's text turned into markup. Plain text is escaped
// with the support layer's one escape (dynlab/util/escape.hpp: escape_markup).
//
// Example:
//   document::markdown_inline("a **safe** `stop`")  // "a <b>safe</b> <tt>stop</tt>"
#pragma once

#include <string>

namespace dynlab::document {

/// True when Pango accepts the markup.
bool valid_markup(const std::string& markup);

/// The markup with each <sup>/<sub> as a span of an explicit size: 70% of the size around it
/// (text set at `size` points), never below `min_size`, raised or lowered from the baseline it
/// sits on. Pango's own scripts shrink by 70% per level, so a nested subscript of 8.5 pt text
/// came out at 4.2 pt.
std::string sized_scripts(const std::string& markup, double size, double min_size = 7);

/// A paragraph of Markdown (**bold**, *italic*, `code`) as Pango markup; unpaired marks stay text.
std::string markdown_inline(const std::string& text);

}  // namespace dynlab::document
