// The common normal of two joint axes: the DH construction behind ⁱP_{i+1} (Craig, ch. 3).
#include "dynlab/kinematics/common_normal.hpp"

namespace dynlab {

std::optional<CommonNormal> common_normal(const Vec3& a0, const Vec3& za, const Vec3& b0,
                                          const Vec3& zb, double parallel_tolerance) {
  const Vec3 w = a0 - b0;
  const double b = za.dot(zb), d = za.dot(w), e = zb.dot(w);
  const double den = 1 - b * b;  // sin² of the angle between the axes
  if (den <= parallel_tolerance) return std::nullopt;
  CommonNormal n;
  n.s = (b * e - d) / den;  // foot on the first axis
  n.t = (e - b * d) / den;  // foot on the second axis
  n.on_a = a0 + n.s * za;
  n.on_b = b0 + n.t * zb;
  return n;
}

double foot_on_line(const Vec3& a0, const Vec3& za, const Vec3& point) {
  return (point - a0).dot(za);
}

}  // namespace dynlab
