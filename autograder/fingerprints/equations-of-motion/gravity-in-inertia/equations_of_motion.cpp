// Mistake fingerprint (gravity-in-inertia): the model answer with one mistake: gravity left on (the toolbox's [0 0 9.81]) in the rne calls that build M.
// Message: Your results match a solution that leaves gravity on in the rne calls that build M, so G(q) is added to every column: column j of M(q) is rne(q, 0, e_j) with gravity zero.
#include "equations_of_motion.hpp"

namespace dynlab::exercise {

MatX inertia_matrix(const InverseDynamics& rne, const VecX& q) {
  const Eigen::Index n = q.size();
  const VecX zero = VecX::Zero(n);
  MatX M(n, n);
  for (Eigen::Index j = 0; j < n; ++j) M.col(j) = rne(q, zero, VecX::Unit(n, j), Vec3(0, 0, 9.81));
  return M;
}

VecX gravity_torque(const InverseDynamics& rne, const VecX& q, const Vec3& gravity) {
  const VecX zero = VecX::Zero(q.size());
  return rne(q, zero, zero, gravity);
}

VecX velocity_torque(const InverseDynamics& rne, const VecX& q, const VecX& qd) {
  return rne(q, qd, VecX::Zero(q.size()), Vec3::Zero());
}

}  // namespace dynlab::exercise
