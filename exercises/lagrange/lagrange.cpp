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

}  // namespace dynlab::exercise
