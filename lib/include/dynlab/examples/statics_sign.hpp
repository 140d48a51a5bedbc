// The statics example's sign convention, stated once: every page that shows the two-link arm
// holding its weight (lesson 6, the workbook's chapter on static forces and the questions that
// refer to it) prints this statement, or refers to where it is printed, and the holding torques
// from here.
//
// Example:
//   examples::holding_torques(examples::statics_arm());  // (196, 98) N·m: what the motors supply
#pragma once

#include <Eigen/Core>
#include <string>

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

/// The convention in one paragraph, for the page that explains it, in that page's notation of
/// F_tip, Jᵀ and τ_hold (the lesson's "F_tip", the workbook's "F<sub>tip</sub>").
inline std::string statics_sign_convention(const std::string& F_tip, const std::string& J_T,
                                           const std::string& tau_hold) {
  return F_tip + " is the force the load exerts on the arm, its weight (0, −m g). τ = " +
         J_T + " " + F_tip + " is then the weight's own moment about each joint, negative where the weight "
         "turns a joint the negative way. The motors hold the load with the opposite torques, " + tau_hold +
         " = −" + J_T + " " + F_tip + ": the same size, the opposite sign.";
}

/// The torques the motors supply to hold the load at the example's pose: τ_hold = −τ (N·m), the
/// opposite of the weight's moment StaticsArm::torques().
inline Eigen::Vector2d holding_torques(const StaticsArm& arm) { return -arm.torques(); }

}  // namespace dynlab::examples
