// The statics arm at a bent pose (force_ellipse.hpp).
#include "dynlab/examples/force_ellipse.hpp"

#include <cmath>

namespace dynlab::examples {

const ForceEllipseArm& force_ellipse_arm() {
  static const ForceEllipseArm example = [] {
    ForceEllipseArm e;
    e.l1 = statics_arm().l1;
    e.l2 = statics_arm().l2;
    e.theta = Eigen::Vector2d(M_PI / 6, M_PI / 2);
    e.pose = {Source::ours,
              "the lecture's pose is singular; 30° and 90° are the courseware's choice"};
    return e;
  }();
  return example;
}

}  // namespace dynlab::examples
