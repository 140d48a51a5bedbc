// Your implementation of trajectory_torques.hpp. Replace each `throw` with your code.
#include "trajectory_torques.hpp"

namespace dynlab::exercise {

Motion jtraj_seconds(const VecX& q0, const VecX& q1, const VecX& t) {
  (void)q0, (void)q1, (void)t;
  throw NotDoneYet("jtraj_seconds");
}

Terms torque_terms(const InverseDynamics& rne, const Model& model, const VecX& q, const VecX& qd,
                   const VecX& qdd) {
  (void)rne, (void)model, (void)q, (void)qd, (void)qdd;
  throw NotDoneYet("torque_terms");
}

Peak peak_torque(const InverseDynamics& rne, const Model& model, const VecX& q0, const VecX& q1,
                 const VecX& t) {
  (void)rne, (void)model, (void)q0, (void)q1, (void)t;
  throw NotDoneYet("peak_torque");
}

}  // namespace dynlab::exercise
