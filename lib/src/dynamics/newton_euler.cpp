// Lecture: "Iterative Newton-Euler Dynamic Formulation". One line per equation, numbered (1)-(9)
// as newton_euler.hpp lists them; index i here is the lecture's i+1 (link i+1 is body i, frame
// {i}). Each iteration works in locals and then writes them to the workspace d, which a lesson
// prints (d.omega[i], d.F[i], ...). Ẑ, θ̇ Ẑ and a × θ̇ Ẑ are z_hat.hpp's: only z is nonzero.
#include "dynlab/dynamics/newton_euler.hpp"

#include <stdexcept>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/parent_from_body.hpp"
#include "z_hat.hpp"

namespace dynlab {

namespace {

/// Throws as check_size() does unless q, qd, qdd all have n values, all finite. One pass; the
/// messages come from check_size(), called only when something is wrong.
void check_inputs(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd) {
  const int dof = model.n();
  if (q.size() == dof && qd.size() == dof && qdd.size() == dof) {
    double nan_if_any = 0;  // x * 0 is ±0 for a finite x, NaN for NaN or infinity
    for (int i = 0; i < dof; ++i) nan_if_any += q(i) * 0.0 + qd(i) * 0.0 + qdd(i) * 0.0;
    if (nan_if_any == 0) return;
  }
  check_size(model, q, "q");
  check_size(model, qd, "qd");
  check_size(model, qdd, "qdd");
}

}  // namespace

void rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options, NewtonEulerData& d) {
  check_inputs(model, q, qd, qdd);
  if (!options.fext.allFinite() || (options.gravity && !options.gravity->allFinite()))
    throw std::invalid_argument("fext or gravity has a non-finite value");
  const int last = model.n() - 1;
  d.dof = model.n();
  d.tau.resize(d.dof);
  d.tau_rigid.resize(d.dof);
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);

  // Outward iterations i : 0 -> last (the lecture's i : 0 -> 5). Link 1's parent is the base, at
  // rest (ω₀ = ω̇₀ = 0) and accelerating upward at g (⁰v̇₀ = 'gravity': the lecture's trick).
  const Vec3 v_dot_0 =
      options.gravity ? Vec3(model.base().R.transpose() * *options.gravity) : model.gravity_base();
  Transform X;  // ^{i-1}_{i}T, this iteration's step (kept in d.R, d.P for the inward pass)
  Vec3 omega = Vec3::Zero(), omega_dot = Vec3::Zero(), v_dot = v_dot_0;
  for (int i = 0; i <= last; ++i) {
    const Body& b = model.body(i);
    // The parent's ^{i}ω_{i}, ^{i}ω̇_{i}, ^{i}v̇_{i} (the lecture's i, this body's i-1).
    const Vec3 omega_p = omega, omega_dot_p = omega_dot, v_dot_p = v_dot;
    parent_from_body(b, angle[i], X);
    const auto R = X.R.transpose();  // ^{i+1}_{i}R in the lecture's numbering
    const Vec3& P = X.p;             // ^{i}P_{i+1}
    const bool revolute = b.type == JointType::revolute;
    const double theta_dot = revolute ? qd(i) : 0.0, theta_ddot = revolute ? qdd(i) : 0.0;
    if (i == 0) {  // link 1: its parent, the base, has ω₀ = ω̇₀ = 0, and those terms drop out
      omega = Vec3(0.0, 0.0, theta_dot);                                               // (1)
      omega_dot = Vec3(0.0, 0.0, theta_ddot);                                          // (2)
      v_dot = R * v_dot_p;                                                             // (3)
    } else {
      const Vec3 R_omega = R * omega_p;
      omega = R_omega + theta_dot * Z;                                                 // (1)
      omega_dot = R * omega_dot_p + cross(R_omega, theta_dot * Z) + theta_ddot * Z;    // (2)
      v_dot = R * (omega_dot_p.cross(P) + omega_p.cross(omega_p.cross(P)) + v_dot_p);  // (3)
    }
    if (!revolute) v_dot = v_dot + 2 * cross(omega, qd(i) * Z) + qdd(i) * Z;           // (3p)
    const Vec3 v_dot_c = omega_dot.cross(b.P_c) + omega.cross(omega.cross(b.P_c)) + v_dot;  // (4)
    const Vec3 F = b.m * v_dot_c;                                                      // (5)
    const Vec3 N = b.I_c * omega_dot + omega.cross(b.I_c * omega);                     // (6)
    d.R[i] = R, d.P[i] = P, d.omega[i] = omega, d.omega_dot[i] = omega_dot, d.v_dot[i] = v_dot;
    d.v_dot_c[i] = v_dot_c, d.F[i] = F, d.N[i] = N;
  }

  // Inward iterations i : last -> 0 (the lecture's i : 6 -> 1). Beyond the last link is the
  // environment, which the tip pushes with fext: the f, n of "link n+1", in the last link frame,
  // whose pose in {last} is X_link.
  Vec3 f = options.fext.head<3>(), n = options.fext.tail<3>();
  for (int i = last; i >= 0; --i) {
    const Body& b = model.body(i);
    // The step to body i+1 (the outward pass's, which d.R holds transposed), or X_link at the tip.
    const Mat3 R = i < last ? Mat3(d.R[i + 1].transpose()) : b.X_link.R;  // ^{i}_{i+1}R
    const Vec3 P = i < last ? d.P[i + 1] : b.X_link.p;                     // ^{i}P_{i+1}
    const Vec3 R_f = R * f;          // ^{i}_{i+1}R ^{i+1}f_{i+1}
    f = R_f + d.F[i];                                                            // (7)
    n = d.N[i] + R * n + b.P_c.cross(d.F[i]) + P.cross(R_f);                     // (8)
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
  const Vec3 f_0 = R_0 * f;
  d.base_wrench << f_0, R_0 * n + d.P[0].cross(f_0);
}

VecX rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options) {
  NewtonEulerData data;
  rne(model, q, qd, qdd, options, data);
  return data.tau;
}

MatX rne_trajectory(const Model& model, const MatX& q, const MatX& qd, const MatX& qdd,
                    const RneOptions& options, MatX* base_wrenches) {
  if (q.cols() != model.n() || qd.rows() != q.rows() || qd.cols() != q.cols() ||
      qdd.rows() != q.rows() || qdd.cols() != q.cols())
    throw std::invalid_argument("rne: q, qd and qdd must all be M x n with n = " +
                                std::to_string(model.n()));
  MatX tau(q.rows(), model.n());
  if (base_wrenches) base_wrenches->resize(q.rows(), 6);
  NewtonEulerData data;
  VecX qi(model.n()), qdi(model.n()), qddi(model.n());
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    qi = q.row(k).transpose();
    qdi = qd.row(k).transpose();
    qddi = qdd.row(k).transpose();
    rne(model, qi, qdi, qddi, options, data);
    tau.row(k) = data.tau.transpose();
    if (base_wrenches) base_wrenches->row(k) = data.base_wrench.transpose();
  }
  return tau;
}

}  // namespace dynlab
