#include "dynlab/types.hpp"

#include <cmath>

namespace dynlab {

Transform Transform::from_matrix(const Mat4& T) {
  return {T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
}

Transform Transform::inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

Transform Transform::operator*(const Transform& other) const { return {R * other.R, R * other.p + p}; }

Vec3 Transform::operator*(const Vec3& x) const { return R * x + p; }

Mat4 Transform::matrix() const {
  Mat4 T = Mat4::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}

Transform rot_x(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Transform T;
  T.R << 1, 0, 0, 0, c, -s, 0, s, c;
  return T;
}

Transform rot_y(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Transform T;
  T.R << c, 0, s, 0, 1, 0, -s, 0, c;
  return T;
}

Transform rot_z(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Transform T;
  T.R << c, -s, 0, s, c, 0, 0, 0, 1;
  return T;
}

Transform trans_x(double distance) { return translation(Vec3(distance, 0, 0)); }
Transform trans_y(double distance) { return translation(Vec3(0, distance, 0)); }
Transform trans_z(double distance) { return translation(Vec3(0, 0, distance)); }
Transform translation(const Vec3& p) { return {Mat3::Identity(), p}; }

Mat3 rpy_to_matrix(const Vec3& rpy) {
  return rot_z(rpy.z()).R * rot_y(rpy.y()).R * rot_x(rpy.x()).R;
}

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

}  // namespace dynlab
