// A small flowing-layout engine on a Cairo PDF surface: blocks (headings, paragraphs, equations,
// matrices, tables, figures, boxes, ruled answer space) are measured with Pango and placed top to
// bottom; a block that does not fit starts a new page (paragraphs and tables break between lines
// and rows). A section heading waits for the block after it and moves to the next page with it.
// A figure that does not fit on the rest of a page (even shrunk a little) floats: the text after
// it moves up and the figure opens the next page. Running header and page number on every page
// but the title page.
#pragma once

#include <cairo-pdf.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include <deque>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dynlab/util/escape.hpp"

namespace dynlab::workbook {

/// One piece of a displayed math row: Pango markup, or a bracketed matrix of markup cells.
/// A figure to place: its natural size in points, whether it is a raster (a 3D render, 1 pixel
/// per point of `width`), and how to draw it into a rectangle (x, y, w, h) of a context; `draw`
/// is empty when the figure could not be made (a marked placeholder is drawn instead).
struct FigureArt {
  double width = 400, height = 300;
  bool raster = false;
  std::function<void(cairo_t*, double x, double y, double w, double h)> draw;
};

struct MathItem {
  std::string text;                           ///< used when rows is empty
  std::vector<std::vector<std::string>> rows; ///< a matrix (drawn with brackets)
  static MathItem t(std::string markup) { return {std::move(markup), {}}; }
  static MathItem m(std::vector<std::vector<std::string>> r) { return {"", std::move(r)}; }
};

class Document {
 public:
  static constexpr double page_w = 595.276, page_h = 841.89;  // A4 in points
  static constexpr double margin_l = 66, margin_r = 66, margin_t = 70, margin_b = 66;

  /// dry: measure only (no images painted, nothing written that matters).
  Document(cairo_surface_t* surface, bool dry, std::string edition_label);
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  cairo_t* cr() { return cr_; }
  cairo_surface_t* surface() { return surface_; }
  bool dry() const { return dry_; }
  int page() const { return page_; }
  double y() const { return y_; }
  double left() const { return margin_l; }
  double right() const { return page_w - margin_r; }
  double width() const { return right() - left(); }
  double bottom() const { return page_h - margin_b; }

  /// Ends the current page (if any) and starts the next; decorations unless `plain`.
  void new_page(bool plain = false);
  void set_header(std::string text) { header_ = std::move(text); }
  /// Starts a new page unless `height` more points fit (after the waiting section heading or
  /// lead-in paragraph, which are placed now, on the next page together with the block if they
  /// do not fit here).
  void ensure(double height);
  /// Places every floating figure still waiting (before a chapter ends).
  void flush_floats();
  void space(double h) { y_ += h; }

  /// A layout of `markup` in `font`, wrapped to `width` (width <= 0: no wrapping).
  PangoLayout* layout(const std::string& markup, const std::string& font, double width,
                      PangoAlignment align = PANGO_ALIGN_LEFT);
  static double height_of(PangoLayout* l);
  static double width_of(PangoLayout* l);
  void show(PangoLayout* l, double x, double y);

  void chapter_heading(const std::string& number, const std::string& title, const std::string& dest);
  void section(const std::string& title, const std::string& dest = "");
  /// A paragraph; one that ends with ':' waits for the block it introduces and goes with it.
  void paragraph(const std::string& markup, const std::string& font = body_font, double indent = 0);
  void bullets(const std::vector<std::string>& items, const std::string& font = body_font);
  /// Aligned multi-line display: each line "lhs\tright" is aligned on the tab (right side starts
  /// at the same x); `number` printed at the right margin of the first line.
  void equations(const std::vector<std::string>& lines, const std::string& number = "");
  /// A display row of text and matrices, vertically centred, horizontally centred on the page.
  void math_row(const std::vector<MathItem>& items, const std::string& number = "");
  /// A table; widths are fractions of the text width. Rows never split; the header repeats.
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::vector<double>& widths, const std::string& caption = "");
  /// A figure `width_fraction` of the text width wide (a raster never below min_dpi, never taller
  /// than max_figure_height), with a caption below; floats to the next page if it does not fit.
  void figure(const FigureArt& art, const std::string& caption, double width_fraction);
  /// A shaded box with a bold title, kept on one page.
  void box(const std::string& title, const std::vector<std::string>& paragraphs, double r, double g,
           double b);
  /// The heights the blocks above will take (for keeping several blocks together).
  double paragraph_height(const std::string& markup, const std::string& font = body_font,
                          double indent = 0);
  double box_height(const std::string& title, const std::vector<std::string>& paragraphs);
  static constexpr double answer_line_step = 19;

  static constexpr double min_dpi = 220;              ///< of a raster figure as printed
  static constexpr double figure_shrink_limit = 0.8;  ///< a figure shrinks this far to fit a page
  double max_figure_height() const { return (bottom() - margin_t) * 0.58; }
  /// Ruled lines for a handwritten answer.
  void answer_lines(int lines);
  void code(const std::string& text);

  static inline const std::string body_font = "DejaVu Serif 10";
  static inline const std::string math_font = "DejaVu Sans 10.5";
  static inline const std::string sans_font = "DejaVu Sans 9.5";
  static inline const std::string mono_font = "DejaVu Sans Mono 8.5";

 private:
  void decorate();
  struct Float {
    const FigureArt* art;
    std::string caption;
    double w, h;
  };
  double figure_block_height(double h, const std::string& caption);
  void place_figure(const Float& f);
  void draw_matrix(const std::vector<std::vector<std::string>>& rows, double x, double ymid,
                   double* w_out, double* h_out, bool draw);

  cairo_surface_t* surface_;
  cairo_t* cr_;
  PangoContext* pango_;
  bool dry_;
  std::string edition_label_, header_;
  int page_ = 0;
  double y_ = 0;
  /// A section heading, or a paragraph that introduces what follows (it ends with ':'), waiting
  /// to be placed together with the next block.
  struct Lead {
    bool heading;
    std::string text, dest_or_font;
    double indent;
  };
  std::vector<Lead> leads_;
  double leads_height();
  void place_leads(double following);
  void draw_heading(const std::string& title, const std::string& dest);
  void draw_paragraph(const std::string& markup, const std::string& font, double indent);
  std::deque<Float> floats_;
};

/// Plain text into the blocks' Pango markup: the support layer's one escape.
using dynlab::escape_markup;

}  // namespace dynlab::workbook
