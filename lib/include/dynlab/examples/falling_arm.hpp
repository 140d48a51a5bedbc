// The arm falling under gravity (lecture: the equations of motion run forwards, q̈ = M⁻¹(τ − C q̇ −
// F − G) with τ = 0): the toolbox session's robot released at rest from qz, its viscous friction
// on and its Coulomb friction off (nofriction(): the Coulomb step at q̇ = 0 makes fdyn stiff). The
// lecture shows no fall: the pose, duration and sampling are the courseware's choice.
//
// Example:
//   const examples::FallingArm& e = examples::falling_arm();
//   const Model m(nofriction(load_robot(e.robot).robot));
//   FdynOptions o;  o.samples = e.samples;
//   fdyn(m, e.duration, *m.robot().configuration(e.from), VecX::Zero(m.n()), nullptr, o);
#pragma once

#include <string>

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

struct FallingArm {
  std::string robot, from;  ///< the robot and the named configuration it is released at
  double duration = 0;      ///< s
  int samples = 0;          ///< points from 0 to duration (the animation's frames)
  Provenance provenance;
};
const FallingArm& falling_arm();

}  // namespace dynlab::examples
