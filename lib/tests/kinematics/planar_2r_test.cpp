// planar_2r_fkine and planar_2r_jacobian against the general fkine / jacob0 of the twolink model
// (its plane is the base frame's x-y plane), and the Jacobian against finite differences.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/planar_2r.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
/// twolink's link lengths, read off its chain: joint 2's origin and the tool at q = 0.
double length_1(const Model& m) { return m.body(1).X_tree.p.norm(); }
double length_2(const Model& m) { return (fkine(m, VecX::Zero(2)).p - m.base().p).norm() - length_1(m); }
Eigen::Vector2d in_plane(const Model& m, const Vec3& world) {
  const Vec3 p = m.base().R.transpose() * (world - m.base().p);
  return p.head<2>();
}
}  // namespace

TEST_CASE("the header's example", "[planar_2r]") {
  const Planar2rPoints p = planar_2r_fkine(1, 1, {0, M_PI / 2});
  CHECK_CLOSE(p.elbow, Eigen::Vector2d(1, 0), (test::Tolerance{1e-15, 0}));
  CHECK_CLOSE(p.tip, Eigen::Vector2d(1, 1), (test::Tolerance{1e-15, 0}));
  CHECK_CLOSE(planar_2r_jacobian(1, 1, {0, 0}), test::rows({{0, 0}, {2, 1}}), (test::Tolerance{1e-15, 0}));
}

TEST_CASE("planar 2R kinematics is twolink's fkine and jacob0", "[planar_2r]") {
  const Model& two = test::model("twolink");
  const double l1 = length_1(two), l2 = length_2(two);
  REQUIRE(l1 > 0);
  REQUIRE(l2 > 0);
  const test::Tolerance tol{1e-12, 1e-12};
  for (unsigned seed = 1; seed <= 8; ++seed) {
    INFO("seed " << seed);
    const VecX q = test::random_q(two, seed);
    const Planar2rPoints p = planar_2r_fkine(l1, l2, q);
    CHECK_CLOSE(p.tip, in_plane(two, fkine(two, q).p), tol);
    CHECK_CLOSE(p.elbow, in_plane(two, chain_frames(two, q).body[1].p), tol);
    const Mat3 R0 = two.base().R.transpose();
    const MatX J = jacob0(two, q);
    const MatX J_plane = (R0 * J.topRows<3>()).topRows(2);
    CHECK_CLOSE(planar_2r_jacobian(l1, l2, q), J_plane, tol);
    // The Jacobian is the derivative of the tip: central differences, error O(h²) ≈ 1e-10.
    const double h = 1e-5;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq(j) = h;
      const Eigen::Vector2d column = (planar_2r_fkine(l1, l2, q + dq).tip - planar_2r_fkine(l1, l2, q - dq).tip) / (2 * h);
      CHECK_CLOSE(planar_2r_jacobian(l1, l2, q).col(j), column, (test::Tolerance{1e-8, 0}));
    }
  }
}
