#include "dynlab/dynamics/op_count.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include "dynlab/dynamics/generated_chain.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {

std::vector<long long> totals(const std::vector<OpCountRow>& rows, bool lagrange) {
  std::vector<long long> out;
  for (const OpCountRow& r : rows) out.push_back(lagrange ? r.lagrange.total() : r.newton_euler.total());
  return out;
}

std::vector<int> ns(const std::vector<OpCountRow>& rows) {
  std::vector<int> out;
  for (const OpCountRow& r : rows) out.push_back(r.n);
  return out;
}

}  // namespace

TEST_CASE("the counted runs compute the torques rne and Lagrange compute, which agree",
          "[op_count]") {
  RneOptions no_friction;
  no_friction.friction = false;
  for (int n = 2; n <= 12; ++n) {
    INFO("n = " << n);
    const Model chain(generated_chain(n, 3));
    const VecX q = test::random_q(chain, 1), qd = test::random_vector(n, 1, 2),
               qdd = test::random_vector(n, 1, 3);
    VecX tau_ne, tau_lagrange;
    rne_op_count(chain, q, qd, qdd, &tau_ne);
    lagrange_op_count(chain, q, qd, qdd, &tau_lagrange);
    const VecX ne = rne(chain, q, qd, qdd, no_friction);
    CHECK_CLOSE(tau_ne, ne, (test::Tolerance{1e-12, 1e-12}));
    CHECK_CLOSE(tau_lagrange, lagrange_inverse_dynamics(chain, q, qd, qdd),
                (test::Tolerance{1e-12, 1e-12}));
    CHECK_CLOSE(tau_lagrange, ne, (test::Tolerance{1e-9, 1e-9}));
  }
}

TEST_CASE("the counts depend on n only, not on the state", "[op_count]") {
  const Model chain(generated_chain(7, 2));
  const VecX a = VecX::Constant(7, 0.3), b = test::random_vector(7, 2, 9);
  CHECK(rne_op_count(chain, a, a, a).total() == rne_op_count(chain, b, b, b).total());
  CHECK(lagrange_op_count(chain, a, a, a).total() == lagrange_op_count(chain, b, b, b).total());
}

// The count of one revolute link i > 0 (not the first, whose parent is the base), derived by
// hand from newton_euler_passes.hpp, with a 3x3 times 3-vector product = 9 mul + 6 add and a cross
// product = 6 mul + 3 add (a sign flip is free):
//   θ = q + offset                      0 mul   1 add   2 trig (cos, sin)
//   step R: two columns c A0 + s A1     12      6
//   (1) R ω + θ̇ Ẑ                        9       6 + 1
//   (2) R ω̇ + (Rω) × θ̇ Ẑ + θ̈ Ẑ            9 + 2   6 + 3 + 1
//   (3) R (ω̇ × P + ω × (ω × P) + v̇)     9 + 18  6 + 9 + 6
//   (4) ω̇ × P_C + ω × (ω × P_C) + v̇     18      9 + 6
//   (5) m v̇_C                            3       0
//   (6) I ω̇ + ω × (I ω)                  9 + 9 + 6  6 + 6 + 3 + 3
//   (7) R f + F                          9       6 + 3
//   (8) N + R n + P_C × F + P × R f       9 + 12  6 + 6 + 9
//   armature G²Jm q̈ added to τ           1       1
// total                                  135     109     2
TEST_CASE("Newton-Euler's count grows by the hand-derived per-link count: exactly O(n)",
          "[op_count]") {
  const std::vector<OpCountRow> rows = ne_lagrange_op_counts(2, 12);
  REQUIRE(rows.size() == 11);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    INFO("n = " << rows[k].n << " -> " << rows[k + 1].n);
    const OpCount& a = rows[k].newton_euler;
    const OpCount& b = rows[k + 1].newton_euler;
    CHECK(b.multiplications - a.multiplications == 135);
    CHECK(b.additions - a.additions == 109);
    CHECK(b.trig - a.trig == 2);
    CHECK(b.divisions == 0);
  }
  CHECK(exact_polynomial_degree(totals(rows, false)) == 1);
}

// Eigen evaluates an n x n product of dynamic size by a coefficient loop while rows + columns +
// depth < EIGEN_GEMM_TO_COEFFBASED_THRESHOLD, else by its blocked kernel, which does other
// arithmetic: Jvᵀ Jv of M is n x 3 x n, so the loop holds up to n = (threshold - 4) / 2 and the
// count is one polynomial only up to there.
TEST_CASE("Lagrange's count is a polynomial of degree 4 in n while Eigen's product loop holds",
          "[op_count]") {
  const int last_loop_n = (EIGEN_GEMM_TO_COEFFBASED_THRESHOLD - 4) / 2;
  REQUIRE(last_loop_n >= 7);  // 6 points and more pin a degree 4 down
  const std::vector<long long> loop = totals(ne_lagrange_op_counts(2, last_loop_n), true);
  CHECK(exact_polynomial_degree(loop) == 4);
  const std::vector<long long> past =
      totals(ne_lagrange_op_counts(2, last_loop_n + 1), true);
  CHECK(exact_polynomial_degree(past) != 4);  // the kernel's switch shows in the count
  // Over 2..12 the growth exponent is below the asymptotic 4 (lower-order terms still count).
  const std::vector<OpCountRow> rows = ne_lagrange_op_counts(2, 12);
  const std::vector<long long> lagrange = totals(rows, true);
  const double slope = log_log_slope(ns(rows), lagrange);
  CHECK(slope > 3.0);
  CHECK(slope < 4.0);
  const double ne_slope = log_log_slope(ns(rows), totals(rows, false));
  CHECK(ne_slope > 0.95);
  CHECK(ne_slope < 1.1);
  // While the loop holds, each added link costs Lagrange more than the one before (convex).
  for (std::size_t k = 2; k < loop.size(); ++k)
    CHECK(loop[k] - loop[k - 1] > loop[k - 1] - loop[k - 2]);
  // And at every n it grows by more than Newton-Euler's whole count at that n.
  for (std::size_t k = 1; k < lagrange.size(); ++k)
    CHECK(lagrange[k] - lagrange[k - 1] > rows[k].newton_euler.total());
}

TEST_CASE("Newton-Euler is cheaper at every n of 2..12: no crossover", "[op_count]") {
  const std::vector<OpCountRow> rows = ne_lagrange_op_counts(2, 12);
  CHECK(op_count_crossover(rows) == 0);
  for (const OpCountRow& r : rows) CHECK(r.lagrange.total() > r.newton_euler.total());
  // The crossover rule itself: a made-up row where Lagrange is cheaper is found.
  std::vector<OpCountRow> made_up = rows;
  made_up[3].lagrange = OpCount{};
  CHECK(op_count_crossover(made_up) == made_up[3].n);
}

TEST_CASE("the count helpers: exact degree, log-log slope, bad input", "[op_count]") {
  CHECK(exact_polynomial_degree({3, 5, 7, 9}) == 1);
  CHECK(exact_polynomial_degree({1, 4, 9, 16, 25}) == 2);
  CHECK(exact_polynomial_degree({4, 4, 4}) == 0);
  CHECK(exact_polynomial_degree({1, 2, 4, 8, 16}) == -1);
  std::vector<int> n;
  std::vector<long long> cubic;
  for (int k = 2; k <= 12; ++k) n.push_back(k), cubic.push_back(2LL * k * k * k);
  CHECK(log_log_slope(n, cubic) == Approx(3.0).margin(1e-12));
  CHECK_THROWS_AS(log_log_slope({2}, {8}), std::invalid_argument);
  CHECK_THROWS_AS(log_log_slope({2, 3}, {8, 0}), std::invalid_argument);
  CHECK_THROWS_AS(ne_lagrange_op_counts(0, 3), std::invalid_argument);
  CHECK_THROWS_AS(ne_lagrange_op_counts(3, max_joints + 1), std::invalid_argument);
  const Model chain(generated_chain(3, 1));
  CHECK_THROWS_AS(rne_op_count(chain, VecX::Zero(2), VecX::Zero(3), VecX::Zero(3)),
                  std::invalid_argument);
  CHECK_THROWS_AS(lagrange_op_count(chain, VecX::Zero(3), VecX::Zero(4), VecX::Zero(3)),
                  std::invalid_argument);
}
