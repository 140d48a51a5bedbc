// Static forces anywhere on the arm (lecture: "Static Forces", beyond the tip): a wrench W = [F; M]
// applied at a point fixed on link k needs τ = J_Pᵀ W, with J_P the geometric Jacobian of that
// point (its columns beyond joint k are zero: a force on link k loads joints 1..k only). The sign
// is statics()'s, the lecture's τ = Jᵀ F_tip.
//
// Example (Puma 560 at qn, a 10 N push along world x at the middle of link 2):
//   statics_on_link(puma, qn, 1, Vec3(-0.2159, 0, 0), Vec6(10, 0, 0, 0, 0, 0));  // τ₃..τ₆ = 0
#pragma once

#include "dynlab/model/model.hpp"

namespace dynlab {

/// τ (n values) for the wrench W = [F; M] (world frame, M about the point) at `point` given in
/// link k's own frame (the toolbox's DH frame k, where the link's COM r is given; k is 0-based).
/// Throws std::invalid_argument for k out of range or a wrong size of q.
VecX statics_on_link(const Model& model, const VecX& q, int k, const Vec3& point,
                     const Vec6& wrench);

}  // namespace dynlab
