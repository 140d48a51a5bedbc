// A small flowing-text PDF writer on Cairo + Pango (private to dynlab_ethics): A4 pages, text
// blocks laid out by Pango at 72 dpi (so 10 pt is 10 pt on the page), broken across pages line by
// line, rectangles and figures from plot2d placed in the flow.
#pragma once

#include <cairo.h>
#include <pango/pangocairo.h>

#include <functional>
#include <string>
#include <vector>

#include "dynlab/plot2d/ticks.hpp"
#include "dynlab/util/escape.hpp"

namespace dynlab::ethics::detail {

struct Font {
  double size = 10;
  bool bold = false;
  bool italic = false;
  double r = 0.1, g = 0.1, b = 0.1;  ///< colour
  std::string family = "DejaVu Sans";
};

class PdfWriter {
 public:
  static constexpr double page_width = 595.276, page_height = 841.89;  // A4 in points
  static constexpr double margin_x = 56, margin_top = 56, margin_bottom = 60;

  /// `title` goes into the PDF's metadata; `footer` is printed on every page with its number.
  PdfWriter(const std::string& title, std::string footer);
  ~PdfWriter();
  PdfWriter(const PdfWriter&) = delete;
  PdfWriter& operator=(const PdfWriter&) = delete;

  cairo_t* cairo() const { return cr_; }
  double y() const { return y_; }
  double width() const { return page_width - 2 * margin_x; }
  double left() const { return margin_x; }
  double space_left() const { return page_height - margin_bottom - y_; }

  /// Pango markup laid out `width` points wide (0: the text column) at x offset `indent`.
  /// Breaks onto new pages between lines. Returns the height used on the last page.
  double text(const std::string& markup, const Font& font, double space_after = 0,
              double indent = 0, double width = 0);
  /// Draws `markup` with its top-left corner at (x, y) without moving the cursor or breaking pages.
  void place(const std::string& markup, const Font& font, double x, double y, double width);
  /// The height `markup` would take.
  double measure(const std::string& markup, const Font& font, double width = 0) const;
  /// Vertical space; starts a new page when it does not fit.
  void skip(double dy);
  /// A new page unless `height` fits on this one.
  void need(double height);
  void new_page();
  /// Places something `height` points tall at the cursor: draw(cr, x, y) draws it.
  void block(double height, const std::function<void(cairo_t*, double, double)>& draw);

  /// Finishes the document and returns the PDF bytes.
  std::string finish();

 private:
  PangoLayout* layout(const std::string& markup, const Font& font, double width) const;
  void footer();

  std::string bytes_;
  std::string footer_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  double y_ = margin_top;
  int page_ = 1;
  bool finished_ = false;
};

/// Plain text escaped for Pango markup: the support layer's one escape (dynlab/util/escape.hpp).
using dynlab::escape_markup;
/// A paragraph of Markdown (**bold**, *italic*, `code`) as Pango markup; unpaired marks stay text.
std::string markdown_inline(const std::string& text);
/// True when Pango accepts the markup.
bool valid_markup(const std::string& markup);

}  // namespace dynlab::ethics::detail
