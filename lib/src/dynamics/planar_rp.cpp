// Lecture: "Langangian Formulation of Manipulator Dynamics" worked by hand for the planar RP arm
// (planar_rp.hpp): L = k − u in closed form, the Euler-Lagrange equation term by term, M, C, G.
#include "dynlab/dynamics/planar_rp.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace dynlab {

Eigen::Matrix2d planar_rp_inertia(const PlanarRpParameters& p, const Eigen::Vector2d& q) {
  Eigen::Matrix2d M;  // k = ½ q̇ᵀ M q̇
  M << p.m1 * p.lc1 * p.lc1 + p.I1 + p.I2 + p.m2 * q(1) * q(1), 0, 0, p.m2;
  return M;
}

Eigen::Matrix2d planar_rp_coriolis(const PlanarRpParameters& p, const Eigen::Vector2d& q,
                                   const Eigen::Vector2d& qd) {
  // C_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j − ∂M_ij/∂q_k) q̇_i with ∂M11/∂d = 2 m2 d the only partial.
  const double h = p.m2 * q(1);
  Eigen::Matrix2d C;
  C << h * qd(1), h * qd(0), -h * qd(0), 0;
  return C;
}

Eigen::Vector2d planar_rp_gravity(const PlanarRpParameters& p, const Eigen::Vector2d& q) {
  // u = (m1 lc1 + m2 d) g sin θ, G = ∂u/∂q
  return {(p.m1 * p.lc1 + p.m2 * q(1)) * p.g * std::cos(q(0)), p.m2 * p.g * std::sin(q(0))};
}

PlanarRpTerms planar_rp_dynamics(const PlanarRpParameters& p, const Eigen::Vector2d& q,
                                 const Eigen::Vector2d& qd, const Eigen::Vector2d& qdd) {
  PlanarRpTerms t;
  t.M = planar_rp_inertia(p, q);
  t.C = planar_rp_coriolis(p, q, qd);
  t.G = planar_rp_gravity(p, q);
  t.k = 0.5 * qd.dot(t.M * qd);                                  // L = k − u
  t.u = (p.m1 * p.lc1 + p.m2 * q(1)) * p.g * std::sin(q(0));
  t.L = t.k - t.u;
  t.dL_dqd = t.M * qd;                                           // ∂L/∂q̇ = M q̇
  const double dM11 = 2 * p.m2 * q(1) * qd(1);                   // Ṁ11 = ∂M11/∂d ḋ
  t.ddt_dL_dqd = t.M * qdd + Eigen::Vector2d(dM11 * qd(0), 0);   // d/dt ∂L/∂q̇ = M q̈ + Ṁ q̇
  t.dL_dq = Eigen::Vector2d(0, p.m2 * q(1) * qd(0) * qd(0)) - t.G;  // ∂k/∂d = m2 d θ̇², minus ∂u/∂q
  t.tau = t.ddt_dL_dqd - t.dL_dq;                                // Euler-Lagrange
  return t;
}

Robot planar_rp_robot(const PlanarRpParameters& p) {
  const std::pair<const char*, double> values[] = {{"m1", p.m1}, {"m2", p.m2}, {"lc1", p.lc1},
                                                   {"I1", p.I1}, {"I2", p.I2}, {"g", p.g}};
  for (const auto& [name, value] : values)
    if (!std::isfinite(value) || value < 0)
      throw std::invalid_argument(std::string("planar_rp_robot: ") + name + " must be finite and not negative");
  if (!(p.m1 > 0)) throw std::invalid_argument("planar_rp_robot: m1 must be positive");
  if (!(p.m2 > 0)) throw std::invalid_argument("planar_rp_robot: m2 must be positive");
  Robot robot;
  robot.name = "planar-rp";
  robot.comment = "planar RP arm: a revolute joint, then a prismatic joint along the arm";
  robot.base = rot_x(M_PI / 2);  // the world's upward g becomes +y0, as for twolink
  robot.gravity = Vec3(0, 0, p.g);
  Link shoulder;  // z1 along the arm: with alpha = π/2 and the offset π/2, z1 = (cos θ, sin θ, 0)
  shoulder.name = "link1";
  shoulder.dh.alpha = M_PI / 2;
  shoulder.offset = M_PI / 2;
  shoulder.dyn.m = p.m1;
  shoulder.dyn.r = Vec3(0, 0, p.lc1);
  shoulder.dyn.I = Vec3(p.I1, p.I1, 0).asDiagonal();  // a slender rod along z1; y1 is joint 1's axis
  Link slide;  // frame 2 is frame 1 moved d along z1: link 2's centre of mass
  slide.name = "link2";
  slide.type = JointType::prismatic;
  slide.dyn.m = p.m2;
  slide.dyn.I = Vec3(p.I2, p.I2, 0).asDiagonal();
  robot.links = {shoulder, slide};
  robot.configurations.push_back({"qz", VecX::Zero(2)});
  return robot;
}

}  // namespace dynlab
