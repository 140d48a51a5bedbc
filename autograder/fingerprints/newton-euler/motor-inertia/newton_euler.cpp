// Mistake fingerprint (motor-inertia): the model answer with one mistake: the toolbox's motor inertia G² Jm q̈ (Body::armature) added to the rigid-body τ.
// Message: Your results match a solution that adds the motor inertia G² Jm q̈ to τ, as the toolbox's rne does: this exercise asks for the rigid-body τᵢ = ⁱnᵢᵀ ⁱẐᵢ of the lecture's iterations, without the armature term.
#include "newton_euler.hpp"

namespace dynlab::exercise {

namespace {
const Vec3 Z(0, 0, 1);  // every frame's z axis is its joint axis
}

void outward_pass(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                  const Vec3& v_dot_0, NewtonEulerTrace& trace) {
  const int n = model.n();
  for (auto* v : {&trace.omega, &trace.omega_dot, &trace.v_dot, &trace.v_dot_c, &trace.F, &trace.N})
    v->assign(static_cast<std::size_t>(n), Vec3::Zero());
  Vec3 omega = Vec3::Zero(), omega_dot = Vec3::Zero(), v_dot = v_dot_0;  // link i (the base first)
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Body& b = model.body(k);
    const Transform X = parent_from_body(b, q(k));
    const Mat3 R = X.R.transpose();  // ^{i+1}_{i}R
    const Vec3& P = X.p;             // ^{i}P_{i+1}
    Vec3 omega_next = R * omega, omega_dot_next = R * omega_dot;
    Vec3 v_dot_next = R * (omega_dot.cross(P) + omega.cross(omega.cross(P)) + v_dot);
    if (b.type == JointType::revolute) {
      omega_next += qd(k) * Z;
      omega_dot_next += (R * omega).cross(qd(k) * Z) + qdd(k) * Z;
    } else {
      v_dot_next += 2 * omega_next.cross(qd(k) * Z) + qdd(k) * Z;
    }
    trace.omega[i] = omega_next;
    trace.omega_dot[i] = omega_dot_next;
    trace.v_dot[i] = v_dot_next;
    trace.v_dot_c[i] = omega_dot_next.cross(b.P_c) + omega_next.cross(omega_next.cross(b.P_c)) + v_dot_next;
    trace.F[i] = b.m * trace.v_dot_c[i];
    trace.N[i] = b.I_c * omega_dot_next + omega_next.cross(b.I_c * omega_next);
    omega = omega_next;
    omega_dot = omega_dot_next;
    v_dot = v_dot_next;
  }
}

void inward_pass(const Model& model, const VecX& q, NewtonEulerTrace& trace) {
  const int n = model.n();
  trace.f.assign(static_cast<std::size_t>(n), Vec3::Zero());
  trace.n.assign(static_cast<std::size_t>(n), Vec3::Zero());
  trace.tau = VecX::Zero(n);
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();  // link i+1's (nothing beyond the tip)
  for (int k = n - 1; k >= 0; --k) {
    const auto i = static_cast<std::size_t>(k);
    Mat3 R = Mat3::Identity();  // ^{i}_{i+1}R
    Vec3 P = Vec3::Zero();      // ^{i}P_{i+1}
    if (k + 1 < n) {
      const Transform X = parent_from_body(model.body(k + 1), q(k + 1));
      R = X.R;
      P = X.p;
    }
    trace.f[i] = R * f_next + trace.F[i];
    trace.n[i] = trace.N[i] + R * n_next + model.body(k).P_c.cross(trace.F[i]) + P.cross(R * f_next);
    trace.tau(k) = model.body(k).type == JointType::revolute ? trace.n[i].dot(Z) : trace.f[i].dot(Z);
    f_next = trace.f[i];
    n_next = trace.n[i];
  }
}

VecX rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& gravity) {
  NewtonEulerTrace trace;
  outward_pass(model, q, qd, qdd, gravity, trace);
  inward_pass(model, q, trace);
  for (int i = 0; i < model.n(); ++i) trace.tau(i) += model.body(i).armature * qdd(i);
  return trace.tau;
}

}  // namespace dynlab::exercise
