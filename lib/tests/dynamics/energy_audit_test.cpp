// energy_audit: k, u, drift and scale as their definitions say, on runs whose energies are known;
// and a run with a jump in velocity (what a wrong C would do) fails the audit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dynlab/dynamics/energy_audit.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
/// A "run" through given states, one row each.
FdynResult run_through(const MatX& q, const MatX& qd) {
  FdynResult r;
  r.t = VecX::LinSpaced(q.rows(), 0, 1);
  r.q = q;
  r.qd = qd;
  return r;
}
}  // namespace

TEST_CASE("at rest the audit sees only the potential energy", "[energy_audit]") {
  const Model& two = test::model("twolink");
  MatX q(3, 2);
  q << 0, 0, M_PI / 2, 0, -0.3, 0.4;
  const EnergyAudit a = energy_audit(two, run_through(q, MatX::Zero(3, 2)));
  VecX u(3);
  for (int s = 0; s < 3; ++s) u(s) = lagrange_potential_energy(two, q.row(s).transpose());
  const test::Tolerance tol{1e-12, 1e-12};
  CHECK_CLOSE(a.kinetic, VecX::Zero(3), tol);
  CHECK_CLOSE(a.potential, u, tol);
  CHECK(a.E0 == Approx(u(0)).margin(1e-12).epsilon(1e-12));
  CHECK(a.drift == Approx((u.array() - u(0)).abs().maxCoeff()).margin(1e-12).epsilon(1e-12));
  CHECK(a.scale == Approx(u.maxCoeff() - u.minCoeff()).margin(1e-12).epsilon(1e-12));
  CHECK(a.bound == Approx(energy_drift_allowed * a.scale + energy_rounding_allowed * std::abs(a.E0)).epsilon(1e-12));
  CHECK_FALSE(a.conserved());  // the arm moved between rest states: energy came from somewhere
}

TEST_CASE("a free swing is conserved, the same swing with a kick is not", "[energy_audit]") {
  const Model& two = test::model("twolink");
  FdynOptions free_motion;
  free_motion.dynamics.friction = false;
  free_motion.samples = 41;
  const FdynResult r = fdyn(two, 1.0, *two.robot().configuration("qn"), VecX::Ones(2), nullptr, free_motion);
  const EnergyAudit ok = energy_audit(two, r);
  REQUIRE(ok.scale > 1);
  CHECK(ok.conserved());
  FdynResult kicked = r;
  kicked.qd.bottomRows(10) *= 1.01;  // 2% more kinetic energy from sample 31 on
  const EnergyAudit bad = energy_audit(two, kicked);
  CHECK_FALSE(bad.conserved());
  CHECK(bad.drift > 100 * bad.bound);
}

TEST_CASE("an empty run is refused", "[energy_audit]") {
  CHECK_THROWS_AS(energy_audit(test::model("twolink"), FdynResult{}), std::invalid_argument);
}
