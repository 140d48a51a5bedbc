// The joint step at one joint value (parent_from_body.hpp): θ, cos θ, sin θ, then the in-place
// step that rne, the CRBA and chain_frames inline.
#include "dynlab/kinematics/parent_from_body.hpp"

namespace dynlab {

Transform parent_from_body(const Body& body, double q) {
  Transform X;
  parent_from_body(body, joint_angle(body, q), X);
  return X;
}

}  // namespace dynlab
