// Lecture: "Langangian Formulation": E = k + u is conserved along a free motion, and falls by the
// work of friction along a damped one; its drift from E₀ + W.
#include "dynlab/dynamics/energy_audit.hpp"

#include <cmath>
#include <stdexcept>

namespace dynlab {

EnergyAudit energy_audit(const Model& model, const FdynResult& run, const LagrangeOptions& options) {
  const Eigen::Index samples = run.t.size();
  if (samples == 0 || run.q.rows() != samples || run.qd.rows() != samples)
    throw std::invalid_argument("energy_audit: the run has no samples, or q, qd and t differ in length");
  EnergyAudit a;
  a.kinetic.resize(samples);
  a.potential.resize(samples);
  for (Eigen::Index s = 0; s < samples; ++s) {
    const LagrangeEnergies e =
        lagrange_energies(model, run.q.row(s).transpose(), run.qd.row(s).transpose(), options);
    a.kinetic(s) = e.kinetic;  // k
    a.potential(s) = e.potential;  // u
  }
  a.work = run.friction_work.size() == samples ? run.friction_work : VecX::Zero(samples);
  const VecX E = a.kinetic + a.potential;  // E = k + u
  a.E0 = E(0);
  a.drift = (E.array() - a.E0 - a.work.array()).abs().maxCoeff();  // E(t) = E₀ + W(t)
  a.scale = a.kinetic.maxCoeff() + (a.potential.maxCoeff() - a.potential.minCoeff()) +
            a.work.cwiseAbs().maxCoeff();
  a.bound = energy_drift_allowed * a.scale + energy_rounding_allowed * std::abs(a.E0);
  return a;
}

}  // namespace dynlab
