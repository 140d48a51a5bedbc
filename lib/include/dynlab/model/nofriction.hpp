// The toolbox's nofriction(): the same robot without its Coulomb friction (viscous kept), or with
// 'all' without any friction. Forward dynamics of the Puma needs it: the Coulomb step at q̇ = 0
// makes the ODE stiff: fdyn of the full Puma from qz did not finish 2 s of motion in 100 s of
// computing (measured, tolerances 1e-8), without it 1 ms (Corke, "Robotics,
// Vision and Control", fdyn: "p560.nofriction().fdyn(...)").
//
// Example:
//   const Model falling(nofriction(load_robot("puma560").robot));   // B kept, Tc+ = Tc- = 0
//   fdyn(falling, 2.0, qz, VecX::Zero(6));                          // the arm falls, damped
#pragma once

#include "dynlab/model/robot.hpp"

namespace dynlab {

enum class FrictionRemoved {
  coulomb,  ///< Tc+ and Tc- set to 0, viscous B kept (the toolbox's nofriction())
  all,      ///< B as well (the toolbox's nofriction('all'))
};

/// The robot with the friction `removed` set to zero on every link; everything else unchanged.
Robot nofriction(Robot robot, FrictionRemoved removed = FrictionRemoved::coulomb);

}  // namespace dynlab
