#include "dynlab/dynamics/force_ellipsoid.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/planar_2r.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("every force on the ellipsoid needs joint torques of unit norm", "[force_ellipsoid]") {
  const Model& puma = test::model("puma560");
  for (unsigned seed : {1u, 2u, 3u}) {
    const VecX q = test::random_q(puma, seed);
    const ForceEllipsoid e = force_ellipsoid(puma, q);
    const MatX Jp = jacob0(puma, q).topRows(3);
    REQUIRE(e.semi_axes.allFinite());
    CHECK(e.semi_axes(0) >= e.semi_axes(1));
    CHECK(e.semi_axes(1) >= e.semi_axes(2));
    CHECK_CLOSE(e.axes.transpose() * e.axes, Mat3::Identity(), (test::Tolerance{1e-12, 0}));
    for (double a : {0.0, 0.7, 2.1, 4.0})
      for (double b : {-1.2, 0.3, 1.0}) {  // points all over the surface
        const Vec3 unit(std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b));
        const Vec3 F = e.axes * unit.cwiseProduct(e.semi_axes);
        CHECK((Jp.transpose() * F).norm() == Approx(1.0).epsilon(1e-9));
      }
  }
}

TEST_CASE("the planar arm's force ellipse, and infinite along the outstretched arm",
          "[force_ellipsoid]") {
  const Eigen::Vector2d theta(0.4, 1.3);
  const ForceEllipse2 e = planar_2r_force_ellipse(1.0, 0.7, theta);
  const Eigen::Matrix2d J = planar_2r_jacobian(1.0, 0.7, theta);
  for (double a = 0; a < 6.3; a += 0.5) {
    const Eigen::Vector2d F =
        e.axes * Eigen::Vector2d(std::cos(a), std::sin(a)).cwiseProduct(e.semi_axes);
    CHECK((J.transpose() * F).norm() == Approx(1.0).epsilon(1e-9));
  }
  CHECK(e.semi_axes(0) >= e.semi_axes(1));
  // Outstretched (θ₂ = 0): a push along the arm needs no torque.
  const ForceEllipse2 straight = planar_2r_force_ellipse(1.0, 1.0, Eigen::Vector2d(0.3, 0.0));
  CHECK(std::isinf(straight.semi_axes(0)));
  CHECK(std::abs(straight.axes.col(0).dot(Eigen::Vector2d(std::cos(0.3), std::sin(0.3)))) ==
        Approx(1.0).epsilon(1e-9));
  CHECK(std::isfinite(straight.semi_axes(1)));
}
