// The workspace of a chain, sampled: forward kinematics (fkine.hpp) over the joints' ranges
// (model/joint_range.hpp), keeping the outermost point per direction seen from the base. What a
// drawing needs to frame every pose the arm can take, and the arm's reach.
//
// Example:
//   const Model puma(load_robot("puma560").robot);
//   const WorkspaceSample w = sample_workspace(puma);
//   w.reach;          // ≈ 0.9 m: the farthest joint origin or tool point from the base
//   w.points.size();  // at most 128: one per direction bin
#pragma once

#include <vector>

#include "dynlab/model/model.hpp"

namespace dynlab {

struct WorkspaceSample {
  /// The outermost sampled joint origin or tool point in each of 16 azimuth × 8 elevation bins
  /// about the base origin (world frame, m); empty bins are left out.
  std::vector<Vec3> points;
  double reach = 0;  ///< the largest distance of any sampled point from the base origin (m)
};

/// Samples a 9-level grid over the first three joints' ranges (the others at random) and then 256
/// random configurations, from a fixed seed: the same model gives the same points.
/// Cost: (9^min(n,3) + 256) chain_frames calls.
WorkspaceSample sample_workspace(const Model& model);

}  // namespace dynlab
