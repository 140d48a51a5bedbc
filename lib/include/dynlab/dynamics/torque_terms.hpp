// The torques along a trajectory, term by term (lecture: "control signals (torques) for our robot
// to stick to a predefined trajectory"): at each sample of q(t), q̇(t), q̈(t)
//   τ(t) = M(q) q̈ + C(q, q̇) q̇ + G(q) + F(q̇)
// with M from the composite-rigid-body algorithm (motor inertia G²Jm on its diagonal), C from the
// Christoffel symbols (coriolis.hpp), G = gravload and F(q̇) = −τ_f (friction.hpp). Each term comes
// from its own algorithm, not from rne, so that their sum equalling rne(q, q̇, q̈) is a check.
//
// Example (the lecture's jtraj(qz, qr) over 2 s in 50 samples, Puma 560):
//   const Trajectory tr = jtraj(qz, qr, VecX::LinSpaced(50, 0, 2));
//   const TorqueTerms terms = torque_terms(puma, tr);
//   const PeakTorque peak = peak_torque(terms);   // joint 2 (index 1), gravity the largest term
// Cost: O(n²) per sample (CRBA and the Coriolis matrix), linear in the number of samples.
#pragma once

#include <array>
#include <string>

#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab {

/// The four terms of τ, in the order they are drawn and named.
enum class TorqueTerm { inertial, coriolis, gravity, friction };
constexpr std::array<TorqueTerm, 4> torque_term_order{TorqueTerm::inertial, TorqueTerm::coriolis,
                                                      TorqueTerm::gravity, TorqueTerm::friction};
/// "M(q)q̈", "C(q,q̇)q̇", "G(q)", "F(q̇)".
std::string torque_term_symbol(TorqueTerm term);
/// "inertial", "Coriolis and centripetal", "gravity", "friction".
std::string torque_term_name(TorqueTerm term);

/// Every term at every sample: M x n each (one row per sample, as Trajectory).
struct TorqueTerms {
  VecX t;         ///< the trajectory's times
  MatX inertial;  ///< M(q) q̈, motor inertia included
  MatX coriolis;  ///< C(q, q̇) q̇
  MatX gravity;   ///< G(q)
  MatX friction;  ///< F(q̇) = −τ_f (the torque the motor spends against friction)
  MatX total;     ///< the sum of the four, τ(t)
  const MatX& term(TorqueTerm which) const;
};

/// The terms along tr (q, qd, qdd of M x n, n = model.n()). Throws std::invalid_argument on a
/// size mismatch or a non-finite value.
TorqueTerms torque_terms(const Model& model, const Trajectory& tr);

/// The largest |τ| over every sample and joint, and the term that contributes most to it (the
/// largest term in the direction of τ).
struct PeakTorque {
  Eigen::Index sample = 0;                ///< row of the trajectory
  int joint = 0;                          ///< 0-based
  double t = 0;                           ///< its time
  double tau = 0;                         ///< τ there (signed)
  TorqueTerm term = TorqueTerm::gravity;  ///< the dominant term
  double term_value = 0;                  ///< that term's value there (signed)
};
/// Throws std::invalid_argument on an empty trajectory.
PeakTorque peak_torque(const TorqueTerms& terms);

}  // namespace dynlab
