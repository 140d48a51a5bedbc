// The canvas: Cairo surfaces (PNG, SVG, PDF, or a borrowed cairo_t) with points as user units,
// and Pango text at 72 units per inch.
#include "dynlab/plot2d/canvas.hpp"

#include "dynlab/plot2d/pango_context.hpp"
#include "svg_text.hpp"
#include "dynlab/util/files.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <pango/pangocairo.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace dynlab::plot2d {

namespace {

constexpr double pi = 3.14159265358979323846;

cairo_status_t append_to_vector(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::vector<unsigned char>*>(closure);
  out->insert(out->end(), data, data + length);
  return CAIRO_STATUS_SUCCESS;
}

void check_surface(cairo_surface_t* surface, const char* what) {
  cairo_status_t status = cairo_surface_status(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(fmt::format("{}: Cairo: {}", what, cairo_status_to_string(status)));
  }
}

struct LayoutDeleter {
  void operator()(PangoLayout* layout) const { g_object_unref(layout); }
};
using LayoutPtr = std::unique_ptr<PangoLayout, LayoutDeleter>;

// SOURCE_DATE_EPOCH (reproducible builds) as an ISO 8601 date, if set and valid.
std::optional<std::string> source_date() {
  const char* env = std::getenv("SOURCE_DATE_EPOCH");
  if (!env || !*env) return std::nullopt;
  char* end = nullptr;
  long long seconds = std::strtoll(env, &end, 10);
  if (*end != '\0' || seconds < 0) return std::nullopt;
  std::time_t t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  if (!gmtime_r(&t, &utc)) return std::nullopt;
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(buffer);
}

// Fractions of the box (x, y) an anchor names; y < 0 means "the baseline".
std::array<double, 2> anchor_fractions(Anchor anchor) {
  switch (anchor) {
    case Anchor::top_left:
      return {0, 0};
    case Anchor::top:
      return {0.5, 0};
    case Anchor::top_right:
      return {1, 0};
    case Anchor::left:
      return {0, 0.5};
    case Anchor::center:
      return {0.5, 0.5};
    case Anchor::right:
      return {1, 0.5};
    case Anchor::bottom_left:
      return {0, 1};
    case Anchor::bottom:
      return {0.5, 1};
    case Anchor::bottom_right:
      return {1, 1};
    case Anchor::baseline_left:
      return {0, -1};
    case Anchor::baseline:
      return {0.5, -1};
    case Anchor::baseline_right:
      return {1, -1};
  }
  return {0, 0};
}

// Pango 1.50 sizes and shifts <sub> and <sup> (font_scale and baseline_shift attributes) wrongly
// under a scaled CTM, as on our PNG surfaces: the script comes out larger than the text, and not
// lowered. This rewrites them into plain scale and rise attributes, which Pango handles on every
// surface: one scale and one rise per run of text, with nested scripts multiplied and added up.
PangoAttrList* rewrite_scripts(PangoAttrList* attrs, double base_size) {
  constexpr double script_scale = 0.75, sub_shift = -0.2, sup_shift = 0.38;  // of the parent size
  struct Range {
    unsigned start, end;
    double value;
  };
  std::vector<Range> scales, shifts;  // shifts in em of the parent
  std::vector<unsigned> cuts;
  PangoAttrList* out = pango_attr_list_new();
  GSList* list = pango_attr_list_get_attributes(attrs);
  for (GSList* l = list; l; l = l->next) {
    auto* attr = static_cast<PangoAttribute*>(l->data);
    PangoAttrType type = attr->klass->type;
    int ivalue = type == PANGO_ATTR_FONT_SCALE || type == PANGO_ATTR_BASELINE_SHIFT
                     ? reinterpret_cast<PangoAttrInt*>(attr)->value
                     : 0;
    if (type == PANGO_ATTR_FONT_SCALE && ivalue != PANGO_FONT_SCALE_SMALL_CAPS) {
      scales.push_back({attr->start_index, attr->end_index, script_scale});
    } else if (type == PANGO_ATTR_SCALE) {
      scales.push_back(
          {attr->start_index, attr->end_index, reinterpret_cast<PangoAttrFloat*>(attr)->value});
    } else if (type == PANGO_ATTR_BASELINE_SHIFT) {
      double em = ivalue == PANGO_BASELINE_SHIFT_SUBSCRIPT     ? sub_shift
                  : ivalue == PANGO_BASELINE_SHIFT_SUPERSCRIPT ? sup_shift
                                                               : ivalue / (base_size * PANGO_SCALE);
      shifts.push_back({attr->start_index, attr->end_index, em});
    } else {
      pango_attr_list_insert(out, attr);  // takes ownership
      continue;
    }
    cuts.push_back(attr->start_index);
    cuts.push_back(attr->end_index);
    pango_attribute_destroy(attr);
  }
  g_slist_free(list);
  pango_attr_list_unref(attrs);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  auto covers = [](const Range& r, unsigned a, unsigned b) { return r.start <= a && b <= r.end; };
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    unsigned a = cuts[i], b = cuts[i + 1];
    double scale = 1, rise = 0;
    for (const Range& r : scales) {
      if (covers(r, a, b)) scale *= r.value;
    }
    for (const Range& sh : shifts) {
      if (!covers(sh, a, b)) continue;
      double parent = 1;  // the size of the text the script belongs to
      for (const Range& r : scales) {
        if (r.start <= sh.start && sh.end <= r.end && (r.end - r.start) > (sh.end - sh.start)) {
          parent *= r.value;
        }
      }
      rise += sh.value * parent * base_size;
    }
    if (scale != 1) {
      PangoAttribute* attr = pango_attr_scale_new(scale);
      attr->start_index = a;
      attr->end_index = b;
      pango_attr_list_insert(out, attr);
    }
    if (rise != 0) {
      PangoAttribute* attr = pango_attr_rise_new(static_cast<int>(std::lround(rise * PANGO_SCALE)));
      attr->start_index = a;
      attr->end_index = b;
      pango_attr_list_insert(out, attr);
    }
  }
  return out;
}

}  // namespace

Format format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return Format::png;
  if (ext == ".svg") return Format::svg;
  if (ext == ".pdf") return Format::pdf;
  if (ext.empty()) {
    throw std::invalid_argument(fmt::format(
        "'{}' has no file extension to choose a format by; use .png, .svg or .pdf", path.string()));
  }
  throw std::invalid_argument(
      fmt::format("unknown figure format '{}' in '{}'; use .png, .svg or .pdf",
                  path.extension().string(), path.string()));
}

const char* format_name(Format format) {
  switch (format) {
    case Format::png:
      return "PNG";
    case Format::svg:
      return "SVG";
    case Format::pdf:
      return "PDF";
  }
  return "?";
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::vector<unsigned char>& bytes) {
  // The support layer's one atomic write (no device, FIFO, link or read-only file replaced).
  dynlab::write_file_atomically(path.string(),
                                std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Anchor anchor_facing(Point direction) {
  if (direction.x == 0 && direction.y == 0) return Anchor::center;
  double angle = std::atan2(direction.y, direction.x);  // canvas: y down, so positive is "down"
  int sector = static_cast<int>(std::lround(angle / (pi / 4)));
  switch ((sector % 8 + 8) % 8) {
    case 0:
      return Anchor::left;
    case 1:
      return Anchor::top_left;
    case 2:
      return Anchor::top;
    case 3:
      return Anchor::top_right;
    case 4:
      return Anchor::right;
    case 5:
      return Anchor::bottom_right;
    case 6:
      return Anchor::bottom;
    default:
      return Anchor::bottom_left;
  }
}

Point anchor_point(const Rect& box, Anchor anchor, double baseline) {
  auto [fx, fy] = anchor_fractions(anchor);
  double y = fy < 0 ? box.y + baseline : box.y + fy * box.height;
  return {box.x + fx * box.width, y};
}

void set_color(cairo_t* cr, const Color& color) {
  cairo_set_source_rgba(cr, color.r, color.g, color.b, color.a);
}

void apply_stroke(cairo_t* cr, const Stroke& stroke) {
  set_color(cr, stroke.color);
  double w = stroke.width;
  cairo_set_line_width(cr, w);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  switch (stroke.dash) {
    case Dash::solid:
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      cairo_set_dash(cr, nullptr, 0, 0);
      break;
    case Dash::dashed: {
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      double d[] = {std::max(3.0, 3.5 * w), std::max(2.0, 2.2 * w)};
      cairo_set_dash(cr, d, 2, 0);
      break;
    }
    case Dash::dotted: {
      // Round caps turn zero-length dashes into dots.
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      double d[] = {0, std::max(1.5, 2.0 * w)};
      cairo_set_dash(cr, d, 2, 0);
      break;
    }
    case Dash::dash_dot: {
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      double gap = std::max(2.0, 2.2 * w);
      double d[] = {std::max(2.0, 3.0 * w), gap + w, 0, gap + w};
      cairo_set_dash(cr, d, 4, 0);
      break;
    }
  }
}

struct Canvas::Impl {
  std::optional<Format> format;
  Size size;
  CanvasOptions options;
  cairo_surface_t* surface = nullptr;  // owned surface; null when wrapping
  cairo_t* cr = nullptr;               // referenced
  PangoContextPtr pango;
  std::vector<unsigned char> stream;  // SVG / PDF output as Cairo writes it
  std::vector<unsigned char> encoded;
  bool finished = false;
  int pixel_width = 0;
  int pixel_height = 0;
  LayoutLog* log = nullptr;
  std::vector<detail::SvgTextLine> svg_lines;  // an SVG's text, written as <text> when finished
  BoxRole role = BoxRole::label;
  cairo_matrix_t log_base{};  // user space of the log: device = log_base · log point

  /// A user-space rectangle as the axis-aligned box of its corners in the log's points.
  Rect to_log(const Rect& r) const {
    double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
    for (Point c : {Point{r.x, r.y}, Point{r.right(), r.y}, Point{r.x, r.bottom()},
                    Point{r.right(), r.bottom()}}) {
      const Point p = to_log(c);
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
    return {min_x, min_y, max_x - min_x, max_y - min_y};
  }
  Point to_log(Point p) const {
    double x = p.x, y = p.y;
    cairo_user_to_device(cr, &x, &y);
    cairo_matrix_t inverse = log_base;
    if (cairo_matrix_invert(&inverse) == CAIRO_STATUS_SUCCESS) cairo_matrix_transform_point(&inverse, &x, &y);
    return {x, y};
  }
  double scale_to_log(double d) const {
    const Point a = to_log(Point{0, 0}), b = to_log(Point{d, 0});
    return std::hypot(b.x - a.x, b.y - a.y);
  }

  Impl() = default;
  Impl(const Impl& other) = delete;
  Impl& operator=(const Impl& other) = delete;
  ~Impl() {
    pango.reset();  // before its cairo_t
    if (cr) cairo_destroy(cr);
    if (surface) {
      if (!finished) cairo_surface_finish(surface);
      cairo_surface_destroy(surface);
    }
  }

  void make_pango() { pango = make_pango_context(cr); }  // the presentation layer's one setup

  /// The lines of `layout`, drawn with its origin at the current user origin, as SVG text.
  void record_svg_text(std::string_view markup, const TextStyle& style, PangoLayout* layout) {
    cairo_matrix_t m;
    cairo_get_matrix(cr, &m);
    std::vector<std::string_view> parts;
    for (std::size_t start = 0;;) {
      const std::size_t nl = markup.find('\n', start);
      parts.push_back(markup.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
      if (nl == std::string_view::npos) break;
      start = nl + 1;
    }
    PangoLayoutIter* it = pango_layout_get_iter(layout);
    std::size_t k = 0;
    do {
      PangoRectangle line;
      pango_layout_iter_get_line_extents(it, nullptr, &line);
      detail::SvgTextLine l;
      l.markup = std::string(parts[k]);
      l.family = style.family.empty() ? "DejaVu Sans" : style.family;
      l.size = style.size;
      l.bold = style.weight == Weight::bold;
      l.italic = style.slant == Slant::italic;
      l.r = style.color.r;
      l.g = style.color.g;
      l.b = style.color.b;
      l.a = style.color.a;
      const double mm[6] = {m.xx, m.yx, m.xy, m.yy, m.x0, m.y0};
      std::copy(mm, mm + 6, l.matrix);
      l.x = line.x / double(PANGO_SCALE);
      l.baseline = pango_layout_iter_get_baseline(it) / double(PANGO_SCALE);
      svg_lines.push_back(std::move(l));
      ++k;
    } while (k < parts.size() && pango_layout_iter_next_line(it));
    pango_layout_iter_free(it);
  }

  LayoutPtr layout(std::string_view markup, const TextStyle& style) const {
    GError* error = nullptr;
    PangoAttrList* attrs = nullptr;
    char* text = nullptr;
    if (!pango_parse_markup(markup.data(), static_cast<int>(markup.size()), 0, &attrs, &text,
                            nullptr, &error)) {
      std::string why = error ? error->message : "unknown error";
      if (error) g_error_free(error);
      throw std::invalid_argument(
          fmt::format("invalid Pango markup \"{}\": {}", std::string(markup), why));
    }
    attrs = rewrite_scripts(attrs, style.size);
    pango_cairo_update_context(cr, pango.get());
    LayoutPtr layout(pango_layout_new(pango.get()));
    pango_layout_set_text(layout.get(), text, -1);
    pango_layout_set_attributes(layout.get(), attrs);
    pango_attr_list_unref(attrs);
    g_free(text);
    PangoFontDescription* font = pango_font_description_new();
    pango_font_description_set_family(font,
                                      style.family.empty() ? "DejaVu Sans" : style.family.c_str());
    pango_font_description_set_size(font, static_cast<int>(std::lround(style.size * PANGO_SCALE)));
    pango_font_description_set_weight(
        font, style.weight == Weight::bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_font_description_set_style(
        font, style.slant == Slant::italic ? PANGO_STYLE_ITALIC : PANGO_STYLE_NORMAL);
    pango_layout_set_font_description(layout.get(), font);
    pango_font_description_free(font);
    pango_layout_set_alignment(layout.get(), style.align == Align::center  ? PANGO_ALIGN_CENTER
                                             : style.align == Align::right ? PANGO_ALIGN_RIGHT
                                                                           : PANGO_ALIGN_LEFT);
    return layout;
  }
};

Canvas::Canvas(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Canvas::Canvas(Format format, Size size_pt, const CanvasOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!(size_pt.width > 0) || !(size_pt.height > 0) || !std::isfinite(size_pt.width) ||
      !std::isfinite(size_pt.height)) {
    throw std::invalid_argument(fmt::format("a canvas needs a positive size, not {} × {} pt",
                                            size_pt.width, size_pt.height));
  }
  Impl& m = *impl_;
  m.format = format;
  m.size = size_pt;
  m.options = options;
  switch (format) {
    case Format::png: {
      if (!(options.dpi > 0) || !std::isfinite(options.dpi)) {
        throw std::invalid_argument(
            fmt::format("a PNG canvas needs a positive dpi, not {}", options.dpi));
      }
      double s = options.dpi / 72.0;
      m.pixel_width = static_cast<int>(std::ceil(size_pt.width * s - 1e-6));
      m.pixel_height = static_cast<int>(std::ceil(size_pt.height * s - 1e-6));
      m.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, m.pixel_width, m.pixel_height);
      check_surface(m.surface, "cannot create a PNG canvas");
      m.cr = cairo_create(m.surface);
      cairo_scale(m.cr, s, s);
      break;
    }
    case Format::svg:
      m.surface = cairo_svg_surface_create_for_stream(append_to_vector, &m.stream, size_pt.width,
                                                      size_pt.height);
      check_surface(m.surface, "cannot create an SVG canvas");
      cairo_svg_surface_set_document_unit(m.surface, CAIRO_SVG_UNIT_PT);
      m.cr = cairo_create(m.surface);
      break;
    case Format::pdf:
      m.surface = cairo_pdf_surface_create_for_stream(append_to_vector, &m.stream, size_pt.width,
                                                      size_pt.height);
      check_surface(m.surface, "cannot create a PDF canvas");
      cairo_pdf_surface_set_metadata(m.surface, CAIRO_PDF_METADATA_CREATOR, "dynlab plot2d");
      if (std::optional<std::string> date = source_date()) {
        cairo_pdf_surface_set_metadata(m.surface, CAIRO_PDF_METADATA_CREATE_DATE, date->c_str());
        cairo_pdf_surface_set_metadata(m.surface, CAIRO_PDF_METADATA_MOD_DATE, date->c_str());
      }
      if (!options.title.empty()) {
        cairo_pdf_surface_set_metadata(m.surface, CAIRO_PDF_METADATA_TITLE, options.title.c_str());
      }
      m.cr = cairo_create(m.surface);
      break;
  }
  if (options.background) {
    set_color(m.cr, *options.background);
    cairo_paint(m.cr);
  }
  m.make_pango();
}

Canvas Canvas::wrap(cairo_t* cr, Size size_pt) {
  if (!cr) throw std::invalid_argument("Canvas::wrap: the cairo_t is null");
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    throw std::invalid_argument(fmt::format("Canvas::wrap: the cairo_t is in an error state: {}",
                                            cairo_status_to_string(cairo_status(cr))));
  }
  auto impl = std::make_unique<Impl>();
  impl->cr = cairo_reference(cr);
  impl->size = size_pt;
  impl->make_pango();
  return Canvas(std::move(impl));
}

Canvas::Canvas(Canvas&& other) noexcept = default;
Canvas& Canvas::operator=(Canvas&& other) noexcept = default;
Canvas::~Canvas() = default;

cairo_t* Canvas::cairo() const {
  return impl_->cr;
}
Size Canvas::size() const {
  return impl_->size;
}
std::optional<Format> Canvas::format() const {
  return impl_->format;
}
std::pair<int, int> Canvas::pixel_size() const {
  return {impl_->pixel_width, impl_->pixel_height};
}

TextExtents Canvas::measure_text(std::string_view markup, const TextStyle& style) const {
  LayoutPtr layout = impl_->layout(markup, style);
  PangoRectangle ink, logical;
  pango_layout_get_extents(layout.get(), &ink, &logical);
  TextExtents e;
  e.width = logical.width / double(PANGO_SCALE);
  e.height = logical.height / double(PANGO_SCALE);
  e.baseline = (pango_layout_get_baseline(layout.get()) - logical.y) / double(PANGO_SCALE);
  e.ink = {(ink.x - logical.x) / double(PANGO_SCALE), (ink.y - logical.y) / double(PANGO_SCALE),
           ink.width / double(PANGO_SCALE), ink.height / double(PANGO_SCALE)};
  return e;
}

Rect Canvas::draw_text(std::string_view markup, Point at, Anchor anchor, const TextStyle& style) {
  cairo_t* cr = impl_->cr;
  LayoutPtr layout = impl_->layout(markup, style);
  PangoRectangle logical;
  pango_layout_get_extents(layout.get(), nullptr, &logical);
  double lx = logical.x / double(PANGO_SCALE), ly = logical.y / double(PANGO_SCALE);
  double w = logical.width / double(PANGO_SCALE), h = logical.height / double(PANGO_SCALE);
  double baseline = pango_layout_get_baseline(layout.get()) / double(PANGO_SCALE) - ly;
  Point a = anchor_point(Rect{0, 0, w, h}, anchor, baseline);  // relative to the box's corner

  double angle = -style.rotation * pi / 180;  // counter-clockwise on the page
  cairo_save(cr);
  cairo_translate(cr, at.x, at.y);
  cairo_rotate(cr, angle);
  cairo_translate(cr, -a.x - lx, -a.y - ly);
  set_color(cr, style.color);
  pango_cairo_update_layout(cr, layout.get());
  if (impl_->format == Format::svg)
    impl_->record_svg_text(markup, style, layout.get());
  else {
    cairo_move_to(cr, 0, 0);
    pango_cairo_show_layout(cr, layout.get());
  }
  cairo_restore(cr);

  // Bounding box of the rotated logical box in the caller's coordinates.
  double c = std::cos(angle), s = std::sin(angle);
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (Point corner : {Point{0, 0}, Point{w, 0}, Point{0, h}, Point{w, h}}) {
    double dx = corner.x - a.x, dy = corner.y - a.y;
    double x = at.x + c * dx - s * dy, y = at.y + s * dx + c * dy;
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  const Rect box{min_x, min_y, max_x - min_x, max_y - min_y};
  if (impl_->log)
    impl_->log->boxes.push_back(
        {impl_->to_log(box), impl_->role, std::string(markup), impl_->scale_to_log(style.size)});
  return box;
}

void Canvas::set_layout_log(LayoutLog* log) {
  impl_->log = log;
  cairo_get_matrix(impl_->cr, &impl_->log_base);
}
LayoutLog* Canvas::layout_log() const { return impl_->log; }
BoxRole Canvas::set_text_role(BoxRole role) { return std::exchange(impl_->role, role); }

void Canvas::log_data(const std::vector<Point>& points, const Rect& clip, double radius) {
  if (!impl_->log) return;
  LoggedData d;
  for (const Point& p : points)
    d.points.push_back(std::isfinite(p.x) && std::isfinite(p.y) ? impl_->to_log(p) : p);
  d.clip = impl_->to_log(clip);
  d.radius = impl_->scale_to_log(radius);
  impl_->log->data.push_back(std::move(d));
}

void Canvas::log_box(const Rect& box, BoxRole role, std::string_view text) {
  if (impl_->log) impl_->log->boxes.push_back({impl_->to_log(box), role, std::string(text), 0});
}

Rect Canvas::draw_text_outward(std::string_view markup, Point at, Point direction, double gap,
                               const TextStyle& style) {
  TextExtents e = measure_text(markup, style);
  double angle = style.rotation * pi / 180;
  double c = std::abs(std::cos(angle)), s = std::abs(std::sin(angle));
  double w = c * e.width + s * e.height, h = s * e.width + c * e.height;  // rotated bounding box
  double len = std::hypot(direction.x, direction.y);
  Point d = len > 0 ? Point{direction.x / len, direction.y / len} : Point{0, 0};
  // The support distance of the box along d: its centre that far out keeps `at` uncovered.
  double reach = gap + std::abs(d.x) * w / 2 + std::abs(d.y) * h / 2;
  return draw_text(markup, at + reach * d, Anchor::center, style);
}

void Canvas::line(Point from, Point to, const Stroke& stroke) {
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, from.x, from.y);
  cairo_line_to(cr, to.x, to.y);
  apply_stroke(cr, stroke);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Canvas::polyline(const std::vector<Point>& points, const Stroke& stroke) {
  if (points.size() < 2) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  apply_stroke(cr, stroke);
  cairo_stroke(cr);
  cairo_restore(cr);
}

namespace {
void fill_and_stroke(cairo_t* cr, const std::optional<Color>& fill,
                     const std::optional<Stroke>& stroke) {
  if (fill) {
    set_color(cr, *fill);
    if (stroke) {
      cairo_fill_preserve(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (stroke) {
    apply_stroke(cr, *stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}
}  // namespace

void Canvas::rectangle(const Rect& box, const std::optional<Color>& fill,
                       const std::optional<Stroke>& stroke) {
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_rectangle(cr, box.x, box.y, box.width, box.height);
  fill_and_stroke(cr, fill, stroke);
  cairo_restore(cr);
}

void Canvas::circle(Point center, double radius, const std::optional<Color>& fill,
                    const std::optional<Stroke>& stroke) {
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_arc(cr, center.x, center.y, radius, 0, 2 * pi);
  cairo_close_path(cr);
  fill_and_stroke(cr, fill, stroke);
  cairo_restore(cr);
}

void Canvas::polygon(const std::vector<Point>& points, const std::optional<Color>& fill,
                     const std::optional<Stroke>& stroke) {
  if (points.size() < 2) return;
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  cairo_close_path(cr);
  fill_and_stroke(cr, fill, stroke);
  cairo_restore(cr);
}

const std::vector<unsigned char>& Canvas::bytes() {
  Impl& m = *impl_;
  if (!m.format) {
    throw std::logic_error("Canvas::bytes: a wrapped cairo_t has no file of its own to encode");
  }
  if (*m.format == Format::png) {
    cairo_surface_flush(m.surface);
    m.encoded.clear();
    cairo_status_t status =
        cairo_surface_write_to_png_stream(m.surface, append_to_vector, &m.encoded);
    if (status != CAIRO_STATUS_SUCCESS) {
      throw std::runtime_error(
          fmt::format("cannot encode the PNG: Cairo: {}", cairo_status_to_string(status)));
    }
    return m.encoded;
  }
  if (!m.finished) {
    cairo_surface_finish(m.surface);
    m.finished = true;
    check_surface(m.surface, fmt::format("cannot finish the {}", format_name(*m.format)).c_str());
    if (*m.format == Format::svg && !m.svg_lines.empty()) {
      const std::string svg = detail::with_svg_text(
          std::string_view(reinterpret_cast<const char*>(m.stream.data()), m.stream.size()), m.svg_lines);
      m.encoded.assign(svg.begin(), svg.end());
    } else {
      m.encoded = std::move(m.stream);
    }
  }
  return m.encoded;
}

void Canvas::save(const std::filesystem::path& path) {
  if (!impl_->format) {
    throw std::logic_error("Canvas::save: a wrapped cairo_t has no file of its own to save");
  }
  Format wanted = format_from_path(path);
  if (wanted != *impl_->format) {
    throw std::invalid_argument(
        fmt::format("cannot save a {} canvas as '{}' (that extension asks "
                    "for {})",
                    format_name(*impl_->format), path.string(), format_name(wanted)));
  }
  write_file_atomically(path, bytes());
}

}  // namespace dynlab::plot2d
