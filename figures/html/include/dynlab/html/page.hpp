// One self-contained HTML page: the shared stylesheet, headings, paragraphs, lists, tables and
// PNG images embedded as data URIs, so a report opens from a USB stick or an LMS upload with
// nothing loaded from elsewhere. Every text argument is escaped; the only ways to put markup in
// are the *_markup functions, markup() and Cell::raw, for markup the caller built from escaped parts.
//
//   html::Page page("Statics — class report");
//   page.heading(1, "Statics — class report").paragraph("7 of 7 students graded.");
//   html::Table t({"student", "score"});
//   t.row({html::Cell::text("alice"), html::Cell::text("30.00", "n")});
//   page.table(t).image(png_bytes, "score histogram");
//   write_file_atomically("class-report.html", page.str());
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dynlab/util/escape.hpp"

namespace dynlab::html {

/// The one stylesheet of every page (readable from a 390 px phone to a 1280 px screen: a
/// max-width column, images that shrink, tables that scroll sideways rather than overflow).
const std::string& stylesheet();

/// An <img> holding `png` as a data:image/png;base64 URI, with `alt` as its alternative text;
/// `width` and `height` (CSS pixels, 0 = the image's own) are the size it is shown at.
std::string image(const std::vector<unsigned char>& png, std::string_view alt, int width = 0,
                  int height = 0);

/// One table cell: its content as markup, an optional class ("n" right-aligns numbers) and span.
struct Cell {
  std::string markup;
  std::string css_class;
  int colspan = 1;
  /// Plain text, escaped.
  static Cell text(std::string_view text, std::string_view css_class = {});
  /// Markup the caller built (already escaped where it holds text).
  static Cell raw(std::string markup, std::string_view css_class = {});
};

/// A table with a header row; it scrolls sideways inside its own box on narrow screens.
class Table {
 public:
  /// The header cells, plain text (escaped).
  explicit Table(const std::vector<std::string>& header);
  Table& row(const std::vector<Cell>& cells);
  std::string str() const;

 private:
  std::string rows_;
};

class Page {
 public:
  /// A page titled `title` (escaped) in language `lang`, with the shared stylesheet.
  explicit Page(std::string_view title, std::string_view lang = "en");

  /// <h1>…<h6>, plain text; `css_class` optional.
  Page& heading(int level, std::string_view text, std::string_view css_class = {});
  Page& heading_markup(int level, std::string_view markup, std::string_view css_class = {});
  /// A paragraph of plain text; `css_class` optional.
  Page& paragraph(std::string_view text, std::string_view css_class = {});
  Page& paragraph_markup(std::string_view markup, std::string_view css_class = {});
  /// A bulleted (or numbered) list of plain-text items.
  Page& list(const std::vector<std::string>& items, bool numbered = false);
  Page& list_markup(const std::vector<std::string>& items, bool numbered = false);
  /// Preformatted plain text.
  Page& preformatted(std::string_view text);
  Page& table(const Table& table);
  /// A PNG image (see html::image()).
  Page& image(const std::vector<unsigned char>& png, std::string_view alt, int width = 0,
              int height = 0);
  /// Markup the caller built (already escaped where it holds text): images side by side in a
  /// <div class="figures">, a report's case boxes.
  Page& markup(std::string_view markup);

  /// The whole document, <!DOCTYPE html> to </html>.
  std::string str() const;

 private:
  std::string head_, body_;
};

}  // namespace dynlab::html
