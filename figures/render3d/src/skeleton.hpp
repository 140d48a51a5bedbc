// Private: a robot's skeleton (render3d's robot drawing), built from its joint axes.
#pragma once

#include "geometry.hpp"

namespace dynlab::render3d::detail {

/// Tessellates one robot into g (links, housings, pedestal, flange) and its frame triads into
/// overlay (or g when the robot is a ghost); adds its framing and must-see points to out.
void build_robot(const RobotItem& R, BuiltScene& out, Group& g, Group& overlay, bool has_ground,
                 double ground_z);

}  // namespace dynlab::render3d::detail
