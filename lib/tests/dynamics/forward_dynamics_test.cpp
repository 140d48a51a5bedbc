// fdyn (Boost.Odeint's adaptive Dormand-Prince 5(4) on accel) against the Lagrangian energies:
// without torque or friction the total energy k + u is conserved; the gravity torque holds the
// Puma still; with viscous friction (the falling arm) the energy lost is the friction's work and
// Lagrange's equation holds at every sample. (accel's round trip with rne is tested in equations_of_motion_test.cpp.)
#include <catch2/catch.hpp>

#include "dynlab/dynamics/energy_audit.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/model/nofriction.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
VecX qn(const char* name) { return *test::robot(name).configuration("qn"); }

FdynOptions free_motion() {
  FdynOptions o;
  o.dynamics.friction = false;  // friction dissipates energy; gravity stays on
  o.abs_tol = 1e-10;
  o.rel_tol = 1e-10;
  o.samples = 41;
  return o;
}
}  // namespace

TEST_CASE("fdyn with tau = 0 and no friction conserves k + u", "[forward_dynamics]") {
  // Bound: dopri5 keeps each step's local error below abs_tol + rel_tol |x| = 1e-10 per state
  // component. The exact flow conserves E = k + u, so a local error only moves the state to a
  // neighbouring orbit whose energy differs by about |∂E/∂x| 1e-10; these errors add up over the
  // few hundred steps of 2 s rather than grow: measured, 2e-9 J of 55 J (twolink) and 2e-8 J of
  // 128 J (Puma), about 1e-10 of the energy exchanged. We allow 1e-6 of that scale (max k over the
  // motion plus the range of u): a margin of 10^4 for other platforms and step sequences, while a
  // wrong term in M, C or G, or an energy without the armature, would break it at order 1
  // (energy_audit's bound, tested on its own in energy_audit_test.cpp).
  for (const char* name : {"twolink", "puma560"}) {
    INFO(name);
    const Model& m = test::model(name);
    const VecX q0 = qn(name);
    const VecX qd0 = test::random_vector(m.n(), 1, 5);
    const FdynResult r = fdyn(m, 2.0, q0, qd0, nullptr, free_motion());
    const EnergyAudit a = energy_audit(m, r);
    INFO("scale " << a.scale << " J, largest drift " << a.drift << " J, bound " << a.bound << " J");
    REQUIRE(a.scale > 1);  // the arm really moves: energy is exchanged between k and u
    CHECK(a.conserved());
  }
}

TEST_CASE("fdyn with the gravity torque keeps the Puma still at qn", "[forward_dynamics]") {
  // tau = G(qn) from the Lagrangian code, q̈ from Newton-Euler and the CRBA: they agree to ~1e-15,
  // so the residual acceleration ~1e-15 grows at most by exp(t / 0.2 s) (the arm's unstable
  // pendulum time constant) to ~1e-11 over 1 s. Friction is off: its Coulomb step at q̇ = 0 would
  // only make the integrator chatter around the rest state.
  const Model& puma = test::model("puma560");
  const VecX q0 = qn("puma560");
  const VecX tau = lagrange_gravity(puma, q0);
  const FdynResult r = fdyn(puma, 1.0, q0, VecX::Zero(6),
                            [&](double, const VecX&, const VecX&) { return tau; }, free_motion());
  CHECK_CLOSE(r.q, q0.transpose().replicate(r.t.size(), 1), (test::Tolerance{1e-9, 0}));
  CHECK_CLOSE(r.qd, MatX::Zero(r.t.size(), 6), (test::Tolerance{1e-9, 0}));
}

namespace {
/// The falling arm of the motion figures, run finely: the Puma without Coulomb friction, released
/// at rest from qz for 2 s.
struct Fall {
  Model model;
  FdynResult run;
};
const Fall& fine_fall() {
  static const Fall fall = [] {
    Fall f{Model(nofriction(test::robot("puma560"))), {}};
    FdynOptions o;  // viscous friction and gravity on, tolerances 1e-10
    o.samples = 2001;  // h = 1 ms: Simpson's and the central difference's steps below
    f.run = fdyn(f.model, 2.0, *f.model.robot().configuration("qz"),
                 VecX::Zero(f.model.n()), nullptr, o);
    return f;
  }();
  return fall;
}
}  // namespace

TEST_CASE("the falling arm loses to viscous friction exactly the work it does, E(t) = E0 + W(t)",
          "[forward_dynamics][friction]") {
  // W(t) = ∫ q̇ᵀ τ_f dt (τ_f = friction(q̇) ≤ 0 against the motion), by Simpson's rule on the 1 ms
  // samples: its error h⁴/180 · T · max|P''''| stays below 1e-6 J here; the integrator's error
  // is the 1e-8 J of the free swing above. The bound, 1e-6 of the energy traded plus 1e-12 |E0|
  // (energy_audit's): measured 2e-9 J of a 7e-5 J bound; a friction term missing from fdyn or counted
  // twice breaks it at order one (W is several joules).
  const Fall& f = fine_fall();
  const EnergyAudit a = energy_audit(f.model, f.run);
  const Eigen::Index last = f.run.t.size() - 1;
  const double h = f.run.t(1) - f.run.t(0);
  VecX power(last + 1);
  for (Eigen::Index s = 0; s <= last; ++s) {
    const VecX qd = f.run.qd.row(s).transpose();
    power(s) = qd.dot(friction(f.model, qd));  // P = q̇ᵀ τ_f
  }
  REQUIRE(last % 2 == 0);
  double W = power(0) + power(last);
  for (Eigen::Index s = 1; s < last; ++s) W += (s % 2 ? 4 : 2) * power(s);
  W *= h / 3;
  const double E_end = a.kinetic(last) + a.potential(last);
  INFO("E0 " << a.E0 << " J, E(T) " << E_end << " J, W " << W << " J, bound " << a.bound << " J");
  REQUIRE(W < -1);  // friction really takes energy out
  CHECK(std::abs(E_end - (a.E0 + W)) <= a.bound);
}

TEST_CASE("along the fall, Lagrange's M q̈ + C q̇ + G − τ_f is zero (τ = 0)",
          "[forward_dynamics][friction]") {
  // fdyn solves Newton-Euler's M and bias; the residual uses lib's Lagrangian M, C and G, built
  // independently. q̈ is the central difference of fdyn's q̇ at 1 ms: error h²/6 · |q⁗|, about
  // 1e-5 rad/s² here, times |M| ≲ 5 kg·m²: ~1e-4 N·m against gravity torques of tens of N·m.
  // Bound: 1e-3 N·m + 1e-5 max|G| per joint; a wrong M, C or G term is order one.
  const Fall& f = fine_fall();
  const double h = f.run.t(1) - f.run.t(0);
  for (Eigen::Index s = 1; s + 1 < f.run.t.size(); s += 100) {
    INFO("t = " << f.run.t(s) << " s");
    const VecX q = f.run.q.row(s).transpose(), qd = f.run.qd.row(s).transpose();
    const VecX qdd = (f.run.qd.row(s + 1) - f.run.qd.row(s - 1)).transpose() / (2 * h);
    const VecX G = lagrange_gravity(f.model, q);
    const VecX residual = lagrange_inertia(f.model, q) * qdd + lagrange_coriolis(f.model, q, qd) * qd +
                          G - friction(f.model, qd);
    CHECK_CLOSE(residual, VecX::Zero(6), (test::Tolerance{1e-3 + 1e-5 * G.cwiseAbs().maxCoeff(), 0}));
  }
}
