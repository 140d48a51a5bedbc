// sin_cos (the joint angles' sines and cosines for rne, the CRBA and fkine) against libm: within
// 1 ulp for the angles a robot has, 2 ulp to 1e5, libm's own values beyond, NaN for NaN and inf.
#include "dynlab/kinematics/sin_cos.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace {

/// The distance between a and b in units in the last place (representable doubles between them).
double ulps(double a, double b) {
  auto ordered = [](double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
  };
  return std::abs(static_cast<double>(ordered(a) - ordered(b)));
}

/// The largest difference from libm's sin and cos over random angles in [-range, range].
double worst_ulps(double range, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-range, range);
  constexpr int batch = 16;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    double x[batch], s[batch], c[batch];
    for (double& v : x) v = angle(rng);
    dynlab::sin_cos(x, s, c, batch);
    for (int i = 0; i < batch; ++i) {
      worst = std::max(worst, ulps(s[i], std::sin(x[i])));
      worst = std::max(worst, ulps(c[i], std::cos(x[i])));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("sin_cos is within 1 ulp of libm for joint angles, 2 ulp to 1e5", "[sin_cos]") {
  CHECK(worst_ulps(10, 7) <= 1);
  CHECK(worst_ulps(100, 8) <= 1);
  CHECK(worst_ulps(1e5, 9) <= 2);
}

TEST_CASE("sin_cos is exact where the lecture's poses are", "[sin_cos]") {
  const double x[] = {0.0, -0.0, M_PI / 2, M_PI, -M_PI / 4, 1e6, 3.0};
  constexpr int count = sizeof x / sizeof x[0];
  double s[count], c[count];
  dynlab::sin_cos(x, s, c, count);  // 1e6: out of range, so every angle goes to libm
  for (int i = 0; i < count; ++i) {
    INFO("x = " << x[i]);
    CHECK(s[i] == std::sin(x[i]));
    CHECK(c[i] == std::cos(x[i]));
  }
  const double y[] = {0.0, M_PI / 2, M_PI, -M_PI / 4};
  double sy[4], cy[4];
  dynlab::sin_cos(y, sy, cy, 4);
  CHECK(sy[0] == 0.0);
  CHECK(cy[0] == 1.0);
  for (int i = 0; i < 4; ++i) {
    INFO("y = " << y[i]);
    CHECK(ulps(sy[i], std::sin(y[i])) <= 1);
    CHECK(ulps(cy[i], std::cos(y[i])) <= 1);
  }
}

TEST_CASE("sin_cos gives NaN for NaN and infinity, as libm", "[sin_cos]") {
  const double x[] = {0.5, std::nan(""), INFINITY};
  double s[3], c[3];
  dynlab::sin_cos(x, s, c, 3);
  CHECK(s[0] == std::sin(0.5));
  CHECK(std::isnan(s[1]));
  CHECK(std::isnan(c[1]));
  CHECK(std::isnan(s[2]));
  CHECK(std::isnan(c[2]));
}
