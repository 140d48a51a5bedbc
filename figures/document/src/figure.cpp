// Figures in the flow: placed where they fit (shrunk a little if need be), else floated.
#include <algorithm>

#include "dynlab/document/document.hpp"
#include "dynlab/util/escape.hpp"

namespace dynlab::document {

double Document::figure_block_height(double h, const std::string& caption) {
  LayoutPtr cap(layout(caption, "DejaVu Sans 8.5", width() * 0.9, PANGO_ALIGN_CENTER));
  return 4 + h + 6 + height_of(cap.get()) + 12;
}

void Document::figure(const FigureArt& art, const std::string& caption, double width_fraction) {
  double w = width() * width_fraction;
  const double aspect = art.width > 0 && art.height > 0 ? art.height / art.width : 0.6;
  if (art.raster && art.width > 0) w = std::min(w, art.width * 72 / min_dpi);
  const double narrowest = std::min(art.min_width, width());
  w = std::max(w, narrowest);
  double h = w * aspect;
  if (h > max_figure_height()) {
    h = max_figure_height();
    w = h / aspect;
  }
  Float f{&art, caption, w, h};
  const double block = figure_block_height(h, caption);
  const double heading = leads_height();  // a waiting heading or lead-in goes first
  if (floats_.empty()) {
    const double room = bottom() - y_ - heading;
    double s = 1;
    if (block > room) s = (room - (block - h)) / h;  // shrink to the rest of the page?
    if (s >= figure_shrink_limit && w * s >= narrowest - 1e-9) {
      place_leads(block * s);
      f.w *= s;
      f.h *= s;
      place_figure(f);
      return;
    }
  }
  floats_.push_back(std::move(f));  // the text goes on; the figure opens the next page
}

void Document::place_figure(const Float& f) {
  LayoutPtr cap(layout(f.caption, "DejaVu Sans 8.5", width() * 0.9, PANGO_ALIGN_CENTER));
  const double ch = height_of(cap.get());
  const double x = left() + (width() - f.w) / 2;
  y_ += 4;
  if (!dry_) {
    if (f.art->draw) {
      note_size(f.art->draw(cr_, x, y_, f.w, f.h), f.art->raster);
    } else {
      cairo_save(cr_);
      cairo_set_source_rgb(cr_, 0.6, 0.6, 0.6);
      cairo_rectangle(cr_, x, y_, f.w, f.h);
      cairo_stroke(cr_);
      LayoutPtr m(layout("(figure not available)", sans_font, 0));
      show(m.get(), x + 10, y_ + 10);
      cairo_restore(cr_);
    }
  }
  y_ += f.h + 6;
  show(cap.get(), left() + width() * 0.05, y_);
  y_ += ch + 12;
}

}  // namespace dynlab::document
