// equivalent_ellipsoid: a solid ellipsoid's own tensor gives back its semi-axes and axes; the
// Puma's link 2 gives the header's example; a broken tensor gets zero, not NaN.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/dynamics/equivalent_ellipsoid.hpp"
#include "dynlab/dynamics/inertia_tensor.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("a solid ellipsoid's tensor gives back the ellipsoid", "[equivalent_ellipsoid]") {
  // I = m/5 diag(b² + c², a² + c², a² + b²), turned by R.
  const double m = 3, a = 0.4, b = 0.2, c = 0.1;
  const Mat3 R = rot_z(0.3).R * rot_x(0.7).R;
  const Mat3 I = rotate_inertia(R, Mat3(Vec3(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal() * (m / 5)));
  const EquivalentEllipsoid e = equivalent_ellipsoid(I, m);
  CHECK(e.axes.determinant() == Approx(1).margin(1e-12));
  CHECK_CLOSE(e.semi_axes, Vec3(a, b, c), (test::Tolerance{1e-12, 0}));  // ascending moments: longest first
  for (int k = 0; k < 3; ++k) CHECK(std::abs(e.axes.col(k).dot(R.col(k))) == Approx(1).margin(1e-9));
}

TEST_CASE("the header's example and a tensor no body has", "[equivalent_ellipsoid]") {
  const EquivalentEllipsoid p = equivalent_ellipsoid(Vec3(0.13, 0.524, 0.539).asDiagonal(), 17.4);
  CHECK_CLOSE(p.semi_axes, Vec3(0.3662, 0.1442, 0.1285), (test::Tolerance{1e-3, 0}));
  // The Puma's link 3 breaks the triangle inequality: a radicand below zero gives a flat axis.
  const Mat3& I3 = test::robot("puma560").links[2].dyn.I;
  const EquivalentEllipsoid flat = equivalent_ellipsoid(I3, test::robot("puma560").links[2].dyn.m);
  CHECK(flat.semi_axes.allFinite());
  CHECK(flat.semi_axes.minCoeff() == 0);
  CHECK_THROWS_AS(equivalent_ellipsoid(Mat3::Identity(), 0), std::invalid_argument);
}
