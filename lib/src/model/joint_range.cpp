// The one choice of a joint's range when the robot file gives no limits.
#include "dynlab/model/joint_range.hpp"

#include <cmath>

namespace dynlab {

JointLimits default_revolute_range() { return {-M_PI, M_PI}; }

JointLimits default_prismatic_range() { return {0.3, 1.2}; }

JointLimits joint_range(const Link& link) {
  if (link.qlim) return *link.qlim;
  return link.type == JointType::revolute ? default_revolute_range() : default_prismatic_range();
}

double joint_range_at(const JointLimits& range, double u) {
  return range.lower + u * (range.upper - range.lower);
}

}  // namespace dynlab
