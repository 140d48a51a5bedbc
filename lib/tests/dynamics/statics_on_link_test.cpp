#include "dynlab/dynamics/statics_on_link.hpp"

#include <catch2/catch.hpp>

#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("a wrench at the tool point of the last link is statics()'s", "[statics_on_link]") {
  for (const char* name : {"puma560", "stanford", "twolink"}) {
    const Model& m = test::model(name);
    const Robot& r = m.robot();
    INFO(name);
    const VecX q = test::random_q(m, 4);
    const Vec6 W = test::random_vector(6, 20, 5);
    CHECK_CLOSE(statics_on_link(m, q, m.n() - 1, r.tool.p, W), statics(m, q, W),
                (test::Tolerance{1e-10, 1e-10}));
  }
}

TEST_CASE("a weight hung on link k is what gravload gains from that mass", "[statics_on_link]") {
  // A point mass δ at P on link k: gravity's torque is linear in m r, so gravload of the arm with
  // the mass added minus gravload without it is the weight's torque — lib's gravity pass, not a
  // Jacobian. The weight acts downwards; the base's upward acceleration is the robot's gravity.
  const Model& puma = test::model("puma560");
  const VecX q = test::random_q(puma, 8);
  const double delta = 3.0;
  for (int k = 0; k < puma.n(); ++k) {
    INFO("link " << k + 1);
    const Vec3 P = test::random_vector(3, 0.3, 10 + static_cast<unsigned>(k));
    Robot heavier = puma.robot();
    LinkDynamics& dyn = heavier.links[static_cast<std::size_t>(k)].dyn;
    dyn.r = (dyn.m * dyn.r + delta * P) / (dyn.m + delta);
    dyn.m += delta;
    const VecX gained = gravload(Model(heavier), q) - gravload(puma, q);
    Vec6 weight = Vec6::Zero();
    weight.head<3>() = -delta * puma.robot().gravity;
    // Holding the weight takes the torque that balances it: minus τ = J_Pᵀ F_weight.
    CHECK_CLOSE(gained, -statics_on_link(puma, q, k, P, weight), (test::Tolerance{1e-9, 1e-9}));
    // And it loads joints 1..k only.
    const VecX tau = statics_on_link(puma, q, k, P, weight);
    for (int j = k + 1; j < puma.n(); ++j) CHECK(tau(j) == 0);
  }
}

TEST_CASE("statics_on_link refuses a link out of range", "[statics_on_link]") {
  const Model& puma = test::model("puma560");
  const VecX q = VecX::Zero(6);
  CHECK_THROWS_AS(statics_on_link(puma, q, 6, Vec3::Zero(), Vec6::Zero()), std::invalid_argument);
  CHECK_THROWS_AS(statics_on_link(puma, q, -1, Vec3::Zero(), Vec6::Zero()), std::invalid_argument);
  CHECK_THROWS_AS(statics_on_link(puma, VecX::Zero(5), 0, Vec3::Zero(), Vec6::Zero()),
                  std::invalid_argument);
}
