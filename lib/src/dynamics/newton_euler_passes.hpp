// Lecture: "Iterative Newton-Euler Dynamic Formulation" — rne()'s outward and inward iterations,
// (1)-(9) as newton_euler.hpp numbers them, on any scalar T: rne() runs them on double into its
// NewtonEulerData, op_count.cpp on a counting scalar (so its counts are of this very code).
// Index i here is the lecture's i+1 (link i+1 is body i, frame {i}). Each iteration works in
// locals and then writes them to the workspace d. Private to lib/src/dynamics.
#pragma once

#include <Eigen/Core>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/parent_from_body.hpp"
#include "z_hat.hpp"

namespace dynlab::newton_euler_detail {

/// One step ^{i-1}_{i}T on scalar T, as parent_from_body() (kinematics/parent_from_body.hpp)
/// composes it in place: the fields of a Transform.
template <class T>
struct StepT {
  Mat3T<T> R;
  Vec3T<T> p;
};

/// A model constant as scalar T: for double the constant itself (no copy), else a cast.
template <class T, class Derived>
decltype(auto) as(const Eigen::MatrixBase<Derived>& x) {
  return x.template cast<T>();
}

/// The two passes and the extras of rne(): d receives R, P, ω, ω̇, v̇, v̇_C, F, N, f, n, τ_rigid,
/// τ and the base wrench. angle[i] gives joint i's θ, cos θ, sin θ (a JointAngleT<T>); qd, qdd
/// are indexable by joint; v_dot_0 = ⁰v̇₀ (gravity, frame {0}); f_tip, n_tip the wrench of "link n+1".
template <class T, class Angles, class Joints, class Data>
[[gnu::always_inline]] inline void rne_passes(const Model& model, const Angles& angle,
                                              const Joints& qd, const Joints& qdd,
                                              const Vec3T<T>& v_dot_0, const Vec3T<T>& f_tip,
                                              const Vec3T<T>& n_tip, const RneOptions& options,
                                              Data& d) {
  const int last = model.n() - 1;
  // Outward iterations i : 0 -> last (the lecture's i : 0 -> 5). Link 1's parent is the base, at
  // rest (ω₀ = ω̇₀ = 0) and accelerating upward at g (⁰v̇₀ = 'gravity': the lecture's trick).
  StepT<T> X;  // ^{i-1}_{i}T, this iteration's step (kept in d.R, d.P for the inward pass)
  Vec3T<T> omega = Vec3T<T>::Zero(), omega_dot = Vec3T<T>::Zero(), v_dot = v_dot_0;
  for (int i = 0; i <= last; ++i) {
    const Body& b = model.body(i);
    const auto& P_c = as<T>(b.P_c);
    const auto& I_c = as<T>(b.I_c);
    // The parent's ^{i}ω_{i}, ^{i}ω̇_{i}, ^{i}v̇_{i} (the lecture's i, this body's i-1).
    const Vec3T<T> omega_p = omega, omega_dot_p = omega_dot, v_dot_p = v_dot;
    parent_from_body(b, angle[i], X);
    const auto R = X.R.transpose();  // ^{i+1}_{i}R in the lecture's numbering
    const Vec3T<T>& P = X.p;         // ^{i}P_{i+1}
    const bool revolute = b.type == JointType::revolute;
    const T theta_dot = revolute ? qd(i) : T(0.0), theta_ddot = revolute ? qdd(i) : T(0.0);
    if (i == 0) {  // link 1: its parent, the base, has ω₀ = ω̇₀ = 0, and those terms drop out
      omega = Vec3T<T>(T(0.0), T(0.0), theta_dot);                                     // (1)
      omega_dot = Vec3T<T>(T(0.0), T(0.0), theta_ddot);                                // (2)
      v_dot = R * v_dot_p;                                                             // (3)
    } else {
      const Vec3T<T> R_omega = R * omega_p;
      omega = R_omega + theta_dot * Z;                                                 // (1)
      omega_dot = R * omega_dot_p + cross(R_omega, theta_dot * Z) + theta_ddot * Z;    // (2)
      v_dot = R * (omega_dot_p.cross(P) + omega_p.cross(omega_p.cross(P)) + v_dot_p);  // (3)
    }
    if (!revolute) v_dot = v_dot + T(2.0) * cross(omega, qd(i) * Z) + qdd(i) * Z;      // (3p)
    const Vec3T<T> v_dot_c = omega_dot.cross(P_c) + omega.cross(omega.cross(P_c)) + v_dot;  // (4)
    const Vec3T<T> F = b.m * v_dot_c;                                                  // (5)
    const Vec3T<T> N = I_c * omega_dot + omega.cross(I_c * omega);                     // (6)
    d.R[i] = R, d.P[i] = P, d.omega[i] = omega, d.omega_dot[i] = omega_dot, d.v_dot[i] = v_dot;
    d.v_dot_c[i] = v_dot_c, d.F[i] = F, d.N[i] = N;
  }

  // Inward iterations i : last -> 0 (the lecture's i : 6 -> 1). Beyond the last link is the
  // environment, which the tip pushes with fext: the f, n of "link n+1", in the last link frame,
  // whose pose in {last} is X_link.
  Vec3T<T> f = f_tip, n = n_tip;
  for (int i = last; i >= 0; --i) {
    const Body& b = model.body(i);
    const auto& P_c = as<T>(b.P_c);
    // The step to body i+1 (the outward pass's, which d.R holds transposed), or X_link at the tip.
    const Mat3T<T> R = i < last ? Mat3T<T>(d.R[i + 1].transpose())
                                : Mat3T<T>(as<T>(b.X_link.R));                 // ^{i}_{i+1}R
    const Vec3T<T> P = i < last ? d.P[i + 1] : Vec3T<T>(as<T>(b.X_link.p));    // ^{i}P_{i+1}
    const Vec3T<T> R_f = R * f;  // ^{i}_{i+1}R ^{i+1}f_{i+1}
    f = R_f + d.F[i];                                                            // (7)
    n = d.N[i] + R * n + P_c.cross(d.F[i]) + P.cross(R_f);                       // (8)
    d.tau_rigid(i) = b.type == JointType::revolute ? dot(n, Z) : dot(f, Z);      // (9)
    d.f[i] = f, d.n[i] = n;
  }

  // The toolbox's extras: motor inertia G² Jm q̈ and friction -τ_f = B G² q̇ + |G| Tc.
  d.tau = d.tau_rigid;
  for (int i = 0; i <= last; ++i) {
    const Body& b = model.body(i);
    if (options.motor_inertia) d.tau(i) += b.armature * qdd(i);
    if (options.friction)
      d.tau(i) += b.B_link * qd(i) + (qd(i) > 0 ? b.Tc_pos_link : qd(i) < 0 ? b.Tc_neg_link : 0.0);
  }
  // The base wrench: what the base exerts on link 1 (f, n above), carried into frame {0} as (7)
  // and (8) carry them, moment about the origin of {0}.
  const auto R_0 = d.R[0].transpose();  // ^{0}_{1}R
  const Vec3T<T> f_0 = R_0 * f;
  d.base_wrench << f_0, R_0 * n + d.P[0].cross(f_0);
}

}  // namespace dynlab::newton_euler_detail
