// Scene items: copied out of the Model when added (chain_frames at the configuration, the
// sampled workspace envelope for framing), tessellated later by build_scene.
#include "dynlab/render3d/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/kinematics/workspace.hpp"
#include "geometry.hpp"

namespace dynlab::render3d {

RobotStyle ghost_style(float alpha) {
  RobotStyle s;
  s.alpha = alpha;
  s.pedestal = false;
  return s;
}

Scene& Scene::add_robot(const Model& model, const VecX& q, const RobotStyle& style) {
  check_size(model, q, "q");
  const ChainFrames frames = chain_frames(model, q);
  detail::RobotItem item;
  item.n = model.n();
  for (int i = 0; i < item.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Body& b = model.body(i);
    item.body.push_back(frames.body[k]);
    item.link.push_back(frames.link[k]);
    item.type.push_back(b.type);
    item.motion.push_back(q(i) + b.offset);
    double travel = std::abs(q(i) + b.offset);
    if (const auto& lim = model.robot().links[k].qlim)
      travel = std::max({travel, std::abs(lim->lower + b.offset), std::abs(lim->upper + b.offset)});
    item.travel.push_back(travel);
  }
  item.base = frames.base;
  item.tool = frames.tool;
  WorkspaceSample env = sample_workspace(model);
  item.reach = env.reach;
  item.envelope = std::move(env.points);
  item.style = style;
  items_.emplace_back(std::move(item));
  return *this;
}

Scene& Scene::add_ghosts(const Model& model, const std::vector<VecX>& configurations, float alpha,
                         const RobotStyle& style) {
  RobotStyle s = style;
  s.alpha = alpha;
  for (const VecX& q : configurations) add_robot(model, q, s);
  return *this;
}

Scene& Scene::add_trajectory(const Model& model, const MatX& configurations,
                             const TrajectoryStyle& style) {
  const auto rows = static_cast<int>(configurations.rows());
  if (rows == 0) throw std::invalid_argument("add_trajectory: the trajectory has no rows");
  if (configurations.cols() != model.n())
    throw std::invalid_argument(fmt::format("add_trajectory: rows have {} values; {} has {} joints",
                                            configurations.cols(), model.robot().name, model.n()));
  RobotStyle ghost = style.robot;
  ghost.alpha = style.ghost_alpha;
  ghost.pedestal = false;
  ghost.frames = frames_none;
  const int g = std::max(0, style.ghosts);
  std::vector<int> picks;
  for (int k = 0; k < g; ++k) {
    const int span = style.final_solid ? g : std::max(1, g - 1);
    picks.push_back(static_cast<int>(std::lround(static_cast<double>(k) * (rows - 1) / span)));
  }
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  if (style.final_solid) {
    picks.erase(std::remove(picks.begin(), picks.end(), rows - 1), picks.end());
    add_robot(model, configurations.row(rows - 1).transpose(), style.robot);
  }
  for (int r : picks) add_robot(model, configurations.row(r).transpose(), ghost);
  if (style.tool_path && rows > 1) {
    std::vector<Vec3> points;
    for (int r = 0; r < rows; ++r) points.push_back(fkine(model, configurations.row(r).transpose()).p);
    double radius = style.path_radius;
    if (radius <= 0) radius = 0.005 * std::get<detail::RobotItem>(items_.back()).reach;
    add_path(points, radius, style.path_colour);
  }
  return *this;
}

Scene& Scene::add_arrow(const Arrow& arrow) {
  items_.emplace_back(detail::ArrowItem{arrow});
  return *this;
}

Scene& Scene::add_force(const Vec3& point, const Vec3& force, double scale, ArrowAnchor anchor,
                        const Colour& colour) {
  Arrow a;
  a.point = point;
  a.vector = force;
  a.scale = scale;
  a.anchor = anchor;
  a.colour = colour;
  return add_arrow(a);
}

Scene& Scene::add_moment(const Vec3& point, const Vec3& moment, double scale,
                         MomentStyle moment_style, const Colour& colour) {
  detail::MomentItem m;
  m.point = point;
  m.moment = moment;
  m.scale = scale;
  m.colour = colour;
  m.style = moment_style;
  items_.emplace_back(m);
  return *this;
}

Scene& Scene::add_wrench(const Vec3& point, const Vec3& force, const Vec3& moment,
                         const WrenchStyle& style) {
  add_force(point, force, style.force_scale, style.force_anchor, style.force_colour);
  return add_moment(point, moment, style.moment_scale, style.moment_style, style.moment_colour);
}

Scene& Scene::add_velocity(const Vec3& point, const Vec3& velocity, double scale,
                           const Colour& colour) {
  return add_force(point, velocity, scale, ArrowAnchor::tail, colour);
}

Scene& Scene::add_angular_velocity(const Vec3& point, const Vec3& omega, double scale,
                                   const Colour& colour) {
  Arrow a;
  a.point = point;
  a.vector = omega;
  a.scale = scale;
  a.colour = colour;
  a.double_head = true;
  return add_arrow(a);
}

Scene& Scene::add_acceleration(const Vec3& point, const Vec3& acceleration, double scale,
                               const Colour& colour) {
  return add_force(point, acceleration, scale, ArrowAnchor::tail, colour);
}

Scene& Scene::add_ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semi_axes,
                            const Colour& colour) {
  items_.emplace_back(detail::EllipsoidItem{centre, axes, semi_axes, colour});
  return *this;
}

Scene& Scene::add_inertia_ellipsoid(const Vec3& centre, const Mat3& inertia_world, double mass,
                                    const Colour& colour, double min_semi_axis) {
  const EquivalentEllipsoid e = equivalent_ellipsoid(inertia_world, mass);
  return add_ellipsoid(centre, e.axes, e.semi_axes.cwiseMax(min_semi_axis), colour);
}

Scene& Scene::add_link_inertia_ellipsoids(const Model& model, const VecX& q, const Colour& colour,
                                          double min_semi_axis) {
  const ChainFrames frames = chain_frames(model, q);
  for (int i = 0; i < model.n(); ++i) {
    const Body& b = model.body(i);
    if (!(b.m > 0)) continue;
    const Transform& X = frames.body[static_cast<std::size_t>(i)];
    add_inertia_ellipsoid(X * b.P_c, X.R * b.I_c * X.R.transpose(), b.m, colour, min_semi_axis);
  }
  return *this;
}

Scene& Scene::add_marker(const Vec3& centre, double radius, const Colour& colour, bool on_top) {
  items_.emplace_back(detail::MarkerItem{centre, radius, colour, on_top});
  return *this;
}

Scene& Scene::add_frame(const Transform& pose, double length) {
  items_.emplace_back(detail::FrameItem{pose, length});
  return *this;
}

Scene& Scene::add_path(const std::vector<Vec3>& points, double radius, const Colour& colour) {
  items_.emplace_back(detail::PathItem{points, radius, colour});
  return *this;
}

Scene& Scene::set_ground_height(double z) {
  ground_z_ = z;
  return *this;
}

}  // namespace dynlab::render3d
