// Ẑ = (0, 0, 1), the joint axis of every body frame ^{i}Ẑ_{i} (model.hpp), as a type of its own,
// so that the lecture's θ̇ Ẑ, a + θ̇ Ẑ, a × θ̇ Ẑ and aᵀ Ẑ can be written as the slides write them
// and still cost only Ẑ's one nonzero component. (A Vec3(0, 0, 1) would be multiplied out in
// full: the compiler may not drop x * 0, which is NaN for an infinite x and -0 for a negative
// one.) Private to lib/src/dynamics (Newton-Euler and the CRBA).
#pragma once

#include <type_traits>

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

// The same for another scalar T (the counting scalar of op_count.cpp), so that Newton-Euler's one
// template (newton_euler_passes.hpp) runs on it; double keeps the overloads above.
template <class T>
struct AlongZT {
  T s;
};
template <class T>
using IfOtherScalar = std::enable_if_t<Eigen::NumTraits<T>::IsComplex == 0 &&
                                       !std::is_same_v<T, double> &&
                                       !std::is_base_of_v<Eigen::EigenBase<T>, T>>;
template <class T, class = IfOtherScalar<T>>
AlongZT<T> operator*(const T& s, [[maybe_unused]] ZHat z) {
  return {s};
}
template <class Derived, class T>
Eigen::Matrix<T, 3, 1> operator+(const Eigen::MatrixBase<Derived>& a, const AlongZT<T>& b) {
  Eigen::Matrix<T, 3, 1> out = a;
  out.z() += b.s;
  return out;
}
template <class T>
Eigen::Matrix<T, 3, 1> cross(const Eigen::Matrix<T, 3, 1>& a, const AlongZT<T>& b) {
  return {a.y() * b.s, -(a.x() * b.s), T(0.0)};
}
template <class T, class = IfOtherScalar<T>>
T dot(const Eigen::Matrix<T, 3, 1>& a, [[maybe_unused]] ZHat z) {
  return a.z();
}

}  // namespace dynlab
