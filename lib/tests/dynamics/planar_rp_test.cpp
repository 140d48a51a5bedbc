// The hand derivations of the planar RP and 2R arms against lib's general algorithms, on arms of
// any parameters: an identity between independent codes (closed form; rne, the CRBA, the
// Christoffel C and gravload; the autodiff Lagrange code), within 1e-9 absolute + 1e-9 relative.
#include <catch2/catch.hpp>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/model/diagnostics.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
const test::Tolerance tight{1e-9, 1e-9};

double draw(unsigned& seed, double lo, double hi) { return lo + (hi - lo) * (0.5 + 0.5 * test::random_vector(1, 1, seed++)(0)); }

RneOptions rigid() {
  RneOptions o;
  o.friction = false;
  return o;
}
}  // namespace

TEST_CASE("the planar RP arm's hand derivation equals Newton-Euler and the Lagrange code for any parameters", "[planar_rp]") {
  unsigned seed = 40;
  for (int k = 0; k < 6; ++k) {
    const PlanarRpParameters p{draw(seed, 0.5, 5), draw(seed, 0.5, 5), draw(seed, 0.1, 0.6), draw(seed, 0, 0.3),
                               draw(seed, 0, 0.3), k == 0 ? 9.81 : draw(seed, 1, 20)};
    const Model arm(planar_rp_robot(p));
    CHECK(validate(arm.robot()).empty());
    const Eigen::Vector2d q(draw(seed, -3, 3), draw(seed, 0.2, 1.5)), qd = test::random_vector(2, 2, seed++),
        qdd = test::random_vector(2, 3, seed++);
    const PlanarRpTerms t = planar_rp_dynamics(p, q, qd, qdd);
    INFO("k = " << k);
    CHECK_CLOSE(t.M, inertia(arm, q), tight);
    CHECK_CLOSE(t.C, coriolis(arm, q, qd), tight);
    CHECK_CLOSE(t.G, gravload(arm, q), tight);
    CHECK_CLOSE(t.tau, rne(arm, q, qd, qdd, rigid()), tight);
    CHECK_CLOSE(t.M * qdd + t.C * qd + t.G, t.tau, tight);  // Euler-Lagrange term by term = M q̈ + C q̇ + G
    const EulerLagrangeTerms el = euler_lagrange_terms(arm, q, qd, qdd);
    CHECK_CLOSE(t.dL_dqd, el.dL_dqd, tight);
    CHECK_CLOSE(t.ddt_dL_dqd, el.ddt_dL_dqd, tight);
    CHECK_CLOSE(t.dL_dq, el.dL_dq, tight);
    CHECK(t.k == Approx(lagrange_kinetic_energy(arm, q, qd)).epsilon(1e-9).margin(1e-9));
    const LagrangeTerms lt = lagrange_terms(arm, q, qd);
    CHECK_CLOSE(lt.M_dot - 2 * t.C, -(lt.M_dot - 2 * t.C).transpose(), tight);  // Ṁ − 2C is skew
  }
}

TEST_CASE("planar_2r_robot builds the arm whose parameters planar_2r_parameters reads back", "[planar_rp]") {
  unsigned seed = 60;
  for (int k = 0; k < 4; ++k) {
    const double l1 = draw(seed, 0.3, 1.5);
    const Planar2rParameters p{draw(seed, 0.5, 5), draw(seed, 0.5, 5), l1, draw(seed, 0, 1) * l1, draw(seed, 0.1, 0.6),
                               draw(seed, 0, 0.3), draw(seed, 0, 0.3), draw(seed, 1, 20)};
    const Model arm(planar_2r_robot(p));
    CHECK(validate(arm.robot()).empty());
    const Planar2rParameters back = planar_2r_parameters(arm);
    CHECK_CLOSE(VecX((VecX(8) << back.m1, back.m2, back.l1, back.lc1, back.lc2, back.I1, back.I2, back.g).finished()),
                VecX((VecX(8) << p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2, p.g).finished()), tight);
    const Eigen::Vector2d q = test::random_vector(2, 3, seed++), qd = test::random_vector(2, 2, seed++),
                          qdd = test::random_vector(2, 3, seed++);
    CHECK_CLOSE(planar_2r_dynamics(p, q, qd, qdd).tau, rne(arm, q, qd, qdd, rigid()), tight);
  }
}

TEST_CASE("the planar arms refuse parameters no arm has", "[planar_rp]") {
  const PlanarRpParameters rp{2, 1, 0.3, 0.05, 0.02, 9.81};
  CHECK_NOTHROW(planar_rp_robot(rp));
  for (const auto& [bad, what] : {std::pair{PlanarRpParameters{0, 1, 0.3, 0, 0, 9.81}, "m1"},
                                  std::pair{PlanarRpParameters{2, 1, -0.3, 0, 0, 9.81}, "lc1"},
                                  std::pair{PlanarRpParameters{2, 1, 0.3, 0, NAN, 9.81}, "I2"}})
    CHECK_THROWS_WITH(planar_rp_robot(bad), Catch::Contains(what));
  CHECK_THROWS_WITH(planar_2r_robot(Planar2rParameters{1, 1, 1, 1.5, 0.5, 0, 0, 9.81}), Catch::Contains("lc1"));
  CHECK_THROWS_WITH(planar_2r_robot(Planar2rParameters{1, 1, 1, 0.5, 0.5, -1, 0, 9.81}), Catch::Contains("I1"));
}
