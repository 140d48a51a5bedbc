// Forward kinematics and the Jacobian of the lecture's planar two-link arm (lecture: "Static
// Forces", the two-link arm whose τ = Jᵀ F the lecture works): link lengths l1, l2, angles θ1 from
// the x axis and θ2 from link 1, in the arm's plane.
//
//   p1 = l1 (c1, s1),   p2 = p1 + l2 (c12, s12)
//   J = [ −l1 s1 − l2 s12   −l2 s12 ;  l1 c1 + l2 c12   l2 c12 ]      (∂p2/∂θ)
//
// Example:
//   const Planar2rPoints p = planar_2r_fkine(1, 1, {0, M_PI / 2});   // p.elbow = (1, 0), p.tip = (1, 1)
//   planar_2r_jacobian(1, 1, {0, 0});                                   // [[0 0]; [2 1]]
#pragma once

#include <Eigen/Core>

namespace dynlab {

/// The joints of the planar 2R arm in its plane (m): the base at the origin.
struct Planar2rPoints {
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  Eigen::Vector2d elbow = Eigen::Vector2d::Zero();  ///< joint 2: p1 = l1 (c1, s1)
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();    ///< the tool point: p2 = p1 + l2 (c12, s12)
};

/// Where the joints are at θ = (θ1, θ2) (rad), for link lengths l1, l2 (m). Cost: O(1).
Planar2rPoints planar_2r_fkine(double l1, double l2, const Eigen::Vector2d& theta);

/// The tip's Jacobian ∂p2/∂θ (m/rad), 2 × 2. Cost: O(1).
Eigen::Matrix2d planar_2r_jacobian(double l1, double l2, const Eigen::Vector2d& theta);

}  // namespace dynlab
