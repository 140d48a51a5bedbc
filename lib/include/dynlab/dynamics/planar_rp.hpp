// The Lagrangian formulation worked by hand for the planar RP arm (lecture: "Langangian
// Formulation of Manipulator Dynamics", the second mechanism; Spong, Hutchinson & Vidyasagar):
// a revolute joint θ at the base and a prismatic joint d along the arm, with q = (θ, d):
//
//   k = ½ (m1 lc1² + I1 + I2 + m2 d²) θ̇² + ½ m2 ḋ²
//   u = (m1 lc1 + m2 d) g sin θ
//   M = [m1 lc1² + I1 + I2 + m2 d², 0; 0, m2]       (only M11 depends on q: ∂M11/∂d = 2 m2 d)
//   C = [m2 d ḋ, m2 d θ̇; −m2 d θ̇, 0]                (the Christoffel symbols of M)
//   G = [(m1 lc1 + m2 d) g cos θ, m2 g sin θ]
//
// θ is measured from the x axis of frame {0}, gravity pulls along −y0; d is the distance from
// joint 1's axis to link 2's centre of mass, along the arm. planar_rp_robot() builds the same arm
// as a model, so that Newton-Euler checks the hand derivation.
//
// Example:
//   const PlanarRpParameters p{2, 1, 0.3, 0.05, 0.02, 9.81};
//   planar_rp_dynamics(p, {0, 0.5}, {1, 0}, {0, 0}).C(0, 1);   // m2 d θ̇ = 0.5
#pragma once

#include "dynlab/model/robot.hpp"

namespace dynlab {

/// The parameters of a planar RP arm.
struct PlanarRpParameters {
  double m1 = 0, m2 = 0;  ///< link masses (kg)
  double lc1 = 0;         ///< joint 1's axis to link 1's centre of mass, along the arm (m)
  double I1 = 0, I2 = 0;  ///< inertias about the centres of mass, joint 1's axis direction (kg m²)
  double g = 0;           ///< gravitational acceleration (m/s²), pulling along −y0
};

/// How closely a hand derivation must agree with lib's general algorithms (Newton-Euler, the
/// autodiff Lagrange code): |hand − general| <= abs + rel |general|, element by element. Both
/// are exact formulas in doubles, so only rounding separates them.
inline constexpr double derivation_abs_tol = 1e-9, derivation_rel_tol = 1e-9;

/// Every step of the derivation at (q, q̇, q̈), q = (θ, d), as numbers.
struct PlanarRpTerms {
  double k = 0, u = 0, L = 0;                           ///< energies (J), u zero at joint 1's height
  Eigen::Vector2d dL_dqd = Eigen::Vector2d::Zero();      ///< ∂L/∂q̇ (= M q̇)
  Eigen::Vector2d ddt_dL_dqd = Eigen::Vector2d::Zero();  ///< d/dt ∂L/∂q̇
  Eigen::Vector2d dL_dq = Eigen::Vector2d::Zero();       ///< ∂L/∂q = ∂k/∂q − ∂u/∂q
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  Eigen::Vector2d G = Eigen::Vector2d::Zero();
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();  ///< d/dt ∂L/∂q̇ − ∂L/∂q (= M q̈ + C q̇ + G)
};

/// M(q) (lecture: "Inertia matrix"). Example: d = 0 leaves M11 = m1 lc1² + I1 + I2. Cost: O(1).
Eigen::Matrix2d planar_rp_inertia(const PlanarRpParameters& p, const Eigen::Vector2d& q);
/// C(q, q̇) from the Christoffel symbols (lecture: "Coriolis matrix"). Cost: O(1).
Eigen::Matrix2d planar_rp_coriolis(const PlanarRpParameters& p, const Eigen::Vector2d& q,
                                   const Eigen::Vector2d& qd);
/// G(q) = ∂u/∂q (lecture: "Gravity term"). Example: θ = 0: G2 = 0 (the slide is horizontal).
Eigen::Vector2d planar_rp_gravity(const PlanarRpParameters& p, const Eigen::Vector2d& q);
/// The closed form at (q, q̇, q̈). Cost: O(1).
PlanarRpTerms planar_rp_dynamics(const PlanarRpParameters& p, const Eigen::Vector2d& q,
                                 const Eigen::Vector2d& qd, const Eigen::Vector2d& qdd);

/// The same arm as a model (standard DH, base = trotx(π/2) as twolink, so that the world's
/// upward g lies along y0): link 1 a slender rod whose centre is lc1 along the arm, link 2 a
/// slender rod centred on its frame, which slides d along the arm; no motors or friction.
/// Throws std::invalid_argument naming the first parameter that is negative or not finite, or
/// a mass that is not positive.
Robot planar_rp_robot(const PlanarRpParameters& p);

}  // namespace dynlab
