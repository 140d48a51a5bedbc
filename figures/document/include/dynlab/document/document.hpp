// The presentation layer's one flowing A4 document engine (the workbook and the ethics PDF).
// Blocks (headings, paragraphs, equations, matrices, tables, figures, boxes, ruled answer space,
// code) are measured with Pango and placed top to bottom on a Cairo PDF surface; a block that does
// not fit starts a new page (paragraphs and tables break between lines and rows). A section
// heading, or a paragraph that ends with ':', waits for the block after it and moves to the next
// page with it. A figure that does not fit on the rest of a page (even shrunk a little) floats:
// the text after it moves up and the figure opens the next page. Every page but a plain one
// carries the running header (if any) and the footer. Text is laid out by plot2d's one Pango
// setup (72 units per inch: 10 pt is 10 pt on the page).
//
// Example:
//   document::PdfOutput out = document::PdfOutput::memory({"Notes"});
//   {
//     document::Document d(out.surface(), {});
//     d.new_page();
//     d.section("Theory");
//     d.paragraph("The torque is <i>τ</i> = J<sup>T</sup> F:");
//     d.equations({"τ\t = J<sup>T</sup> F"}, "6.1");
//   }
//   const std::string pdf = out.finish();
#pragma once

#include <cairo.h>
#include <pango/pangocairo.h>

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynlab/plot2d/pango_context.hpp"

namespace dynlab::document {

/// Releases a Pango layout (g_object_unref).
struct LayoutDeleter {
  void operator()(PangoLayout* layout) const { g_object_unref(layout); }
};
using LayoutPtr = std::unique_ptr<PangoLayout, LayoutDeleter>;

struct Rgb {
  double r = 0, g = 0, b = 0;
};

/// How a paragraph is set.
struct TextStyle {
  std::string font = "DejaVu Serif 10";  ///< a Pango font description ("DejaVu Sans Bold 9.8")
  Rgb colour{};
  double leading = 2;          ///< points between two lines
  double space_after = 7;      ///< points after the last line
  double indent = 0;           ///< from the text column's left edge
  double width = 0;            ///< the line width; 0: the text column less the indent
  int keep_lines = 2;          ///< lines that stay together at a page's foot
  bool colon_leads_in = true;  ///< a paragraph ending with ':' waits for the block it introduces
};

/// The page frame: margins, the running header's right part, the footer.
struct PageStyle {
  double margin_left = 66, margin_right = 66, margin_top = 70, margin_bottom = 66;
  /// Right part of the running header (its left part is set_header's); no header when both are
  /// empty.
  std::string header_right;
  /// Empty: the page number centred below the text. Otherwise "<footer>  ·  page N", small, at
  /// the right.
  std::string footer;
};

/// A figure to place: its natural size in points, whether it is a raster (a 3D render, 1 pixel
/// per point of `width`), and how to draw it into a rectangle (x, y, w, h) of a context; `draw`
/// is empty when the figure could not be made (a marked placeholder is drawn instead).
struct FigureArt {
  double width = 400, height = 300;
  bool raster = false;
  /// The narrowest it may be printed (points) with its text still legible; 0: no limit. A figure
  /// is widened to it (up to the text width) and never shrunk below it to fit a page.
  double min_width = 0;
  /// Draws into (x, y, w, h); returns the smallest size (points, as printed) of the text it drew,
  /// 0 if it drew none.
  std::function<double(cairo_t* cr, double x, double y, double w, double h)> draw;
};

/// One piece of a displayed math row: Pango markup, or a bracketed matrix of markup cells.
struct MathItem {
  std::string text;                            ///< used when rows is empty
  std::vector<std::vector<std::string>> rows;  ///< a matrix (drawn with brackets)
  static MathItem t(std::string markup) { return {std::move(markup), {}}; }
  static MathItem m(std::vector<std::vector<std::string>> r) { return {"", std::move(r)}; }
};

class Document {
 public:
  static constexpr double page_w = 595.276, page_h = 841.89;  // A4 in points

  /// Draws on `surface` (a PdfOutput's). dry: measure only (no figures painted, no links, tags
  /// or outline entries). No page is open until new_page().
  Document(cairo_surface_t* surface, PageStyle style, bool dry = false);
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  cairo_t* cr() { return cr_; }
  bool dry() const { return dry_; }
  int page() const { return page_; }
  double y() const { return y_; }
  double left() const { return style_.margin_left; }
  double right() const { return page_w - style_.margin_right; }
  double width() const { return right() - left(); }
  double top() const { return style_.margin_top; }
  double bottom() const { return page_h - style_.margin_bottom; }

  // --- pages and the flow ---
  /// Ends the current page (if any) and starts the next; decorations unless `plain`.
  void new_page(bool plain = false);
  void set_header(std::string text) { header_ = std::move(text); }
  /// Starts a new page unless `height` more points fit (after the waiting section heading or
  /// lead-in paragraph, which are placed now, on the next page together with the block if they
  /// do not fit here).
  void ensure(double height);
  /// Moves down `height` points; starts a new page instead when they do not fit.
  void skip(double height);
  /// Places something `height` points tall at the cursor: draw(cr, x, y) draws it there.
  void block(double height, const std::function<void(cairo_t* cr, double x, double y)>& draw);
  /// Places every floating figure still waiting (before a chapter ends).
  void flush_floats();

  // --- text ---
  /// A layout of `markup` (plain text when it is not valid markup) in `font`, wrapped to `width`
  /// (width <= 0: no wrapping).
  LayoutPtr layout(const std::string& markup, const std::string& font, double width,
                   PangoAlignment align = PANGO_ALIGN_LEFT);
  static double height_of(PangoLayout* l);
  static double width_of(PangoLayout* l);
  /// The smallest font size (points) of any text drawn so far by show() or inside a placed
  /// figure (as printed); 0 before any.
  double smallest_text() const { return smallest_text_; }
  /// The smallest font size (points, as printed) of the text inside the raster (3D) figures
  /// placed so far; 0 before any.
  double smallest_raster_text() const { return smallest_raster_text_; }
  /// Draws a layout with its top-left corner at (x, y) in the current source colour, and its
  /// combining accents as ink (accents.hpp).
  void show(PangoLayout* l, double x, double y);
  /// Draws `markup` in `style` with its top-left corner at (x, y), `width` wide; the cursor and
  /// the pages do not move.
  void place(const std::string& markup, const TextStyle& style, double x, double y, double width);
  /// The height of `markup`'s lines in `style`, without the space after.
  double measure(const std::string& markup, const TextStyle& style);

  // --- blocks ---
  /// Headings' titles are in the plain maths notation (plain_math.hpp): "at q_n" prints qₙ. A
  /// heading first places the figures still floating: they stay in the section that refers to them.
  void chapter_heading(const std::string& number, const std::string& title,
                       const std::string& dest);
  void section(const std::string& title, const std::string& dest = "");
  /// A paragraph; with `colon_leads_in`, one that ends with ':' waits for the block it introduces
  /// and goes with it. Returns the top of its first line (on the page it starts on).
  double paragraph(const std::string& markup, const TextStyle& style);
  void paragraph(const std::string& markup, const std::string& font = body_font, double indent = 0);
  /// The height paragraph() takes, the space after included.
  double paragraph_height(const std::string& markup, const TextStyle& style);
  double paragraph_height(const std::string& markup, const std::string& font = body_font,
                          double indent = 0);
  void bullets(const std::vector<std::string>& items, const std::string& font = body_font);
  /// Aligned multi-line display: each line "lhs\tright" is aligned on the tab (right side starts
  /// at the same x); `number` printed at the right margin of the first line. Both sides are set
  /// by the maths path (math.hpp: italic STIX, stacked pre-scripts, fractions, drawn accents).
  void equations(const std::vector<std::string>& lines, const std::string& number = "");
  /// A display row of maths and matrices, centred on the maths axis, horizontally centred on the
  /// page; a matrix column of numbers aligns on the decimal point.
  void math_row(const std::vector<MathItem>& items, const std::string& number = "");
  /// A table; widths are fractions of the text width. Rows never split; the header repeats.
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::vector<double>& widths,
             const std::string& caption = "");
  /// A figure `width_fraction` of the text width wide (a raster never below min_dpi, never taller
  /// than max_figure_height, never narrower than its min_width), with a caption below; floats to
  /// the next page if it does not fit.
  void figure(const FigureArt& art, const std::string& caption, double width_fraction);
  /// A shaded box with a bold title, kept on one page.
  void box(const std::string& title, const std::vector<std::string>& paragraphs, Rgb fill);
  double box_height(const std::string& title, const std::vector<std::string>& paragraphs);
  /// Ruled lines for a handwritten answer.
  void answer_lines(int lines);
  void code(const std::string& text);

  // --- links and bookmarks (nothing when dry) ---
  /// The drawing between begin_link and end_link is a link to the destination `dest`.
  void begin_link(const std::string& dest);
  void end_link();
  /// A bookmark to `dest` below `parent` (0: the top level); returns its id (0 when dry). The
  /// title is in the plain maths notation, written as plain text ("q_n" as "qₙ").
  int outline(int parent, const std::string& title, const std::string& dest, bool open = false);

  static constexpr double answer_line_step = 19;
  static constexpr double min_dpi = 220;              ///< of a raster figure as printed
  static constexpr double figure_shrink_limit = 0.8;  ///< a figure shrinks this far to fit a page
  double max_figure_height() const { return (bottom() - top()) * 0.58; }

  static inline const std::string body_font = "DejaVu Serif 10";
  static inline const std::string sans_font = "DejaVu Sans 9.5";
  static inline const std::string mono_font = "DejaVu Sans Mono 8.5";

 private:
  void decorate();
  /// Keeps smallest_text() up to date with the text of `l`.
  void note_sizes(PangoLayout* l);
  /// Keeps smallest_text() (and smallest_raster_text() if `raster`) up to date with `size`.
  void note_size(double size, bool raster = false);
  void running_header();
  void footer();
  struct Float {
    const FigureArt* art;
    std::string caption;
    double w, h;
  };
  double figure_block_height(double h, const std::string& caption);
  void place_figure(const Float& f);
  void draw_matrix(const std::vector<std::vector<std::string>>& rows, double x, double ymid,
                   double* w_out, double* h_out, bool draw);
  LayoutPtr text_layout(const std::string& markup, const TextStyle& style);
  /// A section heading, or a paragraph that introduces what follows, waiting to be placed
  /// together with the next block.
  struct Lead {
    bool heading;
    std::string text, dest;
    TextStyle style;
  };
  double leads_height();
  void place_leads(double following);
  void draw_heading(const std::string& title, const std::string& dest);
  double draw_paragraph(const std::string& markup, const TextStyle& style);
  /// The body text style in `font` at `indent` (the defaults of TextStyle otherwise).
  TextStyle body_style(const std::string& font, double indent) const;

  cairo_surface_t* surface_;
  cairo_t* cr_;
  plot2d::PangoContextPtr pango_;
  PageStyle style_;
  bool dry_;
  std::string header_;
  int page_ = 0;
  double y_ = 0;
  double smallest_text_ = 0;
  double smallest_raster_text_ = 0;
  std::vector<Lead> leads_;
  std::deque<Float> floats_;
};

}  // namespace dynlab::document
