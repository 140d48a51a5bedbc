#include "dynlab/dynamics/max_payload.hpp"

#include <catch2/catch.hpp>

#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/model/robot.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {

/// The robot holding a point mass at its tool point: the last link's mass and COM combined with it.
Model holding(const Model& m, double mass) {
  Robot r = m.robot();
  LinkDynamics& dyn = r.links.back().dyn;
  dyn.r = (dyn.m * dyn.r + mass * r.tool.p) / (dyn.m + mass);
  dyn.m += mass;
  return Model(r);
}

}  // namespace

TEST_CASE("the largest payload puts its joint at the bound, as gravload of the loaded arm says",
          "[max_payload]") {
  const Model& puma = test::model("puma560");
  const VecX q = *puma.robot().configuration("qn");
  // Bounds above the arm's own gravity load (3 times |G| plus a margin) so a payload is feasible.
  const VecX tau_max = 3 * gravload(puma, q).cwiseAbs() + VecX::Constant(6, 5.0);
  const TorqueBounds bounds = TorqueBounds::symmetric(tau_max);
  const PayloadLimit limit = max_payload(puma, q, bounds);
  REQUIRE(limit.limiting_joint >= 0);
  REQUIRE(limit.mass > 0);
  // gravload with the mass really hung there (lib's gravity pass, not a Jacobian):
  const VecX tau = gravload(holding(puma, limit.mass), q);
  CHECK_CLOSE(tau, limit.tau, (test::Tolerance{1e-9, 1e-9}));
  const auto j = static_cast<Eigen::Index>(limit.limiting_joint);
  CHECK(std::abs(tau(j)) == Approx(tau_max(j)).epsilon(1e-9));
  for (Eigen::Index i = 0; i < 6; ++i) CHECK(std::abs(tau(i)) <= tau_max(i) * (1 + 1e-9));
  // One percent more breaks the bound.
  const VecX over = gravload(holding(puma, 1.01 * limit.mass), q);
  CHECK(std::abs(over(j)) > tau_max(j));
}

TEST_CASE("max_payload refuses bounds the arm's own weight already breaks", "[max_payload]") {
  const Model& puma = test::model("puma560");
  const VecX q = *puma.robot().configuration("qn");
  CHECK_THROWS_AS(max_payload(puma, q, TorqueBounds::symmetric(VecX::Constant(6, 1.0))),
                  std::invalid_argument);
}
