// Recursive Newton-Euler inverse dynamics (lecture: "Iterative Newton-Euler Dynamic Formulation"),
// with the toolbox's extras: motor (armature) inertia, joint friction, an end-effector wrench and
// the base wrench.
//
// Example (dynlab rne --robot puma560 --q qn --qd qz --qdd qz):
//   const Model puma(load_robot("puma560").robot);
//   NewtonEulerData data;
//   rne(puma, qn, qz, qz, {}, data);   // data.tau = [-0.0000 31.6399 6.0351 0.0000 0.0283 0]
// Cost: one outward and one inward pass, O(n); no heap allocation.
//
// The equations, numbered in the slide's order (lesson 3 prints the same numbers); newton_euler.cpp
// implements each on one line that ends with its number. Link i+1 is body i, in its frame {i}.
//  Outward iterations, i : 0 -> 5 (velocities and accelerations):
//   (1) ^{i+1}ω_{i+1}   = ^{i+1}_{i}R ^{i}ω_{i} + θ̇_{i+1} Ẑ
//   (2) ^{i+1}ω̇_{i+1}   = ^{i+1}_{i}R ^{i}ω̇_{i} + ^{i+1}_{i}R ^{i}ω_{i} × θ̇_{i+1} Ẑ
//                         + θ̈_{i+1} Ẑ
//   (3) ^{i+1}v̇_{i+1}   = ^{i+1}_{i}R (^{i}ω̇_{i} × ^{i}P_{i+1}
//                         + ^{i}ω_{i} × (^{i}ω_{i} × ^{i}P_{i+1}) + ^{i}v̇_{i})
//  (3p) a prismatic joint (no θ̇, θ̈ in (1), (2)):
//       ^{i+1}v̇_{i+1} += 2 ^{i+1}ω_{i+1} × ḋ_{i+1} Ẑ + d̈_{i+1} Ẑ
//   (4) ^{i+1}v̇_{C_{i+1}} = ^{i+1}ω̇_{i+1} × ^{i+1}P_{C_{i+1}}
//                         + ^{i+1}ω_{i+1} × (^{i+1}ω_{i+1} × ^{i+1}P_{C_{i+1}}) + ^{i+1}v̇_{i+1}
//   (5) ^{i+1}F_{i+1}   = m_{i+1} ^{i+1}v̇_{C_{i+1}}                                   (Newton)
//   (6) ^{i+1}N_{i+1}   = ^{C_{i+1}}I_{i+1} ^{i+1}ω̇_{i+1}
//                         + ^{i+1}ω_{i+1} × ^{C_{i+1}}I_{i+1} ^{i+1}ω_{i+1}            (Euler)
//  Inward iterations, i : 6 -> 1 (forces and torques):
//   (7) ^{i}f_{i} = ^{i}_{i+1}R ^{i+1}f_{i+1} + ^{i}F_{i}
//   (8) ^{i}n_{i} = ^{i}N_{i} + ^{i}_{i+1}R ^{i+1}n_{i+1} + ^{i}P_{C_i} × ^{i}F_{i}
//                   + ^{i}P_{i+1} × ^{i}_{i+1}R ^{i+1}f_{i+1}
//   (9) τ_{i} = ^{i}n_{i}ᵀ ^{i}Ẑ_{i}            (a prismatic joint: ^{i}f_{i}ᵀ ^{i}Ẑ_{i})
// The base is at rest, ω₀ = ω̇₀ = 0, and gravity enters as its upward acceleration ⁰v̇₀ = the
// toolbox's 'gravity', e.g. (0, 0, 9.81) (the lecture's trick); the tip's f, n of "link n+1" are
// fext, the wrench the end-effector exerts on the environment.
#pragma once

#include <array>
#include <optional>

#include "dynlab/model/model.hpp"

namespace dynlab {

struct RneOptions {
  std::optional<Vec3> gravity;  ///< world frame; default the robot's (the toolbox's 'gravity')
  /// Wrench [F; M] the end-effector exerts on the environment, in the last link frame (the
  /// toolbox's frame n, moment about its origin) — the toolbox's 'fext'.
  Vec6 fext = Vec6::Zero();
  bool motor_inertia = true;  ///< add G^2 Jm qdd (the toolbox does)
  bool friction = true;       ///< add the friction torque -tau_f (the toolbox does)
};

/// Every intermediate of both passes, per link i = 0..n-1 (the lecture's link i+1), each in its
/// own body frame {i} (model.hpp). Filled by rne(); fixed capacity, so it never allocates.
struct NewtonEulerData {
  int dof = 0;  ///< the model's n
  // Kinematics of each step: R[i] = ^{i}_{i-1}R (parent -> body i), P[i] = ^{i-1}P_{i}.
  std::array<Mat3, max_joints> R;
  std::array<Vec3, max_joints> P;
  // Outward iterations, (1)-(6).
  std::array<Vec3, max_joints> omega, omega_dot, v_dot, v_dot_c, F, N;
  // Inward iterations, (7)-(8): f[i], n[i] exerted on link i by link i-1.
  std::array<Vec3, max_joints> f, n;
  JointVec tau;          ///< total joint torque (rigid body + motor inertia + friction)
  JointVec tau_rigid;    ///< (9): the lecture's tau_i = n_i . Z_i (or f_i . Z_i, prismatic)
  Vec6 base_wrench;      ///< [f; n] the base exerts on link 1, frame {0}, moment about its origin
};

/// Inverse dynamics at one state. q, qd, qdd have n values each; throws std::invalid_argument on a
/// wrong size or a non-finite value.
void rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options, NewtonEulerData& data);

/// Convenience form returning tau (allocates the result).
VecX rne(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
         const RneOptions& options = {});

/// Trajectory form: q, qd, qdd are M x n (one row per step); returns M x n torques. If
/// base_wrenches is given it receives M x 6 base wrenches.
MatX rne_trajectory(const Model& model, const MatX& q, const MatX& qd, const MatX& qdd,
                    const RneOptions& options = {}, MatX* base_wrenches = nullptr);

}  // namespace dynlab
