// Mistake fingerprint (steiner-sign): the model answer with one mistake: the parallel-axis term subtracted instead of added.
// Message: Your results match a solution that subtracts the parallel-axis term: the tensor about A is ᴬI = ᶜI + m (P_Cᵀ P_C 1 − P_C P_Cᵀ), larger than about the centre of mass.
#include "inertia_tensors.hpp"

namespace dynlab::exercise {

Mat3 box_inertia(double m, double a, double b, double c) {
  // Ixx = ∭(y² + z²) ρ dV = m (b² + c²) / 12, ...; by symmetry every product of inertia is zero.
  return Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12).asDiagonal();
}

Mat3 parallel_axis(const Mat3& I_C, double m, const Vec3& P_C) {
  return I_C - m * (P_C.dot(P_C) * Mat3::Identity() - P_C * P_C.transpose());
}

}  // namespace dynlab::exercise
