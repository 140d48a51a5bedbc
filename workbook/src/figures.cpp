// The workbook's figures: each built once (data from lib, 3D views rendered) and drawn into the
// pages, 2D figures as vectors.
#include "dynlab/figures/figures.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "dynlab/document/document.hpp"
#include "dynlab/plot2d/canvas.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/plot2d/layout_log.hpp"
#include "dynlab/plot2d/type_scale.hpp"
#include "dynlab/workbook/workbook.hpp"

namespace dynlab::workbook {

using document::FigureArt;

namespace {

/// Legible text as printed: the figures' type scale gives 2D text at least plot2d::min_text_pt,
/// and 3D captions at least plot2d::min_render_text_pt at their print width
/// (figures::render_print_width_pt).
constexpr double plot_text_floor_pt = plot2d::min_text_pt;
constexpr double render_text_floor_pt = plot2d::min_render_text_pt;
/// A figure printed narrower than it was designed is laid out in a rectangle up to 1/0.8 of the
/// printed one and scaled down into it: its type shrinks by at most 20 %.
constexpr double shrink_limit = 0.8;

/// Draws `figure` into `area` of `cr`, scaled by `s` (laid out in area / s), and returns the
/// smallest size of the text it drew, in the points `cr` had before (as printed on a page).
/// With `problems`, adds what plot2d::layout_problems finds in the layout as printed, each
/// prefixed with `name`.
double draw_logged(cairo_t* cr, const plot2d::Rect& area, double s, const plot2d::Figure& figure,
                   std::vector<std::string>* problems = nullptr, const std::string& name = "") {
  plot2d::LayoutLog log;
  plot2d::Canvas canvas = plot2d::Canvas::wrap(cr, {area.width, area.height});
  canvas.set_layout_log(&log);  // the log's points are the page's: its sizes are as printed
  cairo_save(cr);
  cairo_translate(cr, area.x, area.y);
  cairo_scale(cr, s, s);
  figure.draw(canvas, plot2d::Rect{0, 0, area.width / s, area.height / s});
  cairo_restore(cr);
  double smallest = 0;
  for (const plot2d::LoggedBox& b : log.boxes)
    if (b.size > 0 && (smallest == 0 || b.size < smallest)) smallest = b.size;
  if (problems)
    for (const std::string& p : plot2d::layout_problems(log, area)) problems->push_back(name + ": " + p);
  return smallest;
}

/// The smallest text size of `figure` drawn at its natural `size` (its own points), measured on
/// a recording surface (nothing is rasterised).
double natural_smallest_text(const plot2d::Figure& figure, const plot2d::Size& size) {
  cairo_surface_t* surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr);
  cairo_t* cr = cairo_create(surface);
  const double smallest = draw_logged(cr, {0, 0, size.width, size.height}, 1, figure);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return smallest;
}

/// The 3D render scale that gives `spec` the pixels for its print width at the document's
/// resolution (never below Figures::print_scale_3d).
double render_scale(const figures::FigureSpec& spec) {
  const double pixels = figures::render_print_width_pt * document::Document::min_dpi / 72;
  return std::max(Figures::print_scale_3d, pixels / spec.size.width);
}

}  // namespace

struct Figures::Impl {
  std::unique_ptr<figures::Context> ctx;
  std::map<std::string, FigureArt> arts;
  int built = 0;
  std::vector<std::string> problems;  ///< of the figures drawn since take_layout_problems
};

Figures::Figures() : impl_(std::make_unique<Impl>()) {}

Figures::~Figures() = default;

int Figures::built() const {
  return impl_->built;
}

const FigureArt& Figures::art(const std::string& name) {
  auto found = impl_->arts.find(name);
  if (found != impl_->arts.end()) return found->second;
  FigureArt art;
  try {
    const figures::FigureSpec& spec = figures::find(name);
    if (!impl_->ctx) impl_->ctx = std::make_unique<figures::Context>(print_scale_3d);
    const bool render = spec.kind == figures::Kind::render;
    if (render) impl_->ctx->set_scale_3d(render_scale(spec));
    const plot2d::Size size = figures::natural_size(spec, *impl_->ctx);
    art.width = size.width;
    art.height = size.height;
    art.raster = render;
    std::shared_ptr<const plot2d::Figure> figure = figures::build(*impl_->ctx, name);
    ++impl_->built;
    const double smallest = natural_smallest_text(*figure, size);
    // A render's text scales with its printed width: it is never printed narrower than keeps
    // that legible. A plot is scaled down only as far as its smallest text stays legible, and is
    // not laid out narrower than its natural width either (a heat map's cell values shrink with
    // their cells): at least its natural width times that scale.
    double min_scale = shrink_limit;
    if (smallest > 0 && render) art.min_width = size.width * render_text_floor_pt / smallest;
    if (smallest > 0 && !render) {
      min_scale = std::clamp(plot_text_floor_pt / smallest, shrink_limit, 1.0);
      art.min_width = size.width * min_scale;
    }
    std::vector<std::string>* problems = &impl_->problems;
    art.draw = [figure, size, min_scale, problems, name](cairo_t* cr, double x, double y, double w,
                                                         double h) {
      const double s = std::clamp(w / size.width, min_scale, 1.0);
      return draw_logged(cr, {x, y, w, h}, s, *figure, problems, name);
    };
  } catch (const std::exception&) {
    art.draw = nullptr;  // drawn as a marked placeholder
  }
  return impl_->arts.emplace(name, std::move(art)).first->second;
}

std::vector<std::string> Figures::take_layout_problems() {
  return std::exchange(impl_->problems, {});
}

std::string Figures::caption(const std::string& name) const {
  try {
    return figures::find(name).caption;
  } catch (const std::exception&) {
    return name;
  }
}

}  // namespace dynlab::workbook
