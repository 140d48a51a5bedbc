// Lecture: "Friction" — τ_f = -|G| (B |G| q̇ + Tc), with the Coulomb step at q̇ = 0 replaced by a
// line of slope Tc / v_s within |q̇| < v_s (regularised_friction.hpp).
#include "dynlab/dynamics/regularised_friction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/friction.hpp"
#include "dynlab/kinematics/fkine.hpp"

namespace dynlab {

double joint_friction_regularised(const Body& body, double qd, double velocity_scale) {
  if (!(velocity_scale > 0)) return joint_friction(body, qd);  // the toolbox's step
  const double Tc = qd > 0 ? body.Tc_pos_link : qd < 0 ? body.Tc_neg_link : 0.0;
  const double share = std::min(1.0, std::abs(qd) / velocity_scale);  // min(1, |q̇| / v_s)
  return -(body.B_link * qd + Tc * share);  // τ_f = -(B G² q̇ + |G| Tc · share)
}

VecX friction_regularised(const Model& model, const VecX& qd, double velocity_scale) {
  check_size(model, qd, "qd");
  if (!(velocity_scale >= 0) || !std::isfinite(velocity_scale))
    throw std::invalid_argument("friction_regularised: the velocity scale must be finite and >= 0");
  VecX tau_f(model.n());
  for (int i = 0; i < model.n(); ++i)
    tau_f(i) = joint_friction_regularised(model.body(i), qd(i), velocity_scale);
  return tau_f;
}

}  // namespace dynlab
