// Ẑ = (0, 0, 1), the joint axis of every body frame ^{i}Ẑ_{i} (model.hpp), as a type of its own,
// so that the lecture's θ̇ Ẑ, a + θ̇ Ẑ, a × θ̇ Ẑ and aᵀ Ẑ can be written as the slides write them
// and still cost only Ẑ's one nonzero component. (A Vec3(0, 0, 1) would be multiplied out in
// full: the compiler may not drop x * 0, which is NaN for an infinite x and -0 for a negative
// one.) Private to lib/src/dynamics (Newton-Euler and the CRBA).
#pragma once

#include "dynlab/types.hpp"

namespace dynlab {

struct ZHat {};
inline constexpr ZHat Z{};  ///< ^{i}Ẑ_{i}

/// s Ẑ = (0, 0, s).
struct AlongZ {
  double s;
};
inline AlongZ operator*(double s, [[maybe_unused]] ZHat z) { return {s}; }

/// a + s Ẑ: only a_z changes.
inline Vec3 operator+(Vec3 a, AlongZ b) {
  a.z() += b.s;
  return a;
}
/// a × s Ẑ = s (a_y, -a_x, 0).
inline Vec3 cross(const Vec3& a, AlongZ b) { return {a.y() * b.s, -(a.x() * b.s), 0.0}; }
/// Ẑ × a = (-a_y, a_x, 0).
inline Vec3 cross([[maybe_unused]] ZHat z, const Vec3& a) { return {-a.y(), a.x(), 0.0}; }
/// a × Ẑ = (a_y, -a_x, 0).
inline Vec3 cross(const Vec3& a, [[maybe_unused]] ZHat z) { return {a.y(), -a.x(), 0.0}; }
/// A Ẑ = the last column of A.
inline Vec3 operator*(const Mat3& A, [[maybe_unused]] ZHat z) { return A.col(2); }
/// aᵀ Ẑ = a_z.
inline double dot(const Vec3& a, [[maybe_unused]] ZHat z) { return a.z(); }

}  // namespace dynlab
