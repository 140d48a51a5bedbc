// The range a joint moves over: its limits when the robot file gives them, otherwise one default
// for every room that samples joint space (the grader's random cases, the figures' random motions,
// the 3D renderer's workspace envelope). The lecture gives no limits; the defaults are ours.
//
// Example:
//   const Model puma(load_robot("puma560").robot);
//   joint_range(puma.robot().links[1]);    // {-45°, 225°} in rad: the Puma file's limits
//   const Model two(load_robot("twolink").robot);
//   joint_range(two.robot().links[0]);     // {-pi, pi}: twolink gives none
#pragma once

#include "dynlab/model/robot.hpp"

namespace dynlab {

/// A revolute joint without limits turns through one full turn, [-pi, pi] (rad).
JointLimits default_revolute_range();
/// A prismatic joint without limits slides over [0.3, 1.2] m: clear of d = 0, where a Stanford-
/// like arm folds onto its own axis, and about a Stanford arm's travel.
JointLimits default_prismatic_range();

/// The link's qlim if it has one, else the default for its joint type. Cost: O(1).
JointLimits joint_range(const Link& link);

/// The value at fraction u of the range: lower + u (upper - lower); u = 0 gives lower, 1 upper.
double joint_range_at(const JointLimits& range, double u);

}  // namespace dynlab
