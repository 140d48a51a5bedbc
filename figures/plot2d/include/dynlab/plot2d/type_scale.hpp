// The floors of the figures' one type scale as printed, and the default raster resolution of a
// 2D figure: defined here once for the generator, its layout test and the workbook's placement.
//   - no text in a 2D figure is printed under min_text_pt;
//   - the captions inside 3D figures (text on a rendered image) not under min_render_text_pt;
//   - a 2D figure's PNG has default_dpi unless `figures --dpi` asks otherwise (2 px per pt).
// (plot2d::CanvasOptions::dpi keeps its own default, held equal to default_dpi by the figures'
// layout test; the document engine's script floor, document::MathFonts::min_size, is its own.)
#pragma once

namespace dynlab::plot2d {

inline constexpr double min_text_pt = 7;
inline constexpr double min_render_text_pt = 8;
inline constexpr double default_dpi = 144;

}  // namespace dynlab::plot2d
