// Lecture: "Langangian Formulation of Manipulator Dynamics" — L = k - u, the Euler-Lagrange
// equation, and from them M(q), C(q, q̇), G(q) of "Rigid-Body Equations of Motions", with exact
// derivatives by forward-mode automatic differentiation through lagrange_kinematics.
#include "dynlab/dynamics/lagrange.hpp"

#include "dynlab/kinematics/fkine.hpp"  // check_size only
#include "lagrange_terms.hpp"

namespace dynlab {

using namespace lagrange_detail;

namespace {

/// k(q, q̇) = Σ_i ½ m_i v_Cᵀ v_C + ½ ω_iᵀ (R_i I_{C_i} R_iᵀ) ω_i (+ ½ Σ G²Jm q̇ᵢ²), from the
/// velocities of the outward propagation. Per link into k_link, the motor part into k_motor.
template <class T>
T kinetic_t(const Model& model, const BodyPosesT<T>& poses, const JointVecT<T>& qd,
            const T& zero, bool motor_inertia, not_deduced_t<JointVecT<T>>* k_link,
            not_deduced_t<T>* k_motor) {
  BodyVelocitiesT<T> vel;
  body_velocities(poses, model, qd, zero, vel);
  T k = zero, motor = zero;
  if (k_link) k_link->resize(model.n());
  for (int i = 0; i < model.n(); ++i) {
    const Body& body = model.body(i);
    const auto j = static_cast<std::size_t>(i);
    const Vec3T<T>& v = vel.v_c[j];
    const Vec3T<T>& w = vel.omega[j];
    const Vec3T<T> I_w = poses.R[j] * (lift_mat(body.I_c, zero) * (poses.R[j].transpose() * w));
    const T translational = v.dot(v) * (0.5 * body.m);  // ½ m v_Cᵀ v_C
    const T rotational = w.dot(I_w) * 0.5;              // ½ ωᵀ R I Rᵀ ω
    const T k_i = translational + rotational;
    if (k_link) (*k_link)(i) = k_i;
    k = k + k_i;
    if (motor_inertia) motor = motor + qd(i) * qd(i) * (0.5 * body.armature);  // ½ G²Jm q̇²
  }
  if (k_motor) *k_motor = motor;
  return k + motor;
}

// --- Seeding and reading the automatic differentiation -------------------------------------

/// q as AdQ scalars with ∂/∂q seeds: q_i carries the unit vector e_i.
JointVecT<AdQ> seed_q(const VecX& q) {
  const int n = static_cast<int>(q.size());
  JointVecT<AdQ> out(n);
  for (int i = 0; i < n; ++i) out(i) = AdQ(q(i), DerQ::Unit(n, i));
  return out;
}

AdQ zero_q(int n) { return AdQ(0.0, DerQ::Zero(n)); }

JointVecT<double> plain(const VecX& x) { return JointVecT<double>(x); }

void check_state(const Model& model, const VecX& q, const VecX& qd) {
  check_size(model, q, "q");
  check_size(model, qd, "qd");
}

}  // namespace

// --- Energies -----------------------------------------------------------------------------

LagrangeEnergies lagrange_energies(const Model& model, const VecX& q, const VecX& qd,
                                   const LagrangeOptions& options) {
  check_state(model, q, qd);
  BodyPosesT<double> poses;
  body_poses(model, plain(q), 0.0, poses);
  JointVecT<double> k_link, u_link;
  LagrangeEnergies out;
  out.kinetic = kinetic_t(model, poses, plain(qd), 0.0, options.motor_inertia, &k_link,
                          &out.k_motor);                                           // k(q, q̇)
  out.potential = potential_t(model, poses, 0.0, options.gravity, &u_link);      // u(q)
  out.lagrangian = out.kinetic - out.potential;                                   // L = k - u
  out.k_link = k_link;
  out.u_link = u_link;
  return out;
}

double lagrange_kinetic_energy(const Model& model, const VecX& q, const VecX& qd,
                               const LagrangeOptions& options) {
  return lagrange_energies(model, q, qd, options).kinetic;
}

double lagrange_potential_energy(const Model& model, const VecX& q, const LagrangeOptions& options) {
  check_size(model, q, "q");
  BodyPosesT<double> poses;
  body_poses(model, plain(q), 0.0, poses);
  return potential_t(model, poses, 0.0, options.gravity, nullptr);
}

double lagrange_kinetic_energy_rate(const Model& model, const VecX& q, const VecX& qd,
                                    const VecX& qdd, const LagrangeOptions& options) {
  check_state(model, q, qd);
  check_size(model, qdd, "qdd");
  // One derivative direction, time: q' = q̇, q̇' = q̈, so k' = dk/dt.
  const int n = model.n();
  JointVecT<AdQ> q_t(n), qd_t(n);
  for (int i = 0; i < n; ++i) {
    q_t(i) = AdQ(q(i), DerQ::Constant(1, qd(i)));
    qd_t(i) = AdQ(qd(i), DerQ::Constant(1, qdd(i)));
  }
  const AdQ zero(0.0, DerQ::Zero(1));
  BodyPosesT<AdQ> poses;
  body_poses(model, q_t, zero, poses);
  const AdQ k = kinetic_t(model, poses, qd_t, zero, options.motor_inertia, nullptr, nullptr);
  return k.derivatives()(0);
}

// --- M, C, G --------------------------------------------------------------------------------

MatX lagrange_inertia(const Model& model, const VecX& q, const LagrangeOptions& options) {
  check_size(model, q, "q");
  BodyPosesT<double> poses;
  body_poses(model, plain(q), 0.0, poses);
  JointMatT<double> M;
  inertia_t(model, poses, 0.0, options.motor_inertia, M);
  return M;
}

void lagrange_terms(const Model& model, const VecX& q, const VecX& qd,
                    const LagrangeOptions& options, LagrangeTerms& out) {
  check_state(model, q, qd);
  lagrange_terms_t<double>(model, q, qd, options, out);  // lagrange_terms.hpp
}

LagrangeTerms lagrange_terms(const Model& model, const VecX& q, const VecX& qd,
                             const LagrangeOptions& options) {
  LagrangeTerms out;
  lagrange_terms(model, q, qd, options, out);
  return out;
}

MatX lagrange_coriolis(const Model& model, const VecX& q, const VecX& qd,
                       const LagrangeOptions& options) {
  return lagrange_terms(model, q, qd, options).C;
}

VecX lagrange_gravity(const Model& model, const VecX& q, const LagrangeOptions& options) {
  check_size(model, q, "q");
  const int n = model.n();
  const AdQ zero = zero_q(n);
  BodyPosesT<AdQ> poses;
  body_poses(model, seed_q(q), zero, poses);
  const AdQ u = potential_t(model, poses, zero, options.gravity, nullptr);
  return u.derivatives().head(n);  // G = ∂u/∂q
}

// --- Inverse dynamics -----------------------------------------------------------------------

VecX lagrange_inverse_dynamics(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                               const LagrangeOptions& options) {
  check_size(model, qdd, "qdd");
  const LagrangeTerms terms = lagrange_terms(model, q, qd, options);
  return lagrange_tau_t(terms, qd, qdd);  // τ = M q̈ + C q̇ + G
}

EulerLagrangeTerms euler_lagrange_terms(const Model& model, const VecX& q, const VecX& qd,
                                        const VecX& qdd, const LagrangeOptions& options) {
  check_state(model, q, qd);
  check_size(model, qdd, "qdd");
  const int n = model.n();
  // L(q, q̇) with 2n derivatives: entries 0..n-1 are ∂/∂q, n..2n-1 are ∂/∂q̇.
  JointVecT<AdQQd> q_ad(n), qd_ad(n);
  for (int i = 0; i < n; ++i) {
    q_ad(i) = AdQQd(q(i), DerQQd::Unit(2 * n, i));
    qd_ad(i) = AdQQd(qd(i), DerQQd::Unit(2 * n, n + i));
  }
  const AdQQd zero(0.0, DerQQd::Zero(2 * n));
  BodyPosesT<AdQQd> poses;
  body_poses(model, q_ad, zero, poses);
  const AdQQd k = kinetic_t(model, poses, qd_ad, zero, options.motor_inertia, nullptr, nullptr);
  const AdQQd u = potential_t(model, poses, zero, options.gravity, nullptr);
  const AdQQd L = k - u;  // L = k - u

  EulerLagrangeTerms out;
  out.dL_dq = L.derivatives().head(n);           // ∂L/∂q
  out.dL_dqd = L.derivatives().segment(n, n);    // ∂L/∂q̇
  const LagrangeTerms terms = lagrange_terms(model, q, qd, options);
  out.ddt_dL_dqd = terms.M * qdd + terms.M_dot * qd;  // d/dt (M q̇) = M q̈ + Ṁ q̇
  out.tau = out.ddt_dL_dqd - out.dL_dq;               // d/dt ∂L/∂q̇ - ∂L/∂q = τ
  return out;
}

}  // namespace dynlab
