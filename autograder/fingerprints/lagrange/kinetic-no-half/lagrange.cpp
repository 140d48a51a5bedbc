// Mistake fingerprint (kinetic-no-half): the model answer with one mistake: the ½ left out of k.
// Message: Your results match a solution without the ½ in the kinetic energy: k = ½ θ̇ᵀ M(θ) θ̇.
// The model answer, worked on paper: k = ½ θ̇ᵀ M θ̇,  u = m1 g lc1 s1 + m2 g (l1 s1 + lc2 s12),  G = ∂u/∂θ.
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
  return thetad.dot(two_link_inertia(p, theta1, theta2) * thetad);
}

}  // namespace dynlab::exercise
