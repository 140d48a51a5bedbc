// Shared helpers of the figure sources (not installed).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynlab/figures/figures.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/render3d/render3d.hpp"

namespace dynlab::figures::detail {

namespace fs = std::filesystem;

/// Several figures in a grid (row-major), each in an equal cell, with an optional title.
class Panels : public plot2d::Figure {
 public:
  Panels(int columns, int rows) : columns_(columns), rows_(rows) {}
  std::string title{};
  plot2d::Theme theme{};
  template <class F>
  F& add(F figure) {
    auto owned = std::make_shared<F>(std::move(figure));
    F& ref = *owned;
    cells_.push_back(std::move(owned));
    return ref;
  }
  void draw(plot2d::Canvas& canvas, const plot2d::Rect& area) const override;

 private:
  int columns_ = 1, rows_ = 1;
  std::vector<std::shared_ptr<plot2d::Figure>> cells_;
};

/// A 3D figure: rendered image(s) with labels, painted by `paint` on a page of `size` points
/// (1 px per pt) and scaled, aspect kept, to whatever rectangle it is drawn into.
class Page : public plot2d::Figure {
 public:
  Page(plot2d::Size size, std::function<void(plot2d::Canvas&)> paint)
      : size_(size), paint_(std::move(paint)) {}
  void draw(plot2d::Canvas& canvas, const plot2d::Rect& area) const override;

 private:
  plot2d::Size size_;
  std::function<void(plot2d::Canvas&)> paint_;
};

using FigurePtr = std::shared_ptr<const plot2d::Figure>;

/// A 2D figure to a file (the format from the extension).
void save_plot(const plot2d::Figure& figure, const fs::path& path, plot2d::Size size_pt);

/// A page of `size` points for 3D figures (PNG at 72 dpi: 1 px per pt), drawn by `figure`.
void save_page(const fs::path& path, plot2d::Size size, const plot2d::Figure& figure);
/// A rendered image painted with its top-left corner at (x, y) (points).
void paint_image(plot2d::Canvas& canvas, const render3d::Image& image, double x, double y);
/// A caption strip of markup at the bottom-left of a page, on a translucent white backdrop.
void page_label(plot2d::Canvas& canvas, const std::string& markup, plot2d::Point at,
                plot2d::Anchor anchor, double size);

/// The pixel size of text that prints at `points` when a page `page_width` px wide is printed at
/// render_print_width_pt.
double render_text_px(double page_width, double points);
/// The height of a caption strip below a 3D view: `lines` lines of captions of `page_width`.
int caption_strip_px(double page_width, int lines);
/// The caption of a 3D view, in the strip of height `strip` at the bottom of a `view` rectangle's
/// page area below it: left-aligned, at the type scale's base size.
void strip_caption(plot2d::Canvas& canvas, const std::string& markup, const plot2d::Rect& strip,
                   double page_width);
/// Logs the points as plotted data of a 3D view drawn at (x, y) (the view's pixel rectangle is the
/// clip): what the layout test checks labels against and the framing test measures.
void log_view_data(plot2d::Canvas& canvas, const render3d::Image& image,
                   const std::vector<Vec3>& points, double x, double y);
/// "#RRGGBB" of a render3d colour, for Pango markup (the caption's swatch of a drawn marker).
std::string markup_colour(const render3d::Colour& colour);

/// Render size of a 3D figure (scaled by the context).
int scaled(const Context& ctx, double pixels);

/// The Puma's named configuration (throws if missing).
VecX puma_config(const Context& ctx, const std::string& name);

// The toolbox session's state of the context (FigureState): its robot, pose and velocity.
const Model& session_robot(const Context& ctx);
/// The robot's display name (its model file's title, "Puma 560"): of the session's robot, or of
/// `model`.
std::string robot_title(const Context& ctx);
std::string robot_title(const Model& model);
/// The display name of the lecture's robot (the toolbox session's model), for the registry's
/// captions, which are written before any context exists.
const std::string& lecture_robot_title();
/// The lecture robot's named configurations, in its model file's order: qz, qr, qs, qn.
const std::vector<std::string>& puma_pose_names();
/// The same name as markup: "q<sub>n</sub>".
std::string pose_name_markup(const std::string& configuration);
/// A configuration as markup: "[0 π/4 π 0 π/4 0]", revolute joints through the one angle
/// formatter (plot2d/angle_format.hpp), prismatic ones as decimals (m).
std::string q_markup(const Model& model, const VecX& q);
VecX session_q(const Context& ctx);
/// The pose's name in titles, as markup: "q<sub>n</sub>", or the lesson's label.
std::string session_q_markup(const Context& ctx);
VecX session_qd(const Context& ctx);
/// A named configuration of the session's robot (throws FigureError if it has none of that name).
VecX session_config(const Context& ctx, const std::string& name);
/// "[a b c]" of a vector with "%g" numbers and real minus signs.
std::string bracket(const VecX& v);

/// "%.4f"-style number with a real minus sign.
std::string num(double value, const char* format = "%.2f");

// The figures (one builder each; fig_*.cpp): the data computed, the 3D views rendered.
FigurePtr fig_rigid_body(Context&);
FigurePtr fig_box_inertia(Context&);
FigurePtr fig_newton_euler_flow(Context&);
FigurePtr fig_puma_pose(Context&, const std::string& configuration);
FigurePtr fig_puma_poses(Context&);
FigurePtr fig_jtraj(Context&);
FigurePtr fig_gravity_torques(Context&);
FigurePtr fig_gravity_path(Context&);
FigurePtr fig_inertia_qn(Context&);
FigurePtr fig_payload_effect(Context&);
FigurePtr fig_inertia_grid(Context&);
FigurePtr fig_coriolis(Context&);
FigurePtr fig_friction(Context&);
FigurePtr fig_base_wrench(Context&);
FigurePtr fig_two_link_statics(Context&);
FigurePtr fig_ne_vs_lagrange(Context&);
/// The animated figures' registry entries (fig_motion.cpp): PNG animated, SVG/PDF the still.
std::vector<FigureSpec> animated_specs();

}  // namespace dynlab::figures::detail
