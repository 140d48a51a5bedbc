// Lecture: "Static Forces" — τ = J(q)ᵀ F_tip; with forces only, the upper half J_p.
#include "dynlab/dynamics/statics.hpp"

#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/planar_2r.hpp"

namespace dynlab {

VecX statics(const Model& model, const VecX& q, const Vec6& wrench) {
  return jacob0(model, q).transpose() * wrench;  // τ = Jᵀ F
}

VecX statics_force(const Model& model, const VecX& q, const Vec3& force) {
  return jacob0(model, q).topRows<3>().transpose() * force;  // τ = J_pᵀ F
}

Eigen::Vector2d planar_2r_statics(double l1, double l2, double theta1, double theta2,
                                  const Eigen::Vector2d& force) {
  return planar_2r_jacobian(l1, l2, {theta1, theta2}).transpose() * force;  // τ = Jᵀ F
}

}  // namespace dynlab
