// The picture of a case's robot in report.html: a 3D rendering (figures/render3d, OSMesa), or,
// where the grader was built without OSMesa (DYNLAB_RENDER3D=OFF: distributions whose Mesa no
// longer ships it) or the environment says DYNLAB_RENDER3D=off, a 2D side view of the chain's
// joint origins drawn with plot2d, with a sentence saying why.
#pragma once

#include <string>

#include "dynlab/grader/grade.hpp"

namespace dynlab::grader {

/// True where report pictures are rendered in 3D: the grader has render3d and the environment
/// does not turn it off (DYNLAB_RENDER3D=off).
bool render3d_available();

/// The HTML of the robot at the case's configuration (inputs "robot" and "q"): an image, and
/// for the 2D fallback a note under it; empty when the case has no robot or drawing fails.
std::string robot_picture(const CaseResult& c);

}  // namespace dynlab::grader
