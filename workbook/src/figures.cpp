// The workbook's figures: each built once (data from lib, 3D views rendered) and drawn into the
// pages, 2D figures as vectors.
#include "dynlab/figures/figures.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>

#include "dynlab/document/document.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/workbook/workbook.hpp"

namespace dynlab::workbook {

using document::FigureArt;

struct Figures::Impl {
  std::unique_ptr<figures::Context> ctx;
  std::map<std::string, FigureArt> arts;
  int built = 0;
};

Figures::Figures() : impl_(std::make_unique<Impl>()) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
}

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
    const plot2d::Size size = figures::natural_size(spec, *impl_->ctx);
    art.width = size.width;
    art.height = size.height;
    art.raster = spec.kind == figures::Kind::render;
    std::shared_ptr<const plot2d::Figure> figure = figures::build(*impl_->ctx, name);
    ++impl_->built;
    art.draw = [figure, size](cairo_t* cr, double x, double y, double w, double h) {
      // A figure printed narrower than it was designed is laid out in a rectangle up to 1/0.8
      // of the printed one and scaled down into it: its type shrinks by at most 20 %.
      const double s = std::clamp(w / size.width, 0.8, 1.0);
      cairo_save(cr);
      cairo_translate(cr, x, y);
      cairo_scale(cr, s, s);
      plot2d::draw_into(cr, plot2d::Rect{0, 0, w / s, h / s}, *figure);
      cairo_restore(cr);
    };
  } catch (const std::exception&) {
    art.draw = nullptr;  // drawn as a marked placeholder
  }
  return impl_->arts.emplace(name, std::move(art)).first->second;
}

std::string Figures::caption(const std::string& name) const {
  try {
    return figures::find(name).caption;
  } catch (const std::exception&) {
    return name;
  }
}

}  // namespace dynlab::workbook
