// The animated figures (motion.hpp): lib's jtraj and fdyn give the configurations, render3d draws
// each as a frame with one camera framed to the whole motion, and render3d's ApngWriter encodes
// them with the time vector's steps as delays. The still fallback ghosts the same motion.
#include "dynlab/figures/motion.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "common.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/examples/falling_arm.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/render3d/apng.hpp"
#include "dynlab/render3d/framing.hpp"
#include "dynlab/util/files.hpp"

namespace dynlab::figures {

using namespace detail;
namespace r3 = render3d;

namespace {

std::shared_ptr<const Model> session_model(const Context& ctx) {
  return ctx.state().robot ? ctx.state().robot : std::make_shared<const Model>(ctx.puma());
}

std::string pose_sub(const std::string& name) {
  return name.size() > 1 && name[0] == 'q' ? "q<sub>" + name.substr(1) + "</sub>" : name;
}

/// Every other configuration of the clip and its last, as ghosts: what the camera must show.
r3::Scene motion_extent(const MotionClip& clip) {
  std::vector<VecX> rows;
  for (Eigen::Index i = 0; i < clip.q.rows(); i += 2) rows.push_back(clip.q.row(i).transpose());
  rows.push_back(clip.q.row(clip.q.rows() - 1).transpose());
  r3::Scene scene;
  if (clip.ground_z) scene.set_ground_height(*clip.ground_z);
  scene.add_ghosts(*clip.robot, rows, 0.25f);
  scene.add_robot(*clip.robot, rows.front());  // ghosts have no pedestal: the solid one frames it
  return scene;
}

/// An explicit camera of width x height showing the whole clip.
r3::RenderOptions framed(const MotionClip& clip, int width, int height) {
  r3::RenderOptions o;
  o.width = width;
  o.height = height;
  o.fit = r3::FitTo::scene;
  o.margin = 0.05;
  o.camera = r3::camera_for(motion_extent(clip), o);
  return o;
}

/// The still fallback: the motion ghosted, its last pose solid, the tool's path, one caption.
FigurePtr still(Context& ctx, const std::string& name) {
  const MotionClip clip = motion_clip(ctx, name);
  const int w = scaled(ctx, 1024), h = scaled(ctx, 768);
  const int lines = 1 + static_cast<int>(std::count(clip.title.begin(), clip.title.end(), '\n'));
  const int strip = caption_strip_px(w, lines);
  r3::Scene scene;
  if (clip.ground_z) scene.set_ground_height(*clip.ground_z);
  r3::TrajectoryStyle style;
  style.ghosts = 3;  // with the solid end pose: four arms, each still told apart
  scene.add_trajectory(*clip.robot, clip.q, style);
  r3::RenderOptions o;  // framed to what it draws, as the other 3D figures
  o.width = w;
  o.height = h - strip;
  o.fit = r3::FitTo::scene;
  o.margin = 0.05;
  const r3::Image image = ctx.renderer().render(scene, o);
  const std::vector<Vec3> drawn = r3::framing_points(scene, r3::FitTo::scene);
  const std::string caption = clip.title;
  return std::make_shared<Page>(plot2d::Size{double(w), double(h)}, [=](plot2d::Canvas& c) {
    paint_image(c, image, 0, 0);
    log_view_data(c, image, drawn, 0, 0);
    strip_caption(c, caption, {0, double(h - strip), double(w), double(strip)}, w);
  });
}

/// The registry entry: PNG is the animation, SVG and PDF the still on a page of the print width.
FigureSpec animated_spec(const std::string& name, const std::string& caption) {
  FigureSpec s{name, caption, Kind::render, {1024, 768}, [name](Context& ctx) { return still(ctx, name); }, {}};
  s.draw = [name](Context& ctx, const fs::path& path) {
    if (plot2d::format_from_path(path) == plot2d::Format::png) {
      const std::vector<unsigned char> bytes = animate(ctx, name);
      write_file_atomically(path.string(),
                            std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
      return;
    }
    const plot2d::Size pixels{double(scaled(ctx, 1024)), double(scaled(ctx, 768))};
    const double page = render_print_width_pt / pixels.width;
    save_page(path, {pixels.width * page, pixels.height * page}, *still(ctx, name));
  };
  return s;
}

}  // namespace

const std::vector<std::string>& animated_figures() {
  static const std::vector<std::string> names{"jtraj-motion", "fdyn-fall"};
  return names;
}

bool is_animated(const std::string& name) {
  for (const std::string& n : animated_figures())
    if (n == name) return true;
  return false;
}

MotionClip motion_clip(Context& ctx, const std::string& name) {
  MotionClip clip;
  if (name == "jtraj-motion") {
    const examples::TimedTrajectory& e = examples::timed_trajectory();
    clip.robot = session_model(ctx);
    clip.t = e.times(e.duration);
    const std::string& from = ctx.state().session.jtraj_from;  // the lesson's, or e.from and e.to
    const std::string& to = ctx.state().session.jtraj_to;
    clip.q = jtraj(session_config(ctx, from), session_config(ctx, to), clip.t).q;  // quintic
    clip.title = fmt::format(
        "jtraj({0}, {1}, t): the {2} from {0} to {1} in {3} s, {4} samples\n"
        "ghosts along the way, {1} solid; the PNG plays it in real time",
        pose_sub(from), pose_sub(to), robot_title(ctx), num(e.duration, "%g"), e.samples);
  } else if (name == "fdyn-fall") {
    const examples::FallingArm& e = examples::falling_arm();
    clip.robot = session_model(ctx);
    const VecX q0 = session_config(ctx, e.from);
    FdynResult run;
    try {
      run = examples::fall(*clip.robot, q0, e);  // gravity, full friction, the motors' inertia
    } catch (const FdynBudgetExceeded& refused) {
      throw FigureError(std::string("fdyn-fall: ") + refused.what());
    }
    clip.t = run.t;
    clip.q = run.q;
    clip.ground_z = examples::floor_z(*clip.robot, e);
    const double end = run.t(run.t.size() - 1);
    const std::string ending =
        end < e.duration ? fmt::format("until a link reaches the floor at t = {} s", num(end, "%.2f"))
                         : fmt::format("for {} s without reaching the floor", num(e.duration, "%g"));
    clip.title = fmt::format(
        "fdyn from rest at {}, τ = 0: the {} falls {}\n"
        "viscous and Coulomb friction on (the Coulomb step smoothed below {} rad/s)\n"
        "the floor {} m below the base; ghosts along the way, the last pose solid",
        pose_sub(e.from), robot_title(ctx), ending, num(e.coulomb_velocity, "%g"),
        num(e.floor_below_base, "%g"));
  } else {
    throw FigureError("'" + name + "' is not an animated figure (known: jtraj-motion, fdyn-fall)");
  }
  return clip;
}

r3::RenderOptions motion_view(Context& ctx, const MotionClip& clip) {
  return framed(clip, scaled(ctx, 1024), scaled(ctx, 768));
}

r3::Image render_motion_pose(Context& ctx, const MotionClip& clip, const r3::RenderOptions& view,
                             const VecX& q) {
  r3::Scene scene;
  if (clip.ground_z) scene.set_ground_height(*clip.ground_z);
  r3::RobotStyle style;
  style.frames = r3::frames_tool | r3::frames_base;
  scene.add_robot(*clip.robot, q, style);
  scene.add_marker(fkine(*clip.robot, q).p, 0.025, r3::palette::marker, true);
  return ctx.renderer().render(scene, view);
}

std::vector<unsigned char> animate(Context& ctx, const std::string& name) {
  const MotionClip clip = motion_clip(ctx, name);
  const r3::RenderOptions view = motion_view(ctx, clip);
  const auto frames = static_cast<int>(clip.q.rows());
  r3::ApngWriter apng(view.width, view.height, frames);
  for (int i = 0; i < frames; ++i)
    apng.add(render_motion_pose(ctx, clip, view, clip.q.row(i).transpose()),
             i + 1 < frames ? clip.t(i + 1) - clip.t(i) : motion_hold_s);  // shown until the next sample
  return apng.finish();
}

namespace detail {

std::vector<FigureSpec> animated_specs() {
  const examples::TimedTrajectory& path = examples::timed_trajectory();
  const std::string robot = "The " + lecture_robot_title();
  return {animated_spec("jtraj-motion", robot + " moving along the timed jtraj(" + pose_plain(path.from) + ", " +
                                            pose_plain(path.to) + ", t), animated (still: ghosts)"),
          animated_spec("fdyn-fall", robot + " falling from " + pose_plain(examples::falling_arm().from) +
                                         " under gravity, viscous and Coulomb friction on, until it reaches the floor (fdyn), animated")};
}

}  // namespace detail
}  // namespace dynlab::figures
