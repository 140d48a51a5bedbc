// The largest payload at a pose within the joint torque limits (lecture: "Static Forces", with the
// weight of what the tool holds as F_tip): the motors spend G(q) on the arm's own weight, and a
// payload of mass m at the tool point adds the torques of holding m·g there. The largest m is
// static_force_limits' largest force along the robot's gravity vector (the tool pushes the payload
// up) with the bias G(q), divided by |g|.
//
// Example (Puma 560 at qn, τmax of the joints given by the course): max_payload(puma, qn, bounds)
//   .mass in kg, .limiting_joint the joint that saturates first.
#pragma once

#include "dynlab/dynamics/static_force_limits.hpp"

namespace dynlab {

struct PayloadLimit {
  double mass = 0;          ///< kg; +inf if no joint bounds it (e.g. the weight along a joint axis)
  int limiting_joint = -1;  ///< 0-based, −1 when unbounded
  VecX tau;  ///< the torques at the limit, G(q) + holding the payload (empty if unbounded)
};

/// A point mass at the tool point, at rest. Throws std::invalid_argument as max_static_force does
/// (e.g. when G(q) alone is already outside the bounds), and for a robot without gravity.
PayloadLimit max_payload(const Model& model, const VecX& q, const TorqueBounds& bounds);

}  // namespace dynlab
