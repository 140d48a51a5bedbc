// The animated figures (issue 18, "Motion"): the Puma moving qz → qr along the toolbox session's
// timed jtraj, and falling from qz under gravity with the toolbox's full friction until it reaches
// the floor or 2 s pass (lib's examples::fall). Each is a registry figure: as PNG it is an animated PNG (APNG; one frame per
// sample, shown for the time to the next sample, the last held motion_hold_s), which any browser
// plays and any PNG viewer shows as its first frame; as SVG/PDF, and built into the workbook, it is
// its still fallback, the motion ghosted in one view.
//
// Example:
//   figures::Context ctx;
//   const figures::MotionClip clip = figures::motion_clip(ctx, "jtraj-motion");  // t, q from lib
//   std::vector<unsigned char> apng = figures::animate(ctx, "jtraj-motion");
//   figures::generate(ctx, "fdyn-fall", "out", plot2d::Format::png);             // out/fdyn-fall.png
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/figures/figures.hpp"

namespace dynlab::figures {

/// The seconds the last frame stays before the animation starts again.
inline constexpr double motion_hold_s = 1.0;

/// The names of the animated figures, in registry order.
const std::vector<std::string>& animated_figures();
bool is_animated(const std::string& name);

/// What an animated figure plays: one configuration of `robot` per row of q at the times t (s).
struct MotionClip {
  std::shared_ptr<const Model> robot;
  VecX t;
  MatX q;             ///< samples × n
  std::string title;  ///< what it shows, as markup (the still's caption)
  std::optional<double> ground_z;  ///< the floor (world z) the motion ends on, if it has one
};

/// The clip of an animated figure on the context's session robot (FigureState): "jtraj-motion",
/// jtraj(from, to, t) of examples::timed_trajectory(); "fdyn-fall", examples::fall() of
/// examples::falling_arm() on the robot, its floor drawn as the ground. Throws FigureError for
/// another name, a robot without the poses, or a fall fdyn refuses (its work budget).
MotionClip motion_clip(Context& ctx, const std::string& name);

/// The view every frame of the clip shares, framed to the whole motion, at the context's frame
/// size (1024 × 768 scaled): an explicit camera, so no frame re-frames.
render3d::RenderOptions motion_view(Context& ctx, const MotionClip& clip);

/// The robot of the clip at q (any configuration, e.g. a named pose), drawn as a frame is.
render3d::Image render_motion_pose(Context& ctx, const MotionClip& clip,
                                   const render3d::RenderOptions& view, const VecX& q);

/// The animated PNG of the figure: frame i is render_motion_pose at q.row(i), shown for
/// t(i+1) − t(i); the last for motion_hold_s. Loops forever. Throws FigureError for an unknown name.
std::vector<unsigned char> animate(Context& ctx, const std::string& name);

}  // namespace dynlab::figures
