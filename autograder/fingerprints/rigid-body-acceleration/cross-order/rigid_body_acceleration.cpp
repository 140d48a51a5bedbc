// Mistake fingerprint (cross-order): the model answer with one mistake: the operands of ᴬΩ_B × ᴬ_BR ᴮΩ_C swapped.
// Message: Your results match a solution with the cross term's operands swapped: ᴬΩ̇_C = ᴬΩ̇_B + ᴬ_BR ᴮΩ̇_C + ᴬΩ_B × ᴬ_BR ᴮΩ_C, Ω_B × R Ω_C and not R Ω_C × Ω_B.
#include "rigid_body_acceleration.hpp"

namespace dynlab::exercise {

Vec3 point_acceleration(const Vec3& A_vdot_BORG, const Vec3& A_omega_B, const Vec3& A_omegadot_B,
                        const Mat3& A_R_B, const Vec3& B_Q) {
  const Vec3 r = A_R_B * B_Q;                   // ^A_B R ^B Q: Q relative to B's origin, in {A}
  return A_vdot_BORG                            // ^A V̇_BORG
         + A_omega_B.cross(A_omega_B.cross(r))  // centripetal: Ω × (Ω × R Q)
         + A_omegadot_B.cross(r);               // tangential: Ω̇ × R Q
}

Vec3 angular_acceleration(const Vec3& A_omega_B, const Vec3& A_omegadot_B, const Mat3& A_R_B,
                          const Vec3& B_omega_C, const Vec3& B_omegadot_C) {
  return A_omegadot_B + A_R_B * B_omegadot_C + (A_R_B * B_omega_C).cross(A_omega_B);
}

}  // namespace dynlab::exercise
