// What a 3D figure shows: robots at configurations (solid or ghosted), and overlays in world
// coordinates (force / moment / velocity arrows, inertia ellipsoids, markers, frame triads, paths).
// A Scene is plain data: it copies what it needs from the Model when an item is added, so the
// Model need not outlive it. Render it with a Renderer (renderer.hpp).
//
// Example (the lecture's base wrench at qn):
//   Model puma(load_robot("puma560").robot);
//   Scene scene;
//   scene.add_robot(puma, *puma.robot().configuration("qn"));
//   scene.add_wrench(Vec3::Zero(), Vec3(0, 0, 230.0), Vec3(-48.4, -31.6, 0), WrenchStyle{});
//   Renderer().render(scene).write_png("/tmp/wrench.png");
#pragma once

#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "dynlab/dynamics/equivalent_ellipsoid.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/render3d/camera.hpp"

namespace dynlab::render3d {

/// An sRGB colour with opacity, each 0..1.
struct Colour {
  float r = 0, g = 0, b = 0, a = 1;
  constexpr Colour() = default;
  /// Example: `Colour teal(0.0f, 0.5f, 0.5f);`
  constexpr Colour(float red, float green, float blue, float alpha = 1)
      : r(red), g(green), b(blue), a(alpha) {}
  /// The same colour with another opacity. Example: `palette::link.with_alpha(0.3f)`
  constexpr Colour with_alpha(float alpha) const { return {r, g, b, alpha}; }
};

/// The default colours: readable on a projector and in greyscale print.
namespace palette {
inline constexpr Colour link{0.93f, 0.60f, 0.22f};       ///< links: warm orange
inline constexpr Colour joint{0.26f, 0.28f, 0.31f};      ///< joint housings: dark slate
inline constexpr Colour base{0.55f, 0.57f, 0.60f};       ///< pedestal and plinth: mid grey
inline constexpr Colour flange{0.78f, 0.80f, 0.83f};     ///< tool flange: light steel
inline constexpr Colour force{0.80f, 0.10f, 0.12f};      ///< forces: crimson
inline constexpr Colour moment{0.50f, 0.20f, 0.68f};     ///< moments / torques: purple
inline constexpr Colour velocity{0.10f, 0.58f, 0.28f};   ///< velocities: green
inline constexpr Colour acceleration{0.05f, 0.45f, 0.75f};  ///< accelerations: blue
inline constexpr Colour inertia{0.20f, 0.55f, 0.85f, 0.35f};  ///< inertia ellipsoids (translucent)
inline constexpr Colour path{0.20f, 0.22f, 0.26f};       ///< trajectory paths
inline constexpr Colour marker{1.00f, 0.00f, 1.00f};     ///< markers: magenta
inline constexpr Colour axis_x{0.86f, 0.13f, 0.13f};     ///< frame triads: x red
inline constexpr Colour axis_y{0.15f, 0.66f, 0.20f};     ///<               y green
inline constexpr Colour axis_z{0.13f, 0.33f, 0.88f};     ///<               z blue
}  // namespace palette

/// Which frames a robot shows as triads (bit flags; combine with |).
enum FrameSet : unsigned {
  frames_none = 0,
  frames_base = 1u << 0,  ///< world <- {0}
  frames_tool = 1u << 1,  ///< the tool frame (fkine's result)
  frames_body = 1u << 2,  ///< body frames {i}: on joint i, z along its axis
  frames_link = 1u << 3,  ///< the link (DH) frames, the toolbox's frames
};

struct RobotStyle {
  Colour link = palette::link;
  Colour joint = palette::joint;
  Colour base = palette::base;
  Colour flange = palette::flange;
  /// Below 1 the robot is a ghost: translucent, blended, casting no shadow.
  float alpha = 1;
  double thickness = 1;    ///< multiplies every radius the model's size suggests
  bool pedestal = true;    ///< a column from the ground up to the base, on a plinth
  bool flange_disc = true; ///< a tool flange at the end of the chain
  unsigned frames = frames_none;  ///< FrameSet bits
  double frame_length = 0;        ///< triad arm length (m); 0: 0.16 x the robot's reach
};

/// A robot style for ghosts: translucent, no pedestal.
/// Example: `scene.add_robot(puma, q_mid, ghost_style(0.25f));`
RobotStyle ghost_style(float alpha = 0.25f);

/// Where a straight arrow sits relative to its point.
enum class ArrowAnchor {
  tail,  ///< starts at the point (a force the body exerts, a velocity of the point)
  head,  ///< ends at the point (a load pushing on the point)
};

struct Arrow {
  Vec3 point = Vec3::Zero();
  Vec3 vector = Vec3::UnitZ();  ///< in world coordinates, in its own units (N, m/s, ...)
  double scale = 1;             ///< metres of arrow per unit of vector
  Colour colour = palette::force;
  ArrowAnchor anchor = ArrowAnchor::tail;
  double radius = 0;            ///< shaft radius (m); 0: 1.4 % of the scene's size
  bool double_head = false;     ///< two heads: the convention for moments / angular vectors
};

/// How a moment (torque) is drawn.
enum class MomentStyle {
  curl,         ///< a 270-degree curled arrow around the moment axis (right-hand rule),
                ///< diameter |M| * scale, with a thin axis line
  double_head,  ///< a straight double-headed arrow along the moment, length |M| * scale
};

struct WrenchStyle {
  double force_scale = 0.002;   ///< m per N (230 N -> 0.46 m)
  double moment_scale = 0.006;  ///< m per N m
  Colour force_colour = palette::force;
  Colour moment_colour = palette::moment;
  MomentStyle moment_style = MomentStyle::curl;
  ArrowAnchor force_anchor = ArrowAnchor::tail;
};

// The uniform solid ellipsoid with the same mass and inertia tensor is lib's (dynamics/
// equivalent_ellipsoid.hpp); render3d draws it (Scene::add_inertia_ellipsoid).
using dynlab::EquivalentEllipsoid;
using dynlab::equivalent_ellipsoid;

struct TrajectoryStyle {
  int ghosts = 6;              ///< configurations drawn translucent (evenly spaced rows)
  float ghost_alpha = 0.22f;
  bool final_solid = true;     ///< the last row drawn as a solid robot
  bool tool_path = true;       ///< a thin tube through the tool positions of every row
  Colour path_colour = palette::path;
  double path_radius = 0;      ///< 0: 0.5 % of the robot's reach
  RobotStyle robot;            ///< style of the solid robot (ghosts use its colours)
};

namespace detail {
/// A robot's pose, copied from the Model at add time.
struct RobotItem {
  int n = 0;
  std::vector<Transform> body;  ///< world <- {i}
  std::vector<Transform> link;  ///< world <- link frame i
  std::vector<JointType> type;
  std::vector<double> motion;   ///< q_i + offset_i
  std::vector<double> travel;   ///< prismatic joints: the largest |q + offset| the limits allow
  Transform base, tool;
  double reach = 0;             ///< farthest joint origin / tool point from the base (sampled)
  std::vector<Vec3> envelope;   ///< outermost sampled joint origins / tool points (world)
  RobotStyle style;
};
struct ArrowItem {
  Arrow arrow;
};
struct MomentItem {
  Vec3 point, moment;
  double scale = 1;
  Colour colour;
  MomentStyle style = MomentStyle::curl;
  double radius = 0;
};
struct EllipsoidItem {
  Vec3 centre;
  Mat3 axes;
  Vec3 semi_axes;
  Colour colour;
};
struct MarkerItem {
  Vec3 centre;
  double radius = 0;
  Colour colour;
  bool on_top = false;
};
struct FrameItem {
  Transform pose;
  double length = 0;
};
struct PathItem {
  std::vector<Vec3> points;
  double radius = 0;
  Colour colour;
};
using Item = std::variant<RobotItem, ArrowItem, MomentItem, EllipsoidItem, MarkerItem, FrameItem,
                          PathItem>;
}  // namespace detail

class Scene {
 public:
  /// Draws `model` at configuration q (size n; throws std::invalid_argument otherwise): links as
  /// tubes along the common normals of consecutive joint axes, joints as housings (cylinders
  /// for revolute, sleeve and ram boxes for prismatic), a pedestal and plinth, a tool flange.
  /// Every size follows the model's own link lengths and offsets.
  /// Example: `scene.add_robot(puma, *puma.robot().configuration("qr"));`
  Scene& add_robot(const Model& model, const VecX& q, const RobotStyle& style = {});

  /// Several configurations as translucent ghosts (style.alpha is replaced by `alpha`).
  /// Example: `scene.add_ghosts(puma, {q0, q1, q2}, 0.25f);`
  Scene& add_ghosts(const Model& model, const std::vector<VecX>& configurations, float alpha,
                    const RobotStyle& style = ghost_style());

  /// A trajectory: Q has one configuration per row (jtraj's output). Draws style.ghosts evenly
  /// spaced rows as ghosts, the last row solid, and the tool's path through every row.
  /// Example: `scene.add_trajectory(puma, jtraj(puma, qz, qr, 50).q);`
  Scene& add_trajectory(const Model& model, const MatX& configurations,
                        const TrajectoryStyle& style = {});

  /// A straight arrow (forces, velocities, accelerations: see Arrow).
  /// Example: `scene.add_arrow({tip, Vec3(0, 0, -98), 0.004, palette::force});`
  Scene& add_arrow(const Arrow& arrow);
  /// A force drawn at its point of application, |f| * scale metres long.
  /// Example: `scene.add_force(frames.tool.p, Vec3(0, 0, -98), 0.004);`
  Scene& add_force(const Vec3& point, const Vec3& force, double scale,
                   ArrowAnchor anchor = ArrowAnchor::tail, const Colour& colour = palette::force);
  /// A moment (torque) about an axis through `point`.
  /// Example: `scene.add_moment(Vec3::Zero(), Vec3(-48.4, -31.6, 0), 0.006);`
  Scene& add_moment(const Vec3& point, const Vec3& moment, double scale,
                    MomentStyle moment_style = MomentStyle::curl,
                    const Colour& colour = palette::moment);
  /// A wrench [f; m] acting at `point` (both in world coordinates).
  /// Example: `scene.add_wrench(Vec3::Zero(), f_base, m_base, WrenchStyle{});`
  Scene& add_wrench(const Vec3& point, const Vec3& force, const Vec3& moment,
                    const WrenchStyle& style);
  /// A linear velocity (straight arrow) at a point.
  /// Example: `scene.add_velocity(frames.tool.p, J.topRows(3) * qd, 0.5);`
  Scene& add_velocity(const Vec3& point, const Vec3& velocity, double scale,
                      const Colour& colour = palette::velocity);
  /// An angular velocity (double-headed arrow) at a point.
  /// Example: `scene.add_angular_velocity(frames.body[2].p, omega_world, 0.3);`
  Scene& add_angular_velocity(const Vec3& point, const Vec3& omega, double scale,
                              const Colour& colour = palette::velocity);
  /// A linear acceleration (straight arrow) at a point.
  /// Example: `scene.add_acceleration(frames.tool.p, a_tool, 0.1);`
  Scene& add_acceleration(const Vec3& point, const Vec3& acceleration, double scale,
                          const Colour& colour = palette::acceleration);

  /// An ellipsoid with the given principal axes (columns of `axes`) and semi-axes.
  /// Example: `scene.add_ellipsoid(c, Mat3::Identity(), Vec3(0.3, 0.1, 0.1), palette::inertia);`
  Scene& add_ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semi_axes,
                       const Colour& colour = palette::inertia);
  /// The equivalent ellipsoid of an inertia tensor about the centre of mass, the tensor in world
  /// axes (R I R^T for a tensor in a frame with rotation R). Semi-axes below `min_semi_axis`
  /// are drawn at that size (a point mass shows as a small ball).
  /// Example: `scene.add_inertia_ellipsoid(com_world, R * I_c * R.transpose(), 17.4);`
  Scene& add_inertia_ellipsoid(const Vec3& centre, const Mat3& inertia_world, double mass,
                               const Colour& colour = palette::inertia,
                               double min_semi_axis = 0.02);
  /// Every link's equivalent ellipsoid (links of zero mass are skipped) at configuration q.
  /// Example: `scene.add_robot(puma, qn).add_link_inertia_ellipsoids(puma, qn);`
  Scene& add_link_inertia_ellipsoids(const Model& model, const VecX& q,
                                     const Colour& colour = palette::inertia,
                                     double min_semi_axis = 0.02);

  /// A ball. On top: drawn over everything (never hidden), for pointing at hidden frames.
  /// Example: `scene.add_marker(frames.tool.p, 0.02, palette::marker, true);`
  Scene& add_marker(const Vec3& centre, double radius, const Colour& colour = palette::marker,
                    bool on_top = false);
  /// A frame triad (x red, y green, z blue) of arm length `length` (0: 0.16 x scene size).
  /// Example: `scene.add_frame(frames.tool, 0.15);`
  Scene& add_frame(const Transform& pose, double length = 0);
  /// A thin tube through the points (a path).
  /// Example: `scene.add_path(tool_points, 0.004);`
  Scene& add_path(const std::vector<Vec3>& points, double radius = 0,
                  const Colour& colour = palette::path);

  /// The height of the ground plane (world z). Without it, the first robot decides: its base
  /// height minus 0.75 x reach when joint 1 is vertical (a Puma's column), else just below
  /// everything the arm can sweep.
  /// Example: `scene.set_ground_height(-0.67);`
  Scene& set_ground_height(double z);
  /// The height set by set_ground_height, if any. Example: `auto z = scene.ground_height();`
  std::optional<double> ground_height() const { return ground_z_; }

  /// What was added, in order (renderer's input). Example: `scene.items().size()`
  const std::vector<detail::Item>& items() const { return items_; }
  /// Example: `if (scene.empty()) return;`
  bool empty() const { return items_.empty(); }

 private:
  std::vector<detail::Item> items_;
  std::optional<double> ground_z_;
};

}  // namespace dynlab::render3d
