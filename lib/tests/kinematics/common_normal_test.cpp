// common_normal: perpendicular to both axes, the shortest segment between them, and the DH link
// length a of every pair of consecutive Puma and Stanford joint axes.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/kinematics/common_normal.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("the common normal is perpendicular to both axes and the shortest link", "[common_normal]") {
  const test::Tolerance tol{1e-12, 1e-12};
  for (unsigned seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const Vec3 a0 = test::random_vector(3, 1, seed), b0 = test::random_vector(3, 1, seed + 100);
    const Vec3 za = Vec3(test::random_vector(3, 1, seed + 200)).normalized();
    const Vec3 zb = Vec3(test::random_vector(3, 1, seed + 300)).normalized();
    const std::optional<CommonNormal> n = common_normal(a0, za, b0, zb);
    REQUIRE(n);
    const Vec3 normal = n->on_b - n->on_a;
    CHECK_CLOSE(MatX::Constant(1, 1, normal.dot(za)), MatX::Zero(1, 1), tol);
    CHECK_CLOSE(MatX::Constant(1, 1, normal.dot(zb)), MatX::Zero(1, 1), tol);
    CHECK_CLOSE(n->on_a, Vec3(a0 + n->s * za), tol);
    CHECK_CLOSE(n->on_b, Vec3(b0 + n->t * zb), tol);
    // Any other pair of points on the two lines is at least as far apart.
    for (double ds : {-0.1, 0.1})
      for (double dt : {-0.1, 0.1})
        CHECK(((b0 + (n->t + dt) * zb) - (a0 + (n->s + ds) * za)).norm() >= n->length());
  }
}

TEST_CASE("the example of the header", "[common_normal]") {
  const std::optional<CommonNormal> n =
      common_normal(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(1, 0, 2), Vec3(0, 1, 0));
  REQUIRE(n);
  CHECK(n->s == Approx(2).margin(1e-15).epsilon(0));
  CHECK(n->t == Approx(0).margin(1e-15).epsilon(0));
  CHECK(n->length() == Approx(1).margin(1e-15).epsilon(0));
  CHECK(foot_on_line(Vec3::Zero(), Vec3::UnitZ(), Vec3(3, 4, 5)) == 5);
}

TEST_CASE("parallel axes have no single common normal", "[common_normal]") {
  CHECK_FALSE(common_normal(Vec3::Zero(), Vec3::UnitY(), Vec3(0.4318, 0, 0), Vec3::UnitY()));
  CHECK_FALSE(common_normal(Vec3::Zero(), Vec3::UnitY(), Vec3(0.4318, 0, 0), -Vec3::UnitY()));
}

TEST_CASE("between consecutive joint axes the common normal is the DH link length", "[common_normal]") {
  // Standard DH: link i's a and alpha relate joint i's axis to joint i + 1's, at any q.
  for (const char* name : {"puma560", "stanford"}) {
    INFO(name);
    const Model& m = test::model(name);
    const ChainFrames f = chain_frames(m, test::random_q(m, 3));
    for (int i = 0; i + 1 < m.n(); ++i) {
      INFO("joints " << i + 1 << " and " << i + 2);
      const Link& link = m.robot().links[static_cast<std::size_t>(i)];
      const Transform& A = f.body[static_cast<std::size_t>(i)];
      const Transform& B = f.body[static_cast<std::size_t>(i + 1)];
      const std::optional<CommonNormal> n = common_normal(A.p, A.R.col(2), B.p, B.R.col(2));
      if (std::abs(std::sin(link.dh.alpha)) < 1e-6) {
        CHECK_FALSE(n);
        continue;
      }
      REQUIRE(n);
      CHECK(n->length() == Approx(std::abs(link.dh.a)).margin(1e-12).epsilon(1e-12));
    }
  }
}
