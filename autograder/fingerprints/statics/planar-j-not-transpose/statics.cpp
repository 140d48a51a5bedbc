// Mistake fingerprint (planar-j-not-transpose): the model answer with one mistake: the planar arm's J written where its Jᵀ belongs (the off-diagonal entries swapped).
// Message: Your results match a solution that writes the planar arm's J where its transpose belongs (the off-diagonal entries swapped): τ = Jᵀ F_tip with Jᵀ = [−l₁s₁ − l₂s₁₂, l₁c₁ + l₂c₁₂; −l₂s₁₂, l₂c₁₂].
#include "statics.hpp"

#include <cmath>

namespace dynlab::exercise {

VecX joint_torques(const MatX& J, const Vec6& F) { return J.transpose() * F; }

VecX joint_torques_from_force(const MatX& J, const Vec3& F) { return J.topRows(3).transpose() * F; }

Eigen::Vector2d two_link_tip_torques(double l1, double l2, double theta1, double theta2,
                                     const Eigen::Vector2d& F_tip) {
  const double s1 = std::sin(theta1), c1 = std::cos(theta1);
  const double s12 = std::sin(theta1 + theta2), c12 = std::cos(theta1 + theta2);
  Eigen::Matrix2d JT;
  JT << -l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12;
  return JT * F_tip;
}

}  // namespace dynlab::exercise
