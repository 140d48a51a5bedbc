// The O(n²) Coriolis matrix against the toolbox's construction from rne calls (coriolis_by_rne),
// and the gravity-only pass against rne(q, 0, 0), on random states of every shipped model.
#include "dynlab/dynamics/coriolis.hpp"

#include <catch2/catch.hpp>

#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
const char* const all_models[] = {"puma560", "puma560akb", "stanford", "twolink"};
}  // namespace

TEST_CASE("coriolis() equals the toolbox's C from rne calls to 1e-12", "[coriolis]") {
  for (const char* name : all_models) {
    const Model& m = test::model(name);
    for (unsigned seed = 1; seed <= 8; ++seed) {
      INFO(name << " seed " << seed);
      const VecX q = test::random_q(m, seed);
      const VecX qd = test::random_vector(m.n(), 2.0, seed + 50);
      const MatX reference = coriolis_by_rne(m, q, qd);
      REQUIRE(reference.norm() > 1e-3);  // the comparison is not between two zeros
      CHECK_CLOSE(coriolis(m, q, qd), reference, (test::Tolerance{1e-12, 1e-12}));
    }
  }
}

TEST_CASE("coriolis() is linear in q̇ and zero at rest", "[coriolis]") {
  const Model& m = test::model("puma560");
  const VecX q = test::random_q(m, 3);
  const VecX a = test::random_vector(m.n(), 1.0, 4), b = test::random_vector(m.n(), 1.0, 5);
  CHECK_CLOSE(coriolis(m, q, 2 * a - b), 2 * coriolis(m, q, a) - coriolis(m, q, b),
              (test::Tolerance{1e-12, 1e-12}));
  CHECK(coriolis(m, q, VecX::Zero(m.n())).isZero(0));
}

TEST_CASE("coriolis() refuses wrong sizes and non-finite values", "[coriolis][errors]") {
  const Model& m = test::model("puma560");
  const VecX q = VecX::Zero(6);
  CHECK_THROWS_AS(coriolis(m, VecX::Zero(5), q), std::invalid_argument);
  CHECK_THROWS_AS(coriolis(m, q, VecX::Zero(7)), std::invalid_argument);
  VecX bad = q;
  bad(2) = NAN;
  CHECK_THROWS_AS(coriolis(m, q, bad), std::invalid_argument);
  CHECK_THROWS_AS(coriolis(m, bad, q), std::invalid_argument);
}

TEST_CASE("gravload() equals rne(q, 0, 0) to 1e-12", "[gravity]") {
  for (const char* name : all_models) {
    const Model& m = test::model(name);
    const VecX zero = VecX::Zero(m.n());
    for (unsigned seed = 1; seed <= 8; ++seed) {
      INFO(name << " seed " << seed);
      const VecX q = test::random_q(m, seed);
      RneOptions at_rest;  // friction is zero at rest, motor inertia at zero acceleration
      CHECK_CLOSE(gravload(m, q), rne(m, q, zero, zero, at_rest), (test::Tolerance{1e-12, 1e-12}));
      const Vec3 g(1.5, -2.0, 9.0);
      at_rest.gravity = g;
      CHECK_CLOSE(gravload(m, q, g), rne(m, q, zero, zero, at_rest),
                  (test::Tolerance{1e-12, 1e-12}));
    }
  }
}

TEST_CASE("gravload() refuses wrong sizes and non-finite values", "[gravity][errors]") {
  const Model& m = test::model("puma560");
  CHECK_THROWS_AS(gravload(m, VecX::Zero(5)), std::invalid_argument);
  VecX bad = VecX::Zero(6);
  bad(1) = INFINITY;
  CHECK_THROWS_AS(gravload(m, bad), std::invalid_argument);
  CHECK_THROWS_AS(gravload(m, VecX::Zero(6), Vec3(0, NAN, 0)), std::invalid_argument);
}
