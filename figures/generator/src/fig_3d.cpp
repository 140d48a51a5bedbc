// The 3D figures: the Puma at its named poses, the ghosted trajectory, the base wrench, and a box
// with its inertia ellipsoid. Rendered once by the context's shared Renderer, then painted into a
// page (PNG, or an image inside an SVG/PDF page) with Pango labels on top.
#include <fmt/format.h>

#include <algorithm>

#include "common.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/render3d/framing.hpp"

namespace dynlab::figures {

using namespace detail;
namespace r3 = render3d;

namespace {

/// What the lecture robot's named pose is, in words: its model file's `title` ("" if none).
std::string pose_words(const Context& ctx, const std::string& configuration) {
  for (const NamedConfiguration& c : ctx.puma().robot().configurations)
    if (c.name == configuration) return c.title;
  return "";
}

/// "q<sub>r</sub> = [0 π/2 −π/2 0 0 0]  (ready, arm up)": the name, the model's angles, its words.
std::string pose_markup(const Context& ctx, const std::string& configuration) {
  const std::string words = pose_words(ctx, configuration);
  return pose_name_markup(configuration) + " = " + q_markup(ctx.puma(), puma_config(ctx, configuration)) +
         (words.empty() ? "" : "  (" + words + ")");
}

// Each view is framed to what it draws (the pose, not the robot's reach), so the arm fills it.
r3::RenderOptions options(int width, int height) {
  r3::RenderOptions o;
  o.width = width;
  o.height = height;
  o.fit = r3::FitTo::scene;
  o.margin = 0.05;
  return o;
}

int lines_of(const std::string& text) {
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// A page of one 3D view of `scene` above its caption strip. The scene's drawn geometry,
/// projected, is logged as the view's data (the layout test's and the framing test's subject).
FigurePtr view_page(Context& ctx, int w, int h, const std::string& caption, const r3::Scene& scene,
                    r3::ViewPreset view = r3::ViewPreset::isometric) {
  const int strip = caption_strip_px(w, lines_of(caption));
  r3::RenderOptions o = options(w, h - strip);
  o.view = view;
  r3::Image image = ctx.renderer().render(scene, o);
  const std::vector<Vec3> drawn = r3::framing_points(scene, o.fit);
  return std::make_shared<Page>(plot2d::Size{double(w), double(h)}, [=](plot2d::Canvas& c) {
    paint_image(c, image, 0, 0);
    log_view_data(c, image, drawn, 0, 0);
    strip_caption(c, caption, {0, double(h - strip), double(w), double(strip)}, w);
  });
}

std::string tool_swatch() {
  return "<span foreground='" + markup_colour(r3::palette::marker) + "'>●</span>";
}

}  // namespace

namespace {

r3::Scene pose_scene(const Model& robot, const VecX& q) {
  r3::Scene scene;
  r3::RobotStyle style;
  style.frames = r3::frames_tool | r3::frames_base;
  scene.add_robot(robot, q, style);
  scene.add_marker(fkine(robot, q).p, 0.025, r3::palette::marker, true);
  return scene;
}

}  // namespace

r3::Image render_puma_pose(Context& ctx, const std::string& configuration, int width, int height) {
  return ctx.renderer().render(pose_scene(ctx.puma(), puma_config(ctx, configuration)),
                               options(width, height));
}

namespace detail {

FigurePtr fig_puma_pose(Context& ctx, const std::string& configuration) {
  const int w = scaled(ctx, 1024), h = scaled(ctx, 768);
  // The session's pose (qn) is drawn as the context's state: a lesson's robot and q, if it set
  // them.
  const FigureState& state = ctx.state();
  const bool as_named = session_robot(ctx).robot().name == ctx.puma().robot().name &&
                        session_q(ctx) == puma_config(ctx, configuration);
  const bool session = configuration == state.session.configuration && !as_named;
  const Model& robot = session ? session_robot(ctx) : ctx.puma();
  const VecX q = session ? session_q(ctx) : puma_config(ctx, configuration);
  const std::string label =
      session ? robot_title(ctx) + " at " + session_q_markup(ctx) + " = " + q_markup(robot, q)
              : robot_title(ctx.puma()) + " at " + pose_markup(ctx, configuration);
  return view_page(ctx, w, h, label + ";  tool point " + tool_swatch(), pose_scene(robot, q));
}

FigurePtr fig_puma_poses(Context& ctx) {
  const int w = scaled(ctx, 1024), h = scaled(ctx, 768);
  const int cw = w / 2, ch = h / 2;
  // Each cell: a view above a one-line caption set at the sheet's type size.
  const int strip = caption_strip_px(w, 1);
  std::vector<r3::Image> images;
  std::vector<std::vector<Vec3>> outlines;
  std::vector<std::string> names, captions;
  for (const NamedConfiguration& c : ctx.puma().robot().configurations) names.push_back(c.name);
  for (const auto& n : names) {
    captions.push_back(pose_markup(ctx, n));
    const r3::Scene scene = pose_scene(ctx.puma(), puma_config(ctx, n));
    images.push_back(ctx.renderer().render(scene, options(cw, ch - strip)));
    outlines.push_back(r3::framing_points(scene, r3::FitTo::scene));
  }
  return std::make_shared<Page>(plot2d::Size{double(w), double(h)}, [=](plot2d::Canvas& c) {
    for (std::size_t i = 0; i < images.size(); ++i) {
      const double x = (i % 2) * cw, y = (i / 2) * ch;
      paint_image(c, images[i], x, y);
      log_view_data(c, images[i], outlines[i], x, y);
      strip_caption(c, captions[i] + (i == 0 ? ";  tool point " + tool_swatch() : ""),
                    {x, y + ch - strip, double(cw), double(strip)}, w);
    }
    c.line({double(cw), 0}, {double(cw), double(h)}, plot2d::Stroke{plot2d::Color::hex(0x999999), 1});
    c.line({0, double(ch)}, {double(w), double(ch)}, plot2d::Stroke{plot2d::Color::hex(0x999999), 1});
  });
}

FigurePtr fig_gravity_path(Context& ctx) {
  const Model& puma = ctx.puma();
  const examples::ToolboxSession& tb = examples::toolbox_session();
  const Trajectory traj = jtraj(puma_config(ctx, tb.jtraj_from), puma_config(ctx, tb.jtraj_to), tb.jtraj_steps);
  r3::Scene scene;
  r3::TrajectoryStyle style;
  style.ghosts = 5;
  scene.add_trajectory(puma, traj.q, style);
  const int w = scaled(ctx, 1024), h = scaled(ctx, 768);
  return view_page(
      ctx, w, h,
      "jtraj(" + pose_name_markup(tb.jtraj_from) + ", " + pose_name_markup(tb.jtraj_to) + ", " +
          std::to_string(tb.jtraj_steps) + "): ghosts along the path, " + pose_name_markup(tb.jtraj_to) + " solid",
      scene, r3::ViewPreset::front);
}

FigurePtr fig_base_wrench(Context& ctx) {
  const examples::ToolboxSession& session = ctx.state().session;
  const Model loaded(
      with_payload(session_robot(ctx).robot(), session.payload_mass, session.payload_offset));
  const VecX qn = session_q(ctx);
  const std::string pose = session_q_markup(ctx);
  const std::string payload = fmt::format("payload({}, {})", num(session.payload_mass, "%g"),
                                          bracket(session.payload_offset));
  const VecX zero = VecX::Zero(loaded.n());
  NewtonEulerData data;
  rne(loaded, qn, zero, zero, {}, data);
  const Transform& base = loaded.base();
  const Vec3 f = base.R * data.base_wrench.head<3>();
  const Vec3 m = base.R * data.base_wrench.tail<3>();
  r3::Scene scene;
  scene.add_robot(loaded, qn);
  // The moment as the vector itself, a double-headed arrow along its axis (a curl seen edge-on
  // reads as either sense); the caption names the convention.
  r3::WrenchStyle ws;
  ws.moment_style = r3::MomentStyle::double_head;
  scene.add_wrench(base.p, f, m, ws);
  const int w = scaled(ctx, 1024), h = scaled(ctx, 768);
  const double mass = loaded.total_mass();
  const double g = loaded.robot().gravity.norm();
  const char* digits = "%.4f";  // as the lecture prints Wb and the masses (253.6866, 25.8600)
  const std::string text = fmt::format(
        "Base wrench at {}, {}:\n"
        "<span foreground='{}'>f</span> (single arrow) = [{} {} {}] N\n"
        "<span foreground='{}'>n</span> (double arrow: the moment vector, right-hand rule) = [{} {} {}] N·m\n"
        "Σm<sub>i</sub> = {} kg,  Σm<sub>i</sub>·g = {} N",
        pose, payload, markup_colour(ws.force_colour), num(f.x(), digits), num(f.y(), digits), num(f.z(), digits),
        markup_colour(ws.moment_colour), num(m.x(), digits), num(m.y(), digits), num(m.z(), digits),
        num(mass, digits), num(mass * g, digits));
  return view_page(ctx, w, h, text, scene);
}

FigurePtr fig_box_inertia(Context& ctx) {
  // The box drawn: the worked example (dynlab/examples), or the lesson's mass and sides.
  const examples::SolidBox& example = ctx.state().box;
  const double mass = example.mass, a = example.size.x(), b = example.size.y(),
               cz = example.size.z();
  const MassProperties box = example.mass_properties();
  const double largest = example.size.maxCoeff();
  const Mat3 R = (rot_z(0.5) * rot_y(-0.25)).R;  // the view's tilt, not the example's rotation
  const Vec3 centre(0, 0, std::max(0.35, 0.55 * example.size.norm()));
  const Mat3 I_world = rotate_inertia(R, box.I_com);  // ᴬI = R ᶜI Rᵀ
  r3::Scene scene;
  scene.set_ground_height(0);
  // The box's twelve edges as thin tubes.
  const Vec3 half(a / 2, b / 2, cz / 2);
  auto corner = [&](int i) {
    Vec3 s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    return Vec3(centre + R * s.cwiseProduct(half));
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit))
        scene.add_path({corner(i), corner(i | bit)}, 0.01 * largest, r3::palette::path);
  scene.add_inertia_ellipsoid(centre, I_world, mass);
  scene.add_frame(Transform{R, centre}, 0.4 * largest);
  const int w = scaled(ctx, 800), h = scaled(ctx, 600);
  const r3::EquivalentEllipsoid e = r3::equivalent_ellipsoid(box.I_com, mass);
  const std::string text = fmt::format(
        "Solid box {} kg, {} × {} × {} m:  I<sub>xx</sub> = {}, I<sub>yy</sub> = {}, "
        "I<sub>zz</sub> = {} kg·m²\n"
        "equivalent ellipsoid, semi-axes {} m, {} m, {} m along the principal axes "
        "<span foreground='#DB2121'>x</span> <span foreground='#26A833'>y</span> "
        "<span foreground='#2154E0'>z</span>",
        num(mass, "%g"), num(a, "%g"), num(b, "%g"), num(cz, "%g"), num(box.I_com(0, 0), "%.4f"),
        num(box.I_com(1, 1), "%.4f"), num(box.I_com(2, 2), "%.4f"), num(e.semi_axes.x(), "%.3f"),
        num(e.semi_axes.y(), "%.3f"), num(e.semi_axes.z(), "%.3f"));
  return view_page(ctx, w, h, text, scene);
}

}  // namespace detail
}  // namespace dynlab::figures
