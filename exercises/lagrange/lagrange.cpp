// Your implementation of lagrange.hpp. Replace each `throw` with your code.
#include "lagrange.hpp"

namespace dynlab::exercise {

Eigen::Matrix2d two_link_inertia(const TwoLinkParameters& p, double theta1, double theta2) {
  (void)p, (void)theta1, (void)theta2;
  throw NotDoneYet("two_link_inertia");
}

Eigen::Vector2d two_link_gravity(const TwoLinkParameters& p, double theta1, double theta2) {
  (void)p, (void)theta1, (void)theta2;
  throw NotDoneYet("two_link_gravity");
}

double two_link_kinetic_energy(const TwoLinkParameters& p, double theta1, double theta2,
                               double theta1_dot, double theta2_dot) {
  (void)p, (void)theta1, (void)theta2, (void)theta1_dot, (void)theta2_dot;
  throw NotDoneYet("two_link_kinetic_energy");
}

Eigen::Matrix2d two_link_coriolis(const TwoLinkParameters& p, double theta1, double theta2,
                                  double theta1_dot, double theta2_dot) {
  (void)p, (void)theta1, (void)theta2, (void)theta1_dot, (void)theta2_dot;
  throw NotDoneYet("two_link_coriolis");
}

Eigen::Vector2d two_link_torque(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                                const Eigen::Vector2d& theta_dot, const Eigen::Vector2d& theta_ddot) {
  (void)p, (void)theta, (void)theta_dot, (void)theta_ddot;
  throw NotDoneYet("two_link_torque");
}

Eigen::Matrix2d rp_inertia(const RpParameters& p, double theta, double d) {
  (void)p, (void)theta, (void)d;
  throw NotDoneYet("rp_inertia");
}

Eigen::Vector2d rp_gravity(const RpParameters& p, double theta, double d) {
  (void)p, (void)theta, (void)d;
  throw NotDoneYet("rp_gravity");
}

Eigen::Matrix2d rp_coriolis(const RpParameters& p, double theta, double d, double theta_dot, double d_dot) {
  (void)p, (void)theta, (void)d, (void)theta_dot, (void)d_dot;
  throw NotDoneYet("rp_coriolis");
}

Eigen::Vector2d rp_torque(const RpParameters& p, const Eigen::Vector2d& q, const Eigen::Vector2d& q_dot,
                          const Eigen::Vector2d& q_ddot) {
  (void)p, (void)q, (void)q_dot, (void)q_ddot;
  throw NotDoneYet("rp_torque");
}

}  // namespace dynlab::exercise
