#include "dynlab/dynamics/generated_chain.hpp"

#include <catch2/catch.hpp>

#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/model/diagnostics.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("generated chains are valid robots, the same for the same seed", "[generated_chain]") {
  for (int n = 1; n <= 12; ++n) {
    INFO("n = " << n);
    const Robot chain = generated_chain(n, 5);
    CHECK(chain.n() == n);
    for (const Diagnostic& d : validate(chain)) CHECK(d.severity != Severity::error);
    CHECK_NOTHROW(Model(chain));
    CHECK(generated_chain(n, 5).links.back().dyn.m == chain.links.back().dyn.m);
  }
  CHECK(generated_chain(6, 1).links[0].dh.a != generated_chain(6, 2).links[0].dh.a);
  CHECK_THROWS_AS(generated_chain(0, 1), std::invalid_argument);
  CHECK_THROWS_AS(generated_chain(max_joints + 1, 1), std::invalid_argument);
}

TEST_CASE("on every generated chain Newton-Euler and Lagrange give the same torques",
          "[generated_chain]") {
  for (int n = 2; n <= 12; ++n) {
    INFO("n = " << n);
    const Model chain(generated_chain(n, 3));
    const VecX q = test::random_q(chain, 1), qd = test::random_vector(n, 1, 2),
               qdd = test::random_vector(n, 1, 3);
    CHECK_CLOSE(rne(chain, q, qd, qdd), lagrange_inverse_dynamics(chain, q, qd, qdd),
                (test::Tolerance{1e-9, 1e-9}));
  }
}
