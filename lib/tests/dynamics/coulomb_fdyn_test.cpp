// fdyn with the toolbox's Coulomb friction: the regularised step (regularised_friction.hpp), the
// work budget that refuses the exact step, the stop event, and a comparison with the exact
// stick-slip solution of the discontinuous model where one exists in closed form.
#include <catch2/catch.hpp>
#include <cmath>

#include "dynlab/dynamics/energy_audit.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/regularised_friction.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
const Model& puma() { return test::model("puma560"); }
VecX qz() { return *puma().robot().configuration("qz"); }
}  // namespace

TEST_CASE("regularised friction is the toolbox's beyond the velocity scale, a line within it",
          "[forward_dynamics][coulomb]") {
  const double vs = 1e-3;
  const Body& b = puma().body(1);
  REQUIRE(b.Tc_pos_link > 0);
  for (double qd : {-2.0, -vs, vs, 0.3})
    CHECK(joint_friction_regularised(b, qd, vs) == Approx(joint_friction(b, qd)).epsilon(1e-14));
  CHECK(joint_friction_regularised(b, 0.5 * vs, vs) ==
        Approx(-(b.B_link * 0.5 * vs + 0.5 * b.Tc_pos_link)).epsilon(1e-14));
  CHECK(joint_friction_regularised(b, -0.25 * vs, vs) ==
        Approx(-(-b.B_link * 0.25 * vs + 0.25 * b.Tc_neg_link)).epsilon(1e-14));
  CHECK(joint_friction_regularised(b, 0.0, vs) == 0.0);
  CHECK(joint_friction_regularised(b, 1e-5, 0.0) == joint_friction(b, 1e-5));  // v_s = 0: the step
  CHECK_THROWS_AS(friction_regularised(puma(), VecX::Zero(6), -1.0), std::invalid_argument);
  CHECK_THROWS_AS(friction_regularised(puma(), VecX::Zero(6), NAN), std::invalid_argument);
}

TEST_CASE("fdyn with the exact Coulomb step is refused at its work budget, not left to hang",
          "[forward_dynamics][coulomb]") {
  // From qz the stuck joints' Coulomb torque flips sign at q̇ = 0 at every trial step: dopri5's
  // step size collapses (session 7: 2 s of fall did not finish in 100 s). Measured: 200000
  // evaluations of q̈ reach t = 7 µs; the regularised model (v_s = 1e-3 rad/s) needs 42721 for
  // the whole 2 s, its step limited by the slope Tc / v_s (stiff, but finite).
  FdynOptions o;
  o.samples = 3;
  o.max_evaluations = 200000;
  CHECK_THROWS_AS(fdyn(puma(), 2.0, qz(), VecX::Zero(6), nullptr, o), FdynBudgetExceeded);
  o.coulomb_velocity = 1e-3;
  const FdynResult r = fdyn(puma(), 2.0, qz(), VecX::Zero(6), nullptr, o);
  INFO("evaluations with v_s = 1e-3 rad/s: " << r.evaluations);
  CHECK(r.evaluations < o.max_evaluations / 2);
  CHECK(r.t(r.t.size() - 1) == 2.0);
}

TEST_CASE("a spinning waist stops as the exact stick-slip solution says, within the velocity scale",
          "[forward_dynamics][coulomb]") {
  // Gravity off, the Puma at qz, only the waist (joint 1) turning at 1 rad/s. The other joints
  // start at rest and the exact model holds them stuck (their centrifugal torques are below their
  // Coulomb torques), so M₁₁ = m stays constant and joint 1 obeys m q̈ = −b q̇ − c (b = B G², c =
  // |G| Tc+): q̇(t) = (q̇₀ + c/b) e^{−bt/m} − c/b until it sticks at t* = (m/b) ln(1 + b q̇₀/c),
  // having turned q* = (m/b)(q̇₀ + c/b)(1 − e^{−bt*/m}) − (c/b) t*. The regularised model differs only
  // while |q̇| < v_s: joint 1 then coasts at most v_s · m / (c / v_s) further, and the stuck joints
  // creep below v_s, which changes m by O(v_s T). Bound: 10 v_s on the angle, 10 v_s·m/c + 1e-6 s
  // on the time the joint stops (|q̇₁| < v_s); the wrong sign of Tc or a missing b is order one.
  const Model& m6 = puma();
  const double vs = 1e-3, qd0 = 1.0, T = 3.0;
  RneOptions no_gravity;
  no_gravity.gravity = Vec3::Zero();
  const double m = inertia(m6, qz())(0, 0);
  const double b = m6.body(0).B_link, c = m6.body(0).Tc_pos_link;
  const double t_star = (m / b) * std::log(1 + b * qd0 / c);
  const double q_star = (m / b) * (qd0 + c / b) * (1 - std::exp(-b * t_star / m)) - c / b * t_star;
  REQUIRE(t_star < T);
  FdynOptions o;
  o.dynamics = no_gravity;
  o.coulomb_velocity = vs;
  o.samples = 3001;  // 1 ms
  VecX qd_start = VecX::Zero(6);
  qd_start(0) = qd0;
  const FdynResult r = fdyn(m6, T, qz(), qd_start, nullptr, o);
  Eigen::Index stuck = 0;
  while (stuck < r.t.size() && std::abs(r.qd(stuck, 0)) >= vs) ++stuck;
  REQUIRE(stuck < r.t.size());
  const double q_end = r.q(r.t.size() - 1, 0) - qz()(0);
  INFO("t* " << t_star << " s, fdyn " << r.t(stuck) << " s; q* " << q_star << " rad, fdyn " << q_end);
  CHECK(std::abs(r.t(stuck) - t_star) <= 10 * vs * m / c + 1e-3);  // + the 1 ms sampling
  CHECK(std::abs(q_end - q_star) <= 10 * vs);
  for (int j = 1; j < 6; ++j) {  // the stuck joints creep below v_s: the exact model's rest
    INFO("joint " << j + 1);
    CHECK(r.qd.col(j).cwiseAbs().maxCoeff() < vs);
  }
}

TEST_CASE("with Coulomb friction the energy lost is the work of friction, E(t) = E0 + W(t)",
          "[forward_dynamics][coulomb][friction]") {
  // W is integrated with the state (dW/dt = q̇ᵀ τ_f), so the audit checks that the τ_f which moves
  // the arm is the one whose work is counted, and M, C and G against the Lagrangian energies. The
  // bound is energy_audit's (1e-6 of the energy traded, now including |W|); a friction term left
  // out of W, or counted twice in q̈, breaks it at order one (W is tens of joules).
  FdynOptions o;
  o.coulomb_velocity = 1e-3;
  o.samples = 201;
  const FdynResult r = fdyn(puma(), 2.0, qz(), VecX::Zero(6), nullptr, o);
  const EnergyAudit a = energy_audit(puma(), r);
  const double W = r.friction_work(r.t.size() - 1);
  INFO("W(T) " << W << " J, drift " << a.drift << " J, bound " << a.bound << " J");
  REQUIRE(W < -1);
  CHECK((r.friction_work.array() <= 1e-12).all());  // friction never gives energy back
  CHECK(a.conserved());
}

TEST_CASE("fdyn's stop event ends the run where the condition crosses zero",
          "[forward_dynamics][coulomb]") {
  // The shoulder falls from qz; stop when q₂ has turned by 0.5 rad. The event is bisected on the
  // dense output to 1e-9 s, so q₂ is within |q̇₂| · 1e-9 of the threshold (plus the dense output's
  // interpolation error, ~ the tolerances): bound 1e-7 rad.
  FdynOptions o;
  o.coulomb_velocity = 1e-3;
  o.samples = 101;
  const double q2_0 = qz()(1);
  o.stop = [&](double, const VecX& q, const VecX&) { return 0.5 - std::abs(q(1) - q2_0); };
  const FdynResult r = fdyn(puma(), 2.0, qz(), VecX::Zero(6), nullptr, o);
  REQUIRE(r.stopped);
  const Eigen::Index last = r.t.size() - 1;
  INFO("event at t = " << r.t(last) << " s after " << last << " samples");
  CHECK(r.t(last) < 2.0);
  CHECK(r.t(last) > r.t(last - 1));
  CHECK(std::abs(std::abs(r.q(last, 1) - q2_0) - 0.5) < 1e-7);
  for (Eigen::Index s = 0; s < last; ++s) CHECK(std::abs(r.q(s, 1) - q2_0) < 0.5);
  o.stop = [](double, const VecX&, const VecX&) { return 0.0; };
  CHECK_THROWS_AS(fdyn(puma(), 2.0, qz(), VecX::Zero(6), nullptr, o), std::invalid_argument);
}
