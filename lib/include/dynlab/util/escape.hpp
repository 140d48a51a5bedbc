// The one escape for text placed inside markup: Pango markup (plot2d's labels, the PDF engines) and
// HTML (the grader's reports, the ethics summary) share the five XML special characters.
#pragma once

#include <string>
#include <string_view>

namespace dynlab {

/// `text` with & < > ' " replaced by their entities, for plain strings that must not be read as
/// markup (valid in Pango markup, HTML text and quoted HTML attributes alike).
/// Example: `escape_markup("a < b & \"c\"")` → "a &lt; b &amp; &quot;c&quot;".
std::string escape_markup(std::string_view text);

}  // namespace dynlab
