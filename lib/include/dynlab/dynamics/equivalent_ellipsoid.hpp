// The equivalent ellipsoid of an inertia tensor (lecture: "Mass Distribution"): the uniform solid
// ellipsoid with the same mass and the same tensor about its centre, the usual picture of "how the
// mass is spread". A solid ellipsoid of semi-axes a1, a2, a3 has I1 = m (a2² + a3²) / 5 and so on,
// so for principal moments I1, I2, I3:
//
//   a1 = sqrt(5 / (2m) · (I2 + I3 − I1)),   a2 = sqrt(5 / (2m) · (I1 + I3 − I2)),   a3 likewise.
//
// Example (the Puma's link 2, about its centre of mass):
//   equivalent_ellipsoid(Vec3(0.13, 0.524, 0.539).asDiagonal(), 17.4).semi_axes;   // (0.366, 0.144, 0.128)
#pragma once

#include "dynlab/types.hpp"

namespace dynlab {

struct EquivalentEllipsoid {
  Vec3 semi_axes = Vec3::Zero();          ///< a1, a2, a3 (m), along axes' columns
  Mat3 axes = Mat3::Identity();           ///< principal directions as columns, det = +1
  Vec3 principal_moments = Vec3::Zero();  ///< I1, I2, I3 (kg m²), ascending
};

/// The ellipsoid of the tensor `inertia` about the centre of mass (kg m², symmetrised first) and
/// `mass` (kg). A negative radicand, from a tensor no solid body has (check_inertia's triangle
/// inequality), counts as 0. Throws std::invalid_argument when mass <= 0. Cost: one 3 × 3
/// eigen-decomposition.
EquivalentEllipsoid equivalent_ellipsoid(const Mat3& inertia, double mass);

}  // namespace dynlab
