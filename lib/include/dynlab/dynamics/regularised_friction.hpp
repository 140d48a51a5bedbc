// The friction term F(q̇) with its Coulomb step regularised (lecture: "Rigid-Body Equations of
// Motions - Friction"), for integrating through q̇ = 0. Viscous friction is the toolbox's; the
// Coulomb part is Tc·q̇/v_s within |q̇| < v_s and Tc± outside (a saturated line, continuous):
//   τ_f = -|G| (B |G| q̇ + Tc · min(1, |q̇| / v_s)),  Tc = Tc+ for q̇ > 0, Tc- for q̇ < 0.
// Its effect is bounded by v_s: a joint that the toolbox would hold stuck (|τ| < |Tc|) creeps at
// |q̇| < v_s instead, and a sliding joint feels the exact friction once |q̇| ≥ v_s. v_s = 0 is the
// toolbox's discontinuous friction().
//
// Example (v_s = 1e-3 rad/s): friction_regularised(puma, qd, 1e-3) equals friction(puma, qd)
//   wherever every |qd(i)| ≥ 1e-3, and is half the Coulomb torque at qd(i) = 5e-4.
#pragma once

#include "dynlab/model/model.hpp"

namespace dynlab {

/// One joint's regularised friction torque (link side) at velocity qd, velocity scale v_s ≥ 0.
double joint_friction_regularised(const Body& body, double qd, double velocity_scale);
/// Every joint's. Throws std::invalid_argument for a wrong size or a negative or non-finite v_s.
VecX friction_regularised(const Model& model, const VecX& qd, double velocity_scale);

}  // namespace dynlab
