// The force ellipsoid at a pose (lecture: "Static Forces", τ = J_pᵀ F read for every direction):
// the tool forces that joint torques of unit norm, ‖τ‖ ≤ 1, can balance form the ellipsoid
//   Fᵀ (J_p J_pᵀ) F ≤ 1,
// whose axes are the left singular vectors uᵢ of J_p and whose semi-axes are 1/σᵢ: the arm is
// strong where it is slow (the velocity ellipsoid's axes, inverted). A singular direction (σᵢ = 0)
// has an infinite semi-axis: the structure bears that force without any joint torque.
//
// Example (the two-link arm, l₁ = l₂ = 1 m, at θ = (0, π/2)): planar_2r_force_ellipse(1, 1, θ).
#pragma once

#include "dynlab/model/model.hpp"

namespace dynlab {

/// Axes (columns, unit, world frame) and semi-axes (N per N·m of ‖τ‖), largest semi-axis first.
struct ForceEllipsoid {
  Mat3 axes = Mat3::Identity();
  Vec3 semi_axes = Vec3::Zero();  ///< +inf along a singular direction
};
/// From the translational rows of jacob0 at q.
ForceEllipsoid force_ellipsoid(const Model& model, const VecX& q);

/// The planar two-link arm's force ellipse in its plane (planar_2r_jacobian).
struct ForceEllipse2 {
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();
};
ForceEllipse2 planar_2r_force_ellipse(double l1, double l2, const Eigen::Vector2d& theta);

}  // namespace dynlab
