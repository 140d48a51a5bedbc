// Mistake fingerprint (gravity-sign): the model answer with one mistake: gravity's sign flipped in G(q).
// Message: Your results match a solution with G(q)'s sign flipped: G(q) = rne(q, 0, 0) with gravity as the base's upward acceleration, the torque that holds the arm still (the lecture's gravload).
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
  return rne(q, zero, zero, -gravity);
}

VecX velocity_torque(const InverseDynamics& rne, const VecX& q, const VecX& qd) {
  return rne(q, qd, VecX::Zero(q.size()), Vec3::Zero());
}

}  // namespace dynlab::exercise
