// The arm falling under gravity (lecture: the equations of motion run forwards, q̈ = M⁻¹(τ − C q̇ −
// F − G) with τ = 0): the toolbox session's robot released at rest from qz with the toolbox's full
// friction, viscous and Coulomb through the gear ratio. The Coulomb step at q̇ = 0 is regularised
// within |q̇| < coulomb_velocity (regularised_friction.hpp), so fdyn finishes in bounded work and a
// joint the step would hold stuck creeps slower than that. The fall ends at duration or, earlier,
// when a joint origin or the tool point reaches the floor (an event, located by fdyn). The lecture
// shows no fall: the pose, duration, floor and velocity scale are the courseware's choice.
//
// Example:
//   const examples::FallingArm& e = examples::falling_arm();
//   const Model m(load_robot(e.robot).robot);
//   const FdynResult run = examples::fall(m, *m.robot().configuration(e.from));
//   run.t(run.t.size() - 1);  // when the fall ends: e.duration, or the floor's event
#pragma once

#include <string>

#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

struct FallingArm {
  std::string robot, from;  ///< the robot and the named configuration it is released at
  double duration = 0;      ///< s: the longest fall
  int samples = 0;          ///< points from 0 to the fall's end (the animation's frames)
  double coulomb_velocity = 0;  ///< rad/s: the Coulomb step regularised below this (FdynOptions)
  double floor_below_base = 0;  ///< m: the floor's height below the base frame's origin
  Provenance provenance;
};
const FallingArm& falling_arm();

/// The floor's height in the world frame: the base frame's origin less e.floor_below_base (m).
double floor_z(const Model& model, const FallingArm& e = falling_arm());
/// The height above the floor of the lowest joint origin or tool point at q (m; ≤ 0 on or below it).
double height_above_floor(const Model& model, const VecX& q, const FallingArm& e = falling_arm());

/// The fall from rest at q0, τ = 0, gravity, motor inertia and full friction on: fdyn with the
/// floor as its stop event, then run again over [0, end] for e.samples evenly spaced rows (the
/// same deterministic solution, so the last row is on the floor when the event ended it). Throws
/// as fdyn (FdynBudgetExceeded if the default work budget runs out).
FdynResult fall(const Model& model, const VecX& q0, const FallingArm& e = falling_arm());

}  // namespace dynlab::examples
