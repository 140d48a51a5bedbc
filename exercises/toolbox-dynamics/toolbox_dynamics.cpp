// Your implementation of toolbox_dynamics.hpp. Replace each `throw` with your code.
#include "toolbox_dynamics.hpp"

namespace dynlab::exercise {

VecX friction_torque(const Robot& robot, const VecX& qd) {
  (void)robot, (void)qd;
  throw NotDoneYet("friction_torque");
}

Robot payload(Robot robot, double m, const Vec3& p) {
  (void)robot, (void)m, (void)p;
  throw NotDoneYet("payload");
}

Vec6 base_wrench_at_rest(const Model& model, const VecX& q) {
  (void)model, (void)q;
  throw NotDoneYet("base_wrench_at_rest");
}

VecX external_wrench_torque(const Model& model, const VecX& q, const Vec6& W) {
  (void)model, (void)q, (void)W;
  throw NotDoneYet("external_wrench_torque");
}

VecX motor_inertia(const Robot& robot) {
  (void)robot;
  throw NotDoneYet("motor_inertia");
}

VecX inertial_torque(const MatX& M, const Robot& robot, const VecX& qdd) {
  (void)M, (void)robot, (void)qdd;
  throw NotDoneYet("inertial_torque");
}

}  // namespace dynlab::exercise
