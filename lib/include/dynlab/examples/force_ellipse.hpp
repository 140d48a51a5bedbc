// The two-link arm of the statics example at a bent pose, for its force ellipse (lecture: "Static
// Forces"): the example's own pose, θ₁ = θ₂ = 0, is outstretched and singular (the ellipse is
// infinite along the arm), so the figure adds a bent one.
#pragma once

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

struct ForceEllipseArm {
  double l1 = 0, l2 = 0;                            ///< the statics example's links (m)
  Eigen::Vector2d theta = Eigen::Vector2d::Zero();  ///< rad
  Provenance pose;
};
const ForceEllipseArm& force_ellipse_arm();

}  // namespace dynlab::examples
