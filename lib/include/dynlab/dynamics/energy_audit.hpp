// The energy audit of a free motion (lecture: "Langangian Formulation", L = k − u): without torque
// and friction the total energy E = k + u of a forward-dynamics run stays at E₀ up to the
// integrator's error. A wrong term in M, C or G breaks it at order one, so the lib tests and the
// Lagrange lesson both check fdyn with it. With friction on (τ still 0) the energy lost is the
// friction's work: E(t) = E₀ + W(t), W = ∫ q̇ᵀ τ_f dt as fdyn integrates it (FdynResult::friction_work).
//
// Example:
//   const Model two(load_robot("twolink").robot);
//   FdynOptions free;  free.dynamics.friction = false;
//   const FdynResult r = fdyn(two, 2.0, *two.robot().configuration("qn"), VecX::Ones(2), nullptr, free);
//   const EnergyAudit a = energy_audit(two, r);
//   a.conserved();   // true: a.drift ≈ 1e-9 J while a.scale ≈ 50 J is traded between k and u
#pragma once

#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/lagrange.hpp"

namespace dynlab {

struct EnergyAudit {
  VecX kinetic, potential;  ///< k and u at every sample of the run (J)
  double E0 = 0;            ///< k + u at the first sample (J)
  VecX work;                ///< W, the work of friction at every sample (J; zeros if the run has none)
  double drift = 0;         ///< the largest |k + u − E₀ − W| over the samples (J)
  double scale = 0;         ///< the energy traded: max k + (max u − min u) + max |W| (J)
  /// The allowed drift: 1e-6 of the energy traded, plus the rounding of k + u (1e-12 |E₀|). dopri5
  /// at tolerances 1e-10 drifts about 1e-10 of the scale: a margin of 10⁴.
  double bound = 0;
  bool conserved() const { return drift <= bound; }
};

/// The relative part of EnergyAudit::bound: 1e-6 of the energy traded.
constexpr double energy_drift_allowed = 1e-6;
/// The rounding part of EnergyAudit::bound: 1e-12 of |E₀|.
constexpr double energy_rounding_allowed = 1e-12;

/// k and u along the run (lagrange_energies at each sample) and their drift from E₀ + W. The run
/// must have τ = 0 for conserved() to mean anything (the work of τ is not counted). Throws std::invalid_argument for a run
/// without samples. Cost: one lagrange_energies per sample, O(n) each.
EnergyAudit energy_audit(const Model& model, const FdynResult& run, const LagrangeOptions& options = {});

}  // namespace dynlab
