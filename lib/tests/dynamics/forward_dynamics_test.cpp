// fdyn (Boost.Odeint's adaptive Dormand-Prince 5(4) on accel) against the Lagrangian energies:
// without torque or friction the total energy k + u is conserved; the gravity torque holds the
// Puma still. (accel's round trip with rne is tested in equations_of_motion_test.cpp.)
#include <catch2/catch.hpp>

#include "dynlab/dynamics/energy_audit.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/lagrange.hpp"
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
