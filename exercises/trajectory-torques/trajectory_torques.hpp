// Exercise: the torques along a real trajectory (lecture: "control signals (torques) for our robot
// to stick to a predefined trajectory"): the toolbox's jtraj(q0, q1, t) with t in seconds, so that
// q̇ and q̈ are real rates, then at every sample Q = M(q)q̈ + C(q,q̇)q̇ + G(q) + F(q̇), term by term,
// and the largest torque with the joint and the term that cause it. The grader hands you a correct
// rigid-body rne (as in the equations-of-motion exercise); the friction and motor parameters are
// the robot's, read from model.robot().links[i].dyn as in the toolbox-dynamics exercise.
#pragma once

#include <functional>

#include "dynlab/model/model.hpp"
#include "exercise.hpp"

namespace dynlab::exercise {

/// τ = rne(q, q̇, q̈, gravity): rigid-body inverse dynamics, no motors and no friction; gravity is
/// the base's upward acceleration in frame {0} (model.gravity_base(); zero vector: no gravity).
using InverseDynamics =
    std::function<VecX(const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& gravity)>;

/// A sampled motion: one row per time, one column per joint (M x n each).
struct Motion {
  MatX q;    ///< rad (m for a prismatic joint)
  MatX qd;   ///< per second
  MatX qdd;  ///< per second squared
};

/// The toolbox's jtraj(q0, q1, t) with a time vector in seconds, t(0) = 0 and T = t(end): the
/// quintic from rest to rest, zero accelerations at both ends. With s = t / T in [0, 1],
///   q(t) = q0 + (q1 − q0)(10 s³ − 15 s⁴ + 6 s⁵),
/// and q̇ = dq/ds · ds/dt, q̈ = d²q/ds² · (ds/dt)², ds/dt = 1/T. Write the polynomial yourself.
Motion jtraj_seconds(const VecX& q0, const VecX& q1, const VecX& t);

/// The four terms of τ at one sample (n values each, N·m).
struct Terms {
  VecX inertial;  ///< M(q) q̈, the motors' G²Jm on M's diagonal (the toolbox's itorque)
  VecX coriolis;  ///< C(q, q̇) q̇
  VecX gravity;   ///< G(q), with g = model.gravity_base()
  VecX friction;  ///< F(q̇) = −τ_f, τ_f = −|G| (B |G| q̇ + Tc), Tc = Tc+ (q̇ > 0), Tc− (q̇ < 0), 0 at rest
};

/// M q̈, C q̇, G and F at (q, q̇, q̈), from rne and the robot's motor parameters.
Terms torque_terms(const InverseDynamics& rne, const Model& model, const VecX& q, const VecX& qd,
                   const VecX& qdd);

/// The largest |τ| along a motion, τ = M q̈ + C q̇ + G + F.
struct Peak {
  double t = 0;           ///< its time (s)
  int joint = 0;          ///< its joint, counted from 1 as the lecture does
  double tau = 0;         ///< τ there (signed, N·m)
  int term = 0;           ///< the term that contributes most in τ's direction: 1 M q̈, 2 C q̇, 3 G, 4 F
  double term_value = 0;  ///< that term's value there (signed, N·m)
};

/// Along jtraj_seconds(q0, q1, t): the sample and joint of the largest |τ|, and the term with the
/// largest value times the sign of τ there (the one that pushes τ to its peak).
Peak peak_torque(const InverseDynamics& rne, const Model& model, const VecX& q0, const VecX& q1,
                 const VecX& t);

}  // namespace dynlab::exercise
