// Mistake fingerprint (velocity-as-acceleration): the model answer with one mistake: q̇ passed to rne as the acceleration q̈.
// Message: Your results match a solution that passes q̇ to rne as the acceleration, which gives M(q) q̇: C(q, q̇) q̇ = rne(q, q̇, 0) without gravity.
#include "equations_of_motion.hpp"

namespace dynlab::exercise {

MatX inertia_matrix(const InverseDynamics& rne, const VecX& q) {
  const Eigen::Index n = q.size();
  const VecX zero = VecX::Zero(n);
  MatX M(n, n);
  for (Eigen::Index j = 0; j < n; ++j) M.col(j) = rne(q, zero, VecX::Unit(n, j), Vec3::Zero());
  return M;
}

VecX gravity_torque(const InverseDynamics& rne, const VecX& q, const Vec3& gravity) {
  const VecX zero = VecX::Zero(q.size());
  return rne(q, zero, zero, gravity);
}

VecX velocity_torque(const InverseDynamics& rne, const VecX& q, const VecX& qd) {
  return rne(q, VecX::Zero(q.size()), qd, Vec3::Zero());
}

}  // namespace dynlab::exercise
