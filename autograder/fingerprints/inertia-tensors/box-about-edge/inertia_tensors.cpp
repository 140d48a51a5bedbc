// Mistake fingerprint (box-about-edge): the model answer with one mistake: /3 where /12 belongs, the moments about the edges.
// Message: Your results match a solution that divides by 3 instead of 12, the moments about the box's edges: about its centre of mass Ixx = ∭(y² + z²) ρ dV = m (b² + c²)/12.
#include "inertia_tensors.hpp"

namespace dynlab::exercise {

Mat3 box_inertia(double m, double a, double b, double c) {
  // Ixx = ∭(y² + z²) ρ dV = m (b² + c²) / 12, ...; by symmetry every product of inertia is zero.
  return Vec3(m * (b * b + c * c) / 3, m * (a * a + c * c) / 3, m * (a * a + b * b) / 3).asDiagonal();
}

Mat3 parallel_axis(const Mat3& I_C, double m, const Vec3& P_C) {
  return I_C + m * (P_C.dot(P_C) * Mat3::Identity() - P_C * P_C.transpose());
}

}  // namespace dynlab::exercise
