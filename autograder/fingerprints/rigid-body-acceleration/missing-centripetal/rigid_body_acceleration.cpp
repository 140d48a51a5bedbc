// Mistake fingerprint (missing-centripetal): the model answer with one mistake: the centripetal term Ω × (Ω × R Q) missing.
// Message: Your results match a solution without the centripetal term: ᴬV̇_Q = ᴬV̇_BORG + ᴬΩ_B × (ᴬΩ_B × ᴬ_BR ᴮQ) + ᴬΩ̇_B × ᴬ_BR ᴮQ needs Ω × (Ω × R Q).
#include "rigid_body_acceleration.hpp"

namespace dynlab::exercise {

Vec3 point_acceleration(const Vec3& A_vdot_BORG, const Vec3& A_omega_B, const Vec3& A_omegadot_B,
                        const Mat3& A_R_B, const Vec3& B_Q) {
  const Vec3 r = A_R_B * B_Q;                   // ^A_B R ^B Q: Q relative to B's origin, in {A}
  return A_vdot_BORG               // ^A V̇_BORG
         + A_omegadot_B.cross(r);  // tangential: Ω̇ × R Q
}

Vec3 angular_acceleration(const Vec3& A_omega_B, const Vec3& A_omegadot_B, const Mat3& A_R_B,
                          const Vec3& B_omega_C, const Vec3& B_omegadot_C) {
  return A_omegadot_B + A_R_B * B_omegadot_C + A_omega_B.cross(A_R_B * B_omega_C);
}

}  // namespace dynlab::exercise
