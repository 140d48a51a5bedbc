// Mistake fingerprint (moment-left-out): the model answer with one mistake: the wrench's moment [Mx My Mz] left out of τ = Jᵀ F.
// Message: Your results match a solution that leaves the wrench's moment [Mx My Mz] out: τ = J(q)ᵀ F uses all six components of F, the force and the moment.
#include "statics.hpp"

#include <cmath>

namespace dynlab::exercise {

VecX joint_torques(const MatX& J, const Vec6& F) { return J.topRows(3).transpose() * F.head(3); }

VecX joint_torques_from_force(const MatX& J, const Vec3& F) { return J.topRows(3).transpose() * F; }

Eigen::Vector2d two_link_tip_torques(double l1, double l2, double theta1, double theta2,
                                     const Eigen::Vector2d& F_tip) {
  const double s1 = std::sin(theta1), c1 = std::cos(theta1);
  const double s12 = std::sin(theta1 + theta2), c12 = std::cos(theta1 + theta2);
  Eigen::Matrix2d JT;
  JT << -l1 * s1 - l2 * s12, l1 * c1 + l2 * c12, -l2 * s12, l2 * c12;
  return JT * F_tip;
}

}  // namespace dynlab::exercise
