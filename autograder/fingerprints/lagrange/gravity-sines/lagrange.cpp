// Mistake fingerprint (gravity-sines): the model answer with one mistake: the heights' sines in G, which is u, not ∂u/∂θ.
// Message: Your results match a solution that puts the heights' sines in G, as in u = m₁g lc₁s₁ + m₂g (l₁s₁ + lc₂s₁₂): G = ∂u/∂θ differentiates them into cosines.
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
  const double s1 = std::sin(theta1), s12 = std::sin(theta1 + theta2);
  return {(p.m1 * p.lc1 + p.m2 * p.l1) * p.g * s1 + p.m2 * p.lc2 * p.g * s12, p.m2 * p.lc2 * p.g * s12};
}

double two_link_kinetic_energy(const TwoLinkParameters& p, double theta1, double theta2,
                               double theta1_dot, double theta2_dot) {
  const Eigen::Vector2d thetad(theta1_dot, theta2_dot);
  return 0.5 * thetad.dot(two_link_inertia(p, theta1, theta2) * thetad);
}

}  // namespace dynlab::exercise
