// Forward kinematics: the pose of every frame of the chain (lecture: the transforms ^{i}_{i+1}T
// that the Newton-Euler outward iteration walks along).
//
// Example (dynlab fkine --robot puma560 --q qn):
//   Model puma(load_robot("puma560").robot);
//   Transform T = fkine(puma, puma.robot().configuration("qn"));  // base * A1 ... A6 * tool
#pragma once

#include <array>

#include "dynlab/kinematics/parent_from_body.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab {

/// World poses of all frames at one configuration, in fixed-capacity arrays (no allocation).
struct ChainFrames {
  int n = 0;
  std::array<Transform, max_joints> body;  ///< world <- {i}: frame on joint i, z along its axis
  std::array<Transform, max_joints> link;  ///< world <- link frame i (the toolbox's DH frame i)
  Transform base;                          ///< world <- {0}
  Transform tool;                          ///< world <- tool frame (fkine's result)
};

/// Poses of every frame at q (size n). Throws std::invalid_argument on a wrong size.
ChainFrames chain_frames(const Model& model, const VecX& q);
void chain_frames(const Model& model, const VecX& q, ChainFrames& out);

/// The end-effector pose base * A1 ... An * tool, as the toolbox's fkine.
Transform fkine(const Model& model, const VecX& q);

// parent_from_body(body, q), the step that chain_frames composes: kinematics/parent_from_body.hpp.

/// Throws std::invalid_argument("q has 5 values; puma560 has 6 joints") when sizes differ.
void check_size(const Model& model, const VecX& v, const char* what);

}  // namespace dynlab
