// Geometric Jacobians of the end-effector (tool point): 6 x n, translational rows first, so that
// [v; omega] = J(q) qd. Statics uses them as tau = J^T F (lecture: Static Forces).
//
// Example (dynlab jacob0 --robot twolink --q 0,0): for the planar arm with link lengths a1, a2
//   J = [-a1 s1 - a2 s12, -a2 s12;  a1 c1 + a2 c12, a2 c12;  0 0; 0 0; 0 0; 1 1]  (in the arm's
//   plane)
// Cost: one outward pass, O(n); the JointJacobian forms make no heap allocation.
#pragma once

#include "dynlab/kinematics/fkine.hpp"

namespace dynlab {

/// 6 x n of at most 6 x max_joints, on the stack.
using JointJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, max_joints>;

/// In the world (base) frame, as the toolbox's jacob0, written into J (no heap allocation).
/// Throws std::invalid_argument on a wrong size or a non-finite q.
void jacob0(const Model& model, const VecX& q, JointJacobian& J);
/// In the end-effector (tool) frame, as the toolbox's jacobe, written into J (no heap allocation).
void jacobe(const Model& model, const VecX& q, JointJacobian& J);
/// Convenience forms (allocate the result).
MatX jacob0(const Model& model, const VecX& q);
MatX jacobe(const Model& model, const VecX& q);
/// The geometric Jacobian of a point fixed in body frame {k} (point given in {k}), world frame,
/// columns k+1..n zero. Lagrange's link Jacobians use it with the centre of mass.
MatX point_jacobian(const Model& model, const ChainFrames& frames, int k, const Vec3& point_in_k);

}  // namespace dynlab
