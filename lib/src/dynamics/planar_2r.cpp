// Lecture: "Langangian Formulation of Manipulator Dynamics" worked by hand for the planar two-link
// arm: L = k - u in closed form, the Euler-Lagrange equation term by term, and M, C, G.
#include "dynlab/dynamics/planar_2r.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace dynlab {

namespace {

constexpr double same = 1e-9;  // how close "zero" or "the identity" must be, for the reader

bool is_identity(const Mat3& R) { return (R - Mat3::Identity()).cwiseAbs().maxCoeff() <= same; }

[[noreturn]] void not_planar(const Model& model, const std::string& why) {
  throw std::invalid_argument(fmt::format(
      "planar_2r_parameters: {} is not a planar two-link arm in the textbook's frames: {}",
      model.robot().name, why));
}

}  // namespace

Planar2rParameters planar_2r_parameters(const Model& model) {
  if (model.n() != 2) not_planar(model, fmt::format("it has {} joints", model.n()));
  for (int i = 0; i < 2; ++i) {
    const Body& b = model.body(i);
    if (b.type != JointType::revolute) not_planar(model, fmt::format("joint {} is prismatic", i + 1));
    if (std::abs(b.offset) > same) not_planar(model, fmt::format("joint {} has an offset", i + 1));
    if (!is_identity(b.X_tree.R))
      not_planar(model, fmt::format("body frame {} is rotated against its parent", i + 1));
    if (std::abs(b.X_tree.p.y()) > same || (i == 0 && std::abs(b.X_tree.p.x()) > same))
      not_planar(model, fmt::format("joint {} is not on the x axis of the previous frame", i + 1));
    if (std::abs(b.P_c.y()) > same)
      not_planar(model, fmt::format("link {}'s centre of mass is off the link's x axis", i + 1));
    if (b.armature != 0) not_planar(model, fmt::format("joint {} has motor inertia", i + 1));
  }
  const Vec3& up = model.gravity_base();  // the upward acceleration [0 g 0] in frame {0}
  if (std::abs(up.x()) > same || std::abs(up.z()) > same)
    not_planar(model, "gravity does not act along y0 of the arm's plane");

  Planar2rParameters p;
  p.m1 = model.body(0).m;
  p.m2 = model.body(1).m;
  p.l1 = model.body(1).X_tree.p.x();  // joint 2 sits l1 along x1
  p.lc1 = model.body(0).P_c.x();
  p.lc2 = model.body(1).P_c.x();
  p.I1 = model.body(0).I_c(2, 2);  // Izz about the COM: the planar motion turns about z only
  p.I2 = model.body(1).I_c(2, 2);
  p.g = up.y();
  return p;
}

Eigen::Matrix2d planar_2r_inertia(const Planar2rParameters& p, const Eigen::Vector2d& theta) {
  const double c2 = std::cos(theta(1));
  Eigen::Matrix2d M;
  M(0, 0) = p.m1 * p.lc1 * p.lc1 +
            p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2) + p.I1 + p.I2;  // M11
  M(0, 1) = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.I2;                       // M12
  M(1, 0) = M(0, 1);                                                                 // M21
  M(1, 1) = p.m2 * p.lc2 * p.lc2 + p.I2;                                             // M22
  return M;
}

Eigen::Matrix2d planar_2r_coriolis(const Planar2rParameters& p, const Eigen::Vector2d& theta,
                                   const Eigen::Vector2d& thetad) {
  const double h = -p.m2 * p.l1 * p.lc2 * std::sin(theta(1));  // h = -m2 l1 lc2 s2
  Eigen::Matrix2d C;
  C << h * thetad(1), h * (thetad(0) + thetad(1)),  // [h θ̇2, h (θ̇1 + θ̇2);
      -h * thetad(0), 0;                             //  -h θ̇1, 0]
  return C;
}

Eigen::Vector2d planar_2r_gravity(const Planar2rParameters& p, const Eigen::Vector2d& theta) {
  const double c1 = std::cos(theta(0)), c12 = std::cos(theta(0) + theta(1));
  return {(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * c1 + p.m2 * p.lc2 * p.g * c12,  // G1
          p.m2 * p.lc2 * p.g * c12};                                           // G2
}

Planar2rTerms planar_2r_dynamics(const Planar2rParameters& p, const Eigen::Vector2d& theta,
                                 const Eigen::Vector2d& thetad, const Eigen::Vector2d& thetadd) {
  const double s1 = std::sin(theta(0)), c1 = std::cos(theta(0));
  const double s2 = std::sin(theta(1)), c2 = std::cos(theta(1));
  const double s12 = std::sin(theta(0) + theta(1)), c12 = std::cos(theta(0) + theta(1));
  const double w1 = thetad(0), w2 = thetad(1), w12 = w1 + w2;  // θ̇1, θ̇2, θ̇1 + θ̇2
  const double a1 = thetadd(0), a2 = thetadd(1), a12 = a1 + a2;
  const double m1 = p.m1, m2 = p.m2, l1 = p.l1, lc1 = p.lc1, lc2 = p.lc2, g = p.g;

  Planar2rTerms t;
  // L = k - u
  t.k1 = 0.5 * m1 * lc1 * lc1 * w1 * w1 + 0.5 * p.I1 * w1 * w1;
  t.k2 = 0.5 * m2 * (l1 * l1 * w1 * w1 + lc2 * lc2 * w12 * w12 + 2 * l1 * lc2 * c2 * w1 * w12) +
         0.5 * p.I2 * w12 * w12;
  t.u1 = m1 * g * lc1 * s1;
  t.u2 = m2 * g * (l1 * s1 + lc2 * s12);
  t.k = t.k1 + t.k2;
  t.u = t.u1 + t.u2;
  t.L = t.k - t.u;

  // ∂L/∂θ̇ (u does not depend on θ̇)
  t.dL_dthetad(0) = (m1 * lc1 * lc1 + p.I1) * w1 +
                    m2 * (l1 * l1 * w1 + lc2 * lc2 * w12 + l1 * lc2 * c2 * (2 * w1 + w2)) +
                    p.I2 * w12;
  t.dL_dthetad(1) = m2 * (lc2 * lc2 * w12 + l1 * lc2 * c2 * w1) + p.I2 * w12;
  // d/dt ∂L/∂θ̇ (d c2/dt = -s2 θ̇2)
  t.ddt_dL_dthetad(0) =
      (m1 * lc1 * lc1 + p.I1) * a1 +
      m2 * (l1 * l1 * a1 + lc2 * lc2 * a12 +
            l1 * lc2 * (c2 * (2 * a1 + a2) - s2 * w2 * (2 * w1 + w2))) +
      p.I2 * a12;
  t.ddt_dL_dthetad(1) = m2 * (lc2 * lc2 * a12 + l1 * lc2 * (c2 * a1 - s2 * w2 * w1)) + p.I2 * a12;
  // ∂L/∂θ = ∂k/∂θ - ∂u/∂θ (k depends on θ2 only)
  t.dL_dtheta(0) = -g * (m1 * lc1 * c1 + m2 * (l1 * c1 + lc2 * c12));
  t.dL_dtheta(1) = -m2 * l1 * lc2 * s2 * w1 * w12 - m2 * g * lc2 * c12;

  // τ = M θ̈ + C θ̇ + G
  t.M = planar_2r_inertia(p, theta);
  t.h = -m2 * l1 * lc2 * s2;
  t.C = planar_2r_coriolis(p, theta, thetad);
  t.G = planar_2r_gravity(p, theta);
  t.tau = t.ddt_dL_dthetad - t.dL_dtheta;  // d/dt ∂L/∂θ̇ - ∂L/∂θ = τ
  return t;
}

Robot planar_2r_robot(const Planar2rParameters& p) {
  const std::pair<const char*, double> values[] = {{"m1", p.m1},   {"m2", p.m2}, {"l1", p.l1}, {"lc1", p.lc1},
                                                   {"lc2", p.lc2}, {"I1", p.I1}, {"I2", p.I2}, {"g", p.g}};
  for (const auto& [name, value] : values)
    if (!std::isfinite(value) || value < 0)
      throw std::invalid_argument(fmt::format("planar_2r_robot: {} must be finite and not negative", name));
  if (!(p.m1 > 0)) throw std::invalid_argument("planar_2r_robot: m1 must be positive");
  if (!(p.m2 > 0)) throw std::invalid_argument("planar_2r_robot: m2 must be positive");
  if (p.lc1 > p.l1) throw std::invalid_argument("planar_2r_robot: lc1 must lie on link 1 (lc1 <= l1)");
  Robot robot;
  robot.name = "planar-2r";
  robot.comment = "planar 2R arm built from the textbook's parameters";
  robot.base = rot_x(M_PI / 2);  // the world's upward g becomes +y0, as for twolink
  robot.gravity = Vec3(0, 0, p.g);
  const auto rod = [](const char* name, double a, double lc, double m, double I) {
    Link link;
    link.name = name;
    link.dh.a = a;
    link.dyn.m = m;
    link.dyn.r = Vec3(lc - a, 0, 0);  // the DH frame sits at the link's far end
    link.dyn.I = Vec3(0, I, I).asDiagonal();  // a slender rod along x: I about y and z
    return link;
  };
  robot.links = {rod("link1", p.l1, p.lc1, p.m1, p.I1), rod("link2", p.lc2, p.lc2, p.m2, p.I2)};
  robot.configurations.push_back({"qz", VecX::Zero(2)});
  return robot;
}

}  // namespace dynlab
