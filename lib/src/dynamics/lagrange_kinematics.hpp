// Lagrange's own forward kinematics (lecture: "Langangian Formulation of Manipulator Dynamics"
// needs the position, velocity and Jacobian of every link's centre of mass), templated on the
// scalar so that forward-mode automatic differentiation (Eigen's AutoDiffScalar) runs through it.
// lib's kinematics runs on double (its joint step also on the counting scalar, never on autodiff),
// and the Lagrangian code must not share code with Newton-Euler or the CRBA, so this is a
// separate, deliberately plain implementation. Private to lib/src/dynamics/lagrange*.cpp and
// op_count.cpp; the templates are instantiated in
// lagrange_kinematics.cpp for double, AdQ, AdQQd and AdCounted (the operation counts) only.
//
// AutoDiffScalar and derivative sizes: Eigen adds two derivative vectors only when their sizes
// agree (or one of them is a stored, empty vector). Every constant in this code is therefore
// "lifted" to a scalar with an all-zero derivative vector of the full size (lift()), never left
// with an empty one, so no expression ever mixes sizes.
#pragma once

#include <Eigen/Core>  // before AutoDiff, which does not include it itself
#include <array>
#include <unsupported/Eigen/AutoDiff>

#include "counted_scalar.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab::lagrange_detail {

/// Derivatives with respect to the n joint coordinates q (or one direction, e.g. time).
using DerQ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_joints, 1>;
using AdQ = Eigen::AutoDiffScalar<DerQ>;
/// Derivatives with respect to q and q̇ together (2n entries): for ∂L/∂q and ∂L/∂q̇ in one pass.
using DerQQd = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * max_joints, 1>;
using AdQQd = Eigen::AutoDiffScalar<DerQQd>;
/// ∂/∂q on the counting scalar of op_count.cpp (counted_scalar.hpp): the operation counts.
using DerCounted = Eigen::Matrix<op_count_detail::Counted, Eigen::Dynamic, 1, 0, max_joints, 1>;
using AdCounted = Eigen::AutoDiffScalar<DerCounted>;

}  // namespace dynlab::lagrange_detail

namespace Eigen {
/// An AdCounted mixes with a double (a model constant) as an AdQ does, giving an AdCounted.
template <class BinaryOp>
struct ScalarBinaryOpTraits<dynlab::lagrange_detail::AdCounted, double, BinaryOp> {
  using ReturnType = dynlab::lagrange_detail::AdCounted;
};
template <class BinaryOp>
struct ScalarBinaryOpTraits<double, dynlab::lagrange_detail::AdCounted, BinaryOp> {
  using ReturnType = dynlab::lagrange_detail::AdCounted;
};
}  // namespace Eigen

namespace dynlab::lagrange_detail {

template <class T>
using JointVecT = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, max_joints, 1>;
template <class T>
using JointMatT = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, max_joints, max_joints>;
/// 3 x n: the translational or rotational part of one link's Jacobian.
template <class T>
using LinkJacobianT = Eigen::Matrix<T, 3, Eigen::Dynamic, 0, 3, max_joints>;

/// A constant as a scalar of the same kind as `like` (zero derivatives of like's size).
inline double lift(double value, double /*like*/) { return value; }
template <class D>
Eigen::AutoDiffScalar<D> lift(double value, const Eigen::AutoDiffScalar<D>& like) {
  return Eigen::AutoDiffScalar<D>(value, D::Zero(like.derivatives().size()));
}
template <class T>
Vec3T<T> lift_vec(const Vec3& a, const T& like) {
  return {lift(a(0), like), lift(a(1), like), lift(a(2), like)};
}
template <class T>
Mat3T<T> lift_mat(const Mat3& A, const T& like) {
  Mat3T<T> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = lift(A(r, c), like);
  return out;
}
/// The value part of a scalar (the scalar itself for double).
inline double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

/// World poses of the body frames at one configuration.
template <class T>
struct BodyPosesT {
  int n = 0;
  std::array<Mat3T<T>, max_joints> R;  ///< world <- {i}: ^0_iR (with the base rotation)
  std::array<Vec3T<T>, max_joints> o;  ///< origin of {i} (a point of joint i's axis), world
  std::array<Vec3T<T>, max_joints> c;  ///< centre of mass of link i, world: ^0P_{C_i}
};

/// Linear and angular velocity of every link, world frame.
template <class T>
struct BodyVelocitiesT {
  std::array<Vec3T<T>, max_joints> omega;  ///< ω_i
  std::array<Vec3T<T>, max_joints> v_c;    ///< v_{C_i}, the velocity of link i's centre of mass
};

/// Poses at q: T_i = base · Π_{j<=i} X_tree[j] · motion(q_j + offset_j), motion = Rz or Tz.
/// `zero` is a zero scalar with the derivative size of q's entries.
template <class T>
void body_poses(const Model& model, const JointVecT<T>& q, const T& zero, BodyPosesT<T>& out);

/// The Jacobian of link i's centre of mass, world frame: v_{C_i} = Jv q̇, ω_i = Jw q̇.
/// Column j <= i: revolute z_j × (p_{C_i} - o_j) and z_j; prismatic z_j and 0; columns j > i: 0.
template <class T>
void com_jacobian(const BodyPosesT<T>& poses, const Model& model, int i, const T& zero,
                  LinkJacobianT<T>& Jv, LinkJacobianT<T>& Jw);

/// Velocities at (q, q̇) by the outward velocity propagation (not through the Jacobians, so that
/// k(q, q̇) and M(q) are computed two different ways):
///   ω_i = ω_{i-1} + q̇_i z_i (revolute),  v_{o_i} = v_{o_{i-1}} + ω_{i-1} × (o_i - o_{i-1}) + ḋ_i z_i
///   (prismatic),  v_{C_i} = v_{o_i} + ω_i × (p_{C_i} - o_i).
template <class T>
void body_velocities(const BodyPosesT<T>& poses, const Model& model, const JointVecT<T>& qd,
                     const T& zero, BodyVelocitiesT<T>& out);

#define DYNLAB_LAGRANGE_KINEMATICS(T)                                                          \
  extern template void body_poses<T>(const Model&, const JointVecT<T>&, const T&,               \
                                     BodyPosesT<T>&);                                           \
  extern template void com_jacobian<T>(const BodyPosesT<T>&, const Model&, int, const T&,       \
                                       LinkJacobianT<T>&, LinkJacobianT<T>&);                   \
  extern template void body_velocities<T>(const BodyPosesT<T>&, const Model&, const JointVecT<T>&, \
                                          const T&, BodyVelocitiesT<T>&);
DYNLAB_LAGRANGE_KINEMATICS(double)
DYNLAB_LAGRANGE_KINEMATICS(AdQ)
DYNLAB_LAGRANGE_KINEMATICS(AdQQd)
DYNLAB_LAGRANGE_KINEMATICS(AdCounted)
#undef DYNLAB_LAGRANGE_KINEMATICS

}  // namespace dynlab::lagrange_detail
