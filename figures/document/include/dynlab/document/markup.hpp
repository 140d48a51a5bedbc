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

/// A paragraph of Markdown (**bold**, *italic*, `code`) as Pango markup; unpaired marks stay text.
std::string markdown_inline(const std::string& text);

}  // namespace dynlab::document
