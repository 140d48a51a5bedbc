// Lecture: "Mass Distribution": the solid ellipsoid with a body's mass and inertia tensor.
#include "dynlab/dynamics/equivalent_ellipsoid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/inertia_tensor.hpp"

namespace dynlab {

EquivalentEllipsoid equivalent_ellipsoid(const Mat3& inertia, double mass) {
  if (!(mass > 0))
    throw std::invalid_argument(fmt::format("equivalent_ellipsoid: mass must be positive, got {}", mass));
  const PrincipalInertia p = principal_inertia(0.5 * (inertia + inertia.transpose()));
  EquivalentEllipsoid e;
  e.principal_moments = p.moments;
  e.axes = p.axes;
  const Vec3& I = p.moments;
  for (int k = 0; k < 3; ++k) {
    const double radicand = I((k + 1) % 3) + I((k + 2) % 3) - I(k);  // Ijj + Ikk − Iii
    e.semi_axes(k) = std::sqrt(std::max(0.0, 5.0 / (2.0 * mass) * radicand));  // a_i
  }
  return e;
}

}  // namespace dynlab
