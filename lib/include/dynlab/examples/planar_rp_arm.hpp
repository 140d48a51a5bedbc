// The Lagrangian formulation's second mechanism (issue 18, "Lagrange in full"): a planar RP arm,
// a revolute joint and a prismatic slide along the arm. The lecture derives no RP arm, so its
// numbers are the courseware's: the twolink arm's masses and |g|, small link inertias, and a
// pose with the slide out.
//
// Example:
//   const examples::PlanarRpArm& e = examples::planar_rp_arm();
//   planar_rp_dynamics(e.parameters, e.q, qd, qdd);   // lesson-lagrange --mechanism rp
#pragma once

#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

struct PlanarRpArm {
  PlanarRpParameters parameters;
  Eigen::Vector2d q = Eigen::Vector2d::Zero();  ///< (θ rad, d m)
  Provenance provenance;
};
const PlanarRpArm& planar_rp_arm();

}  // namespace dynlab::examples
