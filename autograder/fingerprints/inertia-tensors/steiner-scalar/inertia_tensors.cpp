// Mistake fingerprint (steiner-scalar): the model answer with one mistake: only m |P_C|² added to the diagonal (the scalar I + m d²).
// Message: Your results match a solution that adds only m |P_C|² to the diagonal, the scalar I + m d² for every axis: the tensor form ᴬI = ᶜI + m (P_Cᵀ P_C 1 − P_C P_Cᵀ) also subtracts m P_C P_Cᵀ.
#include "inertia_tensors.hpp"

namespace dynlab::exercise {

Mat3 box_inertia(double m, double a, double b, double c) {
  // Ixx = ∭(y² + z²) ρ dV = m (b² + c²) / 12, ...; by symmetry every product of inertia is zero.
  return Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12).asDiagonal();
}

Mat3 parallel_axis(const Mat3& I_C, double m, const Vec3& P_C) {
  return I_C + m * P_C.dot(P_C) * Mat3::Identity();
}

}  // namespace dynlab::exercise
