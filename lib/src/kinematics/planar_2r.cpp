// Lecture: "Static Forces", the planar two-link arm: its joint positions and the tip's Jacobian.
#include "dynlab/kinematics/planar_2r.hpp"

#include <cmath>

namespace dynlab {

Planar2rPoints planar_2r_fkine(double l1, double l2, const Eigen::Vector2d& theta) {
  const double t1 = theta(0), t12 = theta(0) + theta(1);
  Planar2rPoints p;
  p.elbow = l1 * Eigen::Vector2d(std::cos(t1), std::sin(t1));           // p1 = l1 (c1, s1)
  p.tip = p.elbow + l2 * Eigen::Vector2d(std::cos(t12), std::sin(t12));  // p2 = p1 + l2 (c12, s12)
  return p;
}

Eigen::Matrix2d planar_2r_jacobian(double l1, double l2, const Eigen::Vector2d& theta) {
  const double s1 = std::sin(theta(0)), c1 = std::cos(theta(0));
  const double s12 = std::sin(theta(0) + theta(1)), c12 = std::cos(theta(0) + theta(1));
  Eigen::Matrix2d J;  // ∂p2/∂θ
  J << -l1 * s1 - l2 * s12, -l2 * s12,  //
      l1 * c1 + l2 * c12, l2 * c12;
  return J;
}

}  // namespace dynlab
