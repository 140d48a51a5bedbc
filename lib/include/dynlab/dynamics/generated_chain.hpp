// Generated serial chains of any length, for measuring how the algorithms' cost grows with n
// (issue "Newton-Euler against Lagrange, cost"): n revolute links in standard DH, each a solid box
// along its link (lib's solid_box), with seeded random lengths, twists, offsets and masses.
//
// Example:
//   const Model chain(generated_chain(8, 1));   // 8 links; the same seed gives the same robot
//   rne(chain, q, qd, qdd);                     // O(n)
//   lagrange_inverse_dynamics(chain, q, qd, qdd);  // O(n⁴)
#pragma once

#include "dynlab/model/robot.hpp"

namespace dynlab {

/// n links (1 <= n <= max_joints), from `seed`: a in [0.1, 0.5] m, d in [0, 0.2] m, alpha one of
/// 0, ±π/2, mass in [0.5, 5] kg, a box of a x 0.06 x 0.06 m about the link's middle; gravity
/// (0, 0, 9.81); no motor inertia or friction. Throws std::invalid_argument for n out of range.
Robot generated_chain(int n, unsigned seed);

}  // namespace dynlab
