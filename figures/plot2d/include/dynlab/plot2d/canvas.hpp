// The canvas: one drawing surface whose user space is always points (1/72 in), y down, whatever it
// ends up as: a PNG (rasterised at `dpi`), an SVG, a PDF, or a caller's own cairo_t (the workbook's
// PDF pages). Text goes through Pango with markup and a fixed 72 units-per-inch resolution, so a
// 12 pt string is 12 pt on every surface (pangocairo's default of 96 dpi would make it 16 pt on
// PDF).
//
// Example:
//   Canvas canvas(Format::pdf, {360, 240});
//   canvas.line({20, 200}, {340, 200}, Stroke{okabe_ito::black, 0.8});
//   canvas.draw_text("τ<sub>2</sub> [N·m]", {180, 220}, Anchor::top, TextStyle{9});
//   canvas.save("torque.pdf");                      // atomic: temp file + rename
#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynlab/plot2d/geometry.hpp"
#include "dynlab/plot2d/layout_log.hpp"
#include "dynlab/plot2d/style.hpp"

namespace dynlab::plot2d {

/// Output formats of a canvas that owns its surface.
enum class Format { png, svg, pdf };

/// The format a file name asks for, from its extension (case-insensitive .png, .svg, .pdf).
/// Throws std::invalid_argument naming the path and the accepted extensions otherwise.
/// Example: `Format f = format_from_path("out/tau.svg");  // Format::svg`
Format format_from_path(const std::filesystem::path& path);

/// "PNG", "SVG" or "PDF": `format_name(Format::pdf)`.
const char* format_name(Format format);

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, flushed, then renamed
/// over `path`, so readers never see half a file. Throws std::runtime_error with the path and the
/// system's reason (e.g. "Permission denied", "No such file or directory") when the folder is not
/// writable; the temporary file is removed on failure.
/// Example: `write_file_atomically("report/score.png", png_bytes);`
void write_file_atomically(const std::filesystem::path& path,
                           const std::vector<unsigned char>& bytes);

/// Options of a canvas that owns its surface.
struct CanvasOptions {
  /// Raster resolution of PNG output: pixels = points × dpi / 72 (144 → 2 px per pt). Ignored by
  /// SVG and PDF, which are vector formats measured in points.
  double dpi = 144;
  /// Filled before drawing; std::nullopt leaves the surface transparent.
  std::optional<Color> background = white;
  /// PDF document title (metadata); empty for none.
  std::string title{};
  // PDF creation dates come from SOURCE_DATE_EPOCH when it is set, so that book builds are
  // byte-for-byte reproducible; otherwise Cairo uses the current time.
  // Example: `CanvasOptions{216, std::nullopt, "Figure 3"}` — 216 dpi PNG, transparent.
};

/// Where the anchor point of a text box is: `top_left` puts the box's top-left corner at the given
/// point, `baseline` aligns the first line's baseline, centred horizontally.
enum class Anchor {
  top_left,
  top,
  top_right,
  left,
  center,
  right,
  bottom_left,
  bottom,
  bottom_right,
  baseline_left,
  baseline,
  baseline_right
};

/// The anchor whose box lies on the side of the point that `direction` points to: a label to be
/// placed to the right of a point gets `left`, one above it (direction {0, -1}) gets `bottom`.
/// Directions between the axes pick the corners. Example:
/// `canvas.draw_text(label, tip, anchor_facing({1, -1}), style);  // up and right of tip`
Anchor anchor_facing(Point direction);

/// The point of `box` that `anchor` names (the baseline anchors use `baseline`, the distance from
/// the top to the first baseline). Example: `Point p = anchor_point(area, Anchor::bottom_right);`
Point anchor_point(const Rect& box, Anchor anchor, double baseline = 0);

enum class Weight { normal, bold };
enum class Slant { normal, italic };
/// Horizontal alignment of the lines of a multi-line text inside its box.
enum class Align { left, center, right };

/// How text is set. `size` in points; `family` empty means DejaVu Sans. `rotation` in degrees,
/// counter-clockwise as seen on the page (90 → reads bottom to top, as a y-axis label).
/// Example: `TextStyle{9}`, `TextStyle{12, okabe_ito::blue, Weight::bold}`.
struct TextStyle {
  double size = 9;
  Color color = Color::hex(0x1A1A1A);
  Weight weight = Weight::normal;
  Slant slant = Slant::normal;
  std::string family{};
  double rotation = 0;
  Align align = Align::left;
};

/// Size of a laid-out text in points, unrotated: the logical box (the font's ascent to descent,
/// which is what alignment uses), the distance from its top to the first baseline, and the ink box
/// relative to the logical box's top-left corner.
struct TextExtents {
  double width = 0;
  double height = 0;
  double baseline = 0;
  Rect ink{};
};

/// A drawing surface in points. Move-only. Either owns a PNG/SVG/PDF surface (then `bytes()` or
/// `save()` produces the file) or borrows a caller's cairo_t (`Canvas::wrap`).
class Canvas {
 public:
  /// A new surface of `size_pt` points. PNG surfaces are ceil(size × dpi / 72) pixels and
  /// pre-scaled so drawing is still in points. Throws std::invalid_argument on a non-positive size
  /// or dpi, std::runtime_error if Cairo cannot create the surface.
  /// Example: `Canvas canvas(Format::png, {400, 300}, CanvasOptions{216});  // 1200 × 900 px`
  Canvas(Format format, Size size_pt, const CanvasOptions& options = {});

  /// Borrows `cr` (referenced, not destroyed; its state is left as found after each call). Its
  /// current user space is taken to be points, as on a Cairo PDF surface; on an image surface,
  /// cairo_scale(cr, dpi / 72, dpi / 72) first. `size_pt` is only reported by `size()`.
  /// Example (the workbook): `Canvas page = Canvas::wrap(cr, {595, 842});`
  static Canvas wrap(cairo_t* cr, Size size_pt = {});

  Canvas(Canvas&& other) noexcept;
  Canvas& operator=(Canvas&& other) noexcept;
  Canvas(const Canvas& other) = delete;
  Canvas& operator=(const Canvas& other) = delete;
  ~Canvas();

  /// The Cairo context, for drawing this library does not offer: `cairo_t* cr = canvas.cairo();`
  cairo_t* cairo() const;
  /// Size in points (as given to the constructor or to wrap): `double w = canvas.size().width;`
  Size size() const;
  /// The format of an owned surface; std::nullopt for a wrapped cairo_t.
  /// Example: `if (canvas.format() == Format::png) ...`
  std::optional<Format> format() const;
  /// PNG size in pixels (0 × 0 for other formats): `auto [w, h] = canvas.pixel_size();`
  std::pair<int, int> pixel_size() const;

  /// Lays out Pango `markup` (e.g. "θ̇<sub>2</sub> [rad/s]", "10<sup>−12</sup>") and returns its
  /// size. Throws std::invalid_argument with Pango's message on malformed markup.
  /// Example: `double w = canvas.measure_text("τ₂ [N·m]", TextStyle{9}).width;`
  TextExtents measure_text(std::string_view markup, const TextStyle& style) const;

  /// Draws `markup` with its `anchor` point at `at` and returns the logical box drawn (its
  /// axis-aligned bounding box if rotated). Throws std::invalid_argument on malformed markup.
  /// Example: `canvas.draw_text("<b>Figure 3</b>", {20, 20}, Anchor::top_left, TextStyle{11});`
  Rect draw_text(std::string_view markup, Point at, Anchor anchor, const TextStyle& style);

  /// Draws `markup` beside `at`, pushed `gap` points away in `direction` so that the text box
  /// never covers `at`: for labels at arrow tips, arc midpoints, axis ends. Returns the box.
  /// Example: `canvas.draw_text_outward("F<sub>2</sub>", tip, {0, -1}, 3, TextStyle{9});`
  Rect draw_text_outward(std::string_view markup, Point at, Point direction, double gap,
                         const TextStyle& style);

  /// A straight line. Example: `canvas.line({0, 10}, {50, 10}, Stroke{okabe_ito::blue, 1.5});`
  void line(Point from, Point to, const Stroke& stroke);
  /// A connected line through `points` (nothing for fewer than two).
  /// Example: `canvas.polyline(points, Stroke{series_color(0), 1.5, Dash::dashed});`
  void polyline(const std::vector<Point>& points, const Stroke& stroke);
  /// A filled and/or stroked rectangle; pass std::nullopt to skip either.
  /// Example: `canvas.rectangle(box, white, Stroke{Color::hex(0xBBBBBB), 0.5});`
  void rectangle(const Rect& box, const std::optional<Color>& fill,
                 const std::optional<Stroke>& stroke);
  /// A filled and/or stroked circle of `radius` points.
  /// Example: `canvas.circle({50, 50}, 4, white, Stroke{okabe_ito::black, 1});`
  void circle(Point center, double radius, const std::optional<Color>& fill,
              const std::optional<Stroke>& stroke);
  /// A filled and/or stroked closed polygon. Example: `canvas.polygon({a, b, c}, red, {});`
  void polygon(const std::vector<Point>& points, const std::optional<Color>& fill,
               const std::optional<Stroke>& stroke);

  /// Attaches a layout log (not owned; null detaches): from now on every text box drawn is
  /// recorded in it with the current text role, and log_data records data. Boxes and data are
  /// in the canvas's points at the time of attaching, whatever transform is current when drawn.
  /// Example: `LayoutLog log; canvas.set_layout_log(&log);`
  void set_layout_log(LayoutLog* log);
  /// The attached log, or null: `if (canvas.layout_log()) ...`
  LayoutLog* layout_log() const;
  /// The role the next text boxes are logged with; returns the previous one (restore it after).
  /// Example: `BoxRole was = canvas.set_text_role(BoxRole::cell_value); ...; canvas.set_text_role(was);`
  BoxRole set_text_role(BoxRole role);
  /// Records plotted data (a polyline in current user space, clipped to `clip`) if a log is
  /// attached. Example: `canvas.log_data(points, plot_area, 0.75);`
  void log_data(const std::vector<Point>& points, const Rect& clip, double radius = 0);
  /// Records a box drawn by other means than draw_text (a legend's frame), if a log is attached.
  void log_box(const Rect& box, BoxRole role, std::string_view text = {});

  /// The encoded file of an owned surface (PNG, SVG or PDF bytes). SVG and PDF surfaces are
  /// finished by the first call (their document is complete; drawing afterwards is ignored by
  /// Cairo) and later calls return the same bytes; a PNG may be drawn on further and is encoded
  /// anew at each call. Throws std::logic_error on a wrapped canvas.
  /// Example: `std::vector<unsigned char> png = canvas.bytes();`
  const std::vector<unsigned char>& bytes();

  /// `bytes()` written atomically to `path`, whose extension must name this canvas's format.
  /// Throws std::invalid_argument on an unknown or mismatching extension, std::runtime_error when
  /// the file cannot be written. Example: `canvas.save("/tmp/tau.png");`
  void save(const std::filesystem::path& path);

 private:
  struct Impl;
  explicit Canvas(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_{};
};

/// Applies a Stroke's colour, width and dash to `cr` (for custom Cairo drawing).
/// Example: `apply_stroke(canvas.cairo(), Stroke{okabe_ito::blue, 2}); cairo_stroke(cr);`
void apply_stroke(cairo_t* cr, const Stroke& stroke);
/// Sets `color` as `cr`'s source: `set_color(canvas.cairo(), okabe_ito::orange);`
void set_color(cairo_t* cr, const Color& color);

}  // namespace dynlab::plot2d
