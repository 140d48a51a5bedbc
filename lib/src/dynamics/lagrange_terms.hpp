// Lecture: "Rigid-Body Equations of Motions" by the Lagrangian route — M(q), u(q), and from one
// forward-mode autodiff pass of them ∂M/∂q, Ṁ, C (Christoffel symbols), G and τ = M q̈ + C q̇ + G,
// as templates on the scalar: lagrange.cpp runs them on double, op_count.cpp on a counting
// scalar (so its counts are of this very code). Private to lib/src/dynamics/lagrange*.cpp and
// op_count.cpp.
#pragma once

#include <type_traits>
#include <vector>

#include "dynlab/dynamics/lagrange.hpp"
#include "lagrange_kinematics.hpp"

namespace dynlab::lagrange_detail {

/// Keeps a parameter out of template argument deduction (so that nullptr can be passed).
template <class X>
struct not_deduced {
  using type = X;
};
template <class X>
using not_deduced_t = typename not_deduced<X>::type;

/// M(q) = Σ_i m_i Jv_iᵀ Jv_i + Jω_iᵀ (R_i I_{C_i} R_iᵀ) Jω_i (+ diag G²Jm)  (lecture: "Inertia
/// matrix"; k = ½ q̇ᵀ M q̇ with v_C = Jv q̇, ω = Jω q̇).
template <class T>
void inertia_t(const Model& model, const BodyPosesT<T>& poses, const T& zero, bool motor_inertia,
               JointMatT<T>& M) {
  const int n = model.n();
  M.resize(n, n);
  M.setConstant(zero);
  LinkJacobianT<T> Jv, Jw;
  for (int i = 0; i < n; ++i) {
    const Body& body = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    com_jacobian(poses, model, i, zero, Jv, Jw);
    const Mat3T<T> I_world = poses.R[k] * lift_mat(body.I_c, zero) * poses.R[k].transpose();
    const JointMatT<T> translational = Jv.transpose() * Jv;          // Jvᵀ Jv
    const JointMatT<T> rotational = Jw.transpose() * (I_world * Jw);  // Jωᵀ R I Rᵀ Jω
    M = M + translational * body.m + rotational;
  }
  if (motor_inertia)
    for (int i = 0; i < n; ++i) M(i, i) = M(i, i) + model.body(i).armature;  // + G²Jm
}

/// u(q) = Σ_i m_i gᵀ p_{C_i} (g the robot's gravity vector, world). Per link into u_link.
template <class T>
T potential_t(const Model& model, const BodyPosesT<T>& poses, const T& zero, bool gravity,
              not_deduced_t<JointVecT<T>>* u_link) {
  const Vec3 g = gravity ? model.robot().gravity : Vec3::Zero();
  T u = zero;
  if (u_link) u_link->resize(model.n());
  for (int i = 0; i < model.n(); ++i) {
    const Vec3T<T>& c = poses.c[static_cast<std::size_t>(i)];
    const T u_i = (c(0) * g(0) + c(1) * g(1) + c(2) * g(2)) * model.body(i).m;  // m gᵀ p_C
    if (u_link) (*u_link)(i) = u_i;
    u = u + u_i;
  }
  return u;
}

/// M, ∂M/∂q, Ṁ, C and G at (q, q̇) into out (whose M, dM_dq, M_dot, C, G hold scalars S), by
/// one autodiff pass of M(q) and u(q) with n derivatives of scalar S.
template <class S, class Joints, class Terms>
void lagrange_terms_t(const Model& model, const VecX& q, const Joints& qd,
                      const LagrangeOptions& options, Terms& out) {
  using Der = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, max_joints, 1>;
  using Ad = Eigen::AutoDiffScalar<Der>;
  using Mat = std::decay_t<decltype(out.M)>;
  const int n = model.n();
  const Ad zero(S(0.0), Der::Zero(n));
  JointVecT<Ad> q_ad(n);  // q_i carries the unit vector e_i: the seeds of ∂/∂q
  for (int i = 0; i < n; ++i) q_ad(i) = Ad(S(q(i)), Der::Unit(n, i));
  BodyPosesT<Ad> poses;
  body_poses(model, q_ad, zero, poses);
  JointMatT<Ad> M;
  inertia_t(model, poses, zero, options.motor_inertia, M);
  const Ad u = potential_t(model, poses, zero, options.gravity, nullptr);

  out.M.resize(n, n);
  out.dM_dq.assign(static_cast<std::size_t>(n), Mat::Zero(n, n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      out.M(r, c) = M(r, c).value();
      for (int i = 0; i < n; ++i)
        out.dM_dq[static_cast<std::size_t>(i)](r, c) = M(r, c).derivatives()(i);  // ∂M_rc/∂q_i
    }
  const auto dM = [&](int i, int r, int c) { return out.dM_dq[static_cast<std::size_t>(i)](r, c); };

  out.M_dot = Mat::Zero(n, n);
  for (int i = 0; i < n; ++i) out.M_dot += out.dM_dq[static_cast<std::size_t>(i)] * qd(i);

  // C_kj = Σ_i ½ (∂M_kj/∂q_i + ∂M_ki/∂q_j - ∂M_ij/∂q_k) q̇_i  (Christoffel symbols of the 1st kind)
  out.C = Mat::Zero(n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        out.C(k, j) += 0.5 * (dM(i, k, j) + dM(j, k, i) - dM(k, i, j)) * qd(i);

  out.G = u.derivatives().head(n);  // G = ∂u/∂q
}

/// τ = M q̈ + C q̇ + G from the terms (lecture: "Rigid-Body Equations of Motions").
template <class Terms, class Joints>
auto lagrange_tau_t(const Terms& terms, const Joints& qd, const Joints& qdd) {
  return terms.M * qdd + terms.C * qd + terms.G;
}

}  // namespace dynlab::lagrange_detail
