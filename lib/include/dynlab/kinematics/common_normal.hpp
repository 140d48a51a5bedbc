// The common normal of two joint axes (Craig, ch. 3, the Denavit-Hartenberg construction that the
// lecture's ⁱP_{i+1} and ⁱ_{i+1}R come from): the one segment perpendicular to both lines. Its
// length is the link length a, and the distance along an axis to its foot is the link offset d.
//
// For lines p(s) = a0 + s za and q(t) = b0 + t zb with unit directions, w = a0 − b0,
// b = za·zb, d = za·w, e = zb·w, the feet are at
//   s = (b e − d) / (1 − b²),   t = (e − b d) / (1 − b²)          (1 − b² = sin² of the angle).
//
// Example (an axis along z through the origin, one along y through (1, 0, 2)):
//   common_normal({0, 0, 0}, {0, 0, 1}, {1, 0, 2}, {0, 1, 0});   // s = 2, t = 0: a = 1 along x
#pragma once

#include <optional>

#include "dynlab/types.hpp"

namespace dynlab {

/// The feet of the common normal: on_a = a0 + s za on the first line, on_b = b0 + t zb.
struct CommonNormal {
  double s = 0, t = 0;  ///< where the feet are, along each line from its point (m)
  Vec3 on_a = Vec3::Zero(), on_b = Vec3::Zero();
  /// The link length a = |on_b − on_a| (m).
  double length() const { return (on_b - on_a).norm(); }
};

/// The common normal of the lines (a0, za) and (b0, zb), za and zb unit vectors; std::nullopt
/// when the lines are parallel (1 − (za·zb)² ≤ parallel_tolerance): then every normal is common,
/// and foot_on_line picks one. Cost: O(1).
std::optional<CommonNormal> common_normal(const Vec3& a0, const Vec3& za, const Vec3& b0,
                                          const Vec3& zb, double parallel_tolerance = 1e-9);

/// Distance s along the line (a0, za) (za a unit vector) to the foot of the perpendicular from
/// point: s = (point − a0)·za. Example: foot_on_line({0,0,0}, {0,0,1}, {3,4,5}) = 5.
double foot_on_line(const Vec3& a0, const Vec3& za, const Vec3& point);

}  // namespace dynlab
