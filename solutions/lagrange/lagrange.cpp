// Model answer: the planar two-link arm by the Lagrangian, worked on paper first:
//   k = ½ θ̇ᵀ M θ̇,  u = m1 g lc1 s1 + m2 g (l1 s1 + lc2 s12),  G = ∂u/∂θ.
#include "lagrange.hpp"

#include <cmath>

namespace dynlab::exercise {

Eigen::Matrix2d two_link_inertia(const TwoLinkParameters& p, double theta1, double theta2) {
  (void)theta1;  // M does not depend on θ1: rotating the whole arm changes nothing
  const double c2 = std::cos(theta2);
  const double m12 = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.I2;
  Eigen::Matrix2d M;
  M << p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2) + p.I1 + p.I2,
      m12, m12, p.m2 * p.lc2 * p.lc2 + p.I2;
  return M;
}

Eigen::Vector2d two_link_gravity(const TwoLinkParameters& p, double theta1, double theta2) {
  const double c1 = std::cos(theta1), c12 = std::cos(theta1 + theta2);
  return {(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * c1 + p.m2 * p.lc2 * p.g * c12, p.m2 * p.lc2 * p.g * c12};
}

double two_link_kinetic_energy(const TwoLinkParameters& p, double theta1, double theta2,
                               double theta1_dot, double theta2_dot) {
  const Eigen::Vector2d thetad(theta1_dot, theta2_dot);
  return 0.5 * thetad.dot(two_link_inertia(p, theta1, theta2) * thetad);
}

// Only M12 and M11 depend on θ2 (through c2), so the only nonzero partials are ∂M11/∂θ2 = 2h and
// ∂M12/∂θ2 = ∂M21/∂θ2 = h with h = −m2 l1 lc2 s2. The Christoffel sums then give
// C11 = h θ̇2, C12 = h (θ̇1 + θ̇2), C21 = −h θ̇1, C22 = 0.
Eigen::Matrix2d two_link_coriolis(const TwoLinkParameters& p, double theta1, double theta2,
                                  double theta1_dot, double theta2_dot) {
  (void)theta1;  // M does not depend on θ1, so neither does C
  const double h = -p.m2 * p.l1 * p.lc2 * std::sin(theta2);
  Eigen::Matrix2d C;
  C << h * theta2_dot, h * (theta1_dot + theta2_dot), -h * theta1_dot, 0;
  return C;
}

// d/dt ∂L/∂θ̇ = M θ̈ + Ṁ θ̇ and ∂L/∂θ = ∂k/∂θ − ∂u/∂θ; Ṁ θ̇ − ∂k/∂θ is C θ̇, and ∂u/∂θ is G.
Eigen::Vector2d two_link_torque(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                                const Eigen::Vector2d& theta_dot, const Eigen::Vector2d& theta_ddot) {
  const Eigen::Matrix2d M = two_link_inertia(p, theta(0), theta(1));
  const Eigen::Matrix2d C = two_link_coriolis(p, theta(0), theta(1), theta_dot(0), theta_dot(1));
  return M * theta_ddot + C * theta_dot + two_link_gravity(p, theta(0), theta(1));
}

// The RP arm: k = ½ (m1 lc1² + I1 + I2 + m2 d²) θ̇² + ½ m2 ḋ² (link 2's centre moves at d θ̇ across
// the arm and ḋ along it; both links turn at θ̇), u = (m1 lc1 + m2 d) g sin θ.
Eigen::Matrix2d rp_inertia(const RpParameters& p, double theta, double d) {
  (void)theta;  // turning the whole arm changes nothing
  Eigen::Matrix2d M;
  M << p.m1 * p.lc1 * p.lc1 + p.I1 + p.I2 + p.m2 * d * d, 0, 0, p.m2;
  return M;
}

Eigen::Vector2d rp_gravity(const RpParameters& p, double theta, double d) {
  return {(p.m1 * p.lc1 + p.m2 * d) * p.g * std::cos(theta), p.m2 * p.g * std::sin(theta)};
}

// Only M11 depends on q, through d: ∂M11/∂d = 2 m2 d. The Christoffel sums give
// C11 = m2 d ḋ, C12 = m2 d θ̇, C21 = −m2 d θ̇ (the centrifugal pull on the slide), C22 = 0.
Eigen::Matrix2d rp_coriolis(const RpParameters& p, double theta, double d, double theta_dot, double d_dot) {
  (void)theta;
  const double h = p.m2 * d;
  Eigen::Matrix2d C;
  C << h * d_dot, h * theta_dot, -h * theta_dot, 0;
  return C;
}

Eigen::Vector2d rp_torque(const RpParameters& p, const Eigen::Vector2d& q, const Eigen::Vector2d& q_dot,
                          const Eigen::Vector2d& q_ddot) {
  return rp_inertia(p, q(0), q(1)) * q_ddot + rp_coriolis(p, q(0), q(1), q_dot(0), q_dot(1)) * q_dot +
         rp_gravity(p, q(0), q(1));
}

}  // namespace dynlab::exercise
