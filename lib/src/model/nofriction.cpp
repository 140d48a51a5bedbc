// The toolbox's nofriction(): friction parameters zeroed (nofriction.hpp).
#include "dynlab/model/nofriction.hpp"

namespace dynlab {

Robot nofriction(Robot robot, FrictionRemoved removed) {
  for (Link& link : robot.links) {
    link.dyn.Tc_pos = 0;
    link.dyn.Tc_neg = 0;
    if (removed == FrictionRemoved::all) link.dyn.B = 0;
  }
  robot.comment += robot.comment.empty() ? "" : "; ";
  robot.comment += removed == FrictionRemoved::all ? "all friction removed (nofriction('all'))"
                                                   : "Coulomb friction removed (nofriction())";
  return robot;
}

}  // namespace dynlab
