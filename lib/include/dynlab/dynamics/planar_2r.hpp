// The Lagrangian formulation worked by hand for the planar two-link arm (lecture: "Langangian
// Formulation of Manipulator Dynamics", applied to the textbook example; Spong, Hutchinson &
// Vidyasagar), as closed-form formulas of m1, m2, l1, lc1, lc2, I1, I2, g and θ1, θ2, θ̇1, θ̇2:
//
//   k1 = ½ m1 lc1² θ̇1² + ½ I1 θ̇1²
//   k2 = ½ m2 (l1² θ̇1² + lc2² (θ̇1+θ̇2)² + 2 l1 lc2 c2 θ̇1 (θ̇1+θ̇2)) + ½ I2 (θ̇1+θ̇2)²
//   u1 = m1 g lc1 s1,   u2 = m2 g (l1 s1 + lc2 s12),   L = k1 + k2 - u1 - u2
//   M11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 c2) + I1 + I2
//   M12 = M21 = m2 (lc2² + l1 lc2 c2) + I2,   M22 = m2 lc2² + I2
//   h = -m2 l1 lc2 s2,   C = [h θ̇2, h (θ̇1+θ̇2); -h θ̇1, 0]
//   G1 = (m1 lc1 + m2 l1) g c1 + m2 lc2 g c12,   G2 = m2 lc2 g c12
//
// θ1 is measured from the x axis of frame {0}, θ2 from link 1; gravity pulls along -y0. The
// general code (lagrange.hpp) computes the same numbers for the twolink model.
//
// Example (the lesson prints these step by step):
//   const Model two(load_robot("twolink").robot);
//   const Planar2rParameters p = planar_2r_parameters(two);  // 1 1 1 0.5 0.5 0 0 9.81
//   const Planar2rTerms t = planar_2r_dynamics(p, {M_PI / 6, -M_PI / 6}, {1, 0}, {0, 0});
//   t.M(0, 0);  // m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 c2) = 0.25 + 1.25 + cos(pi/6) = 2.3660
//   t.k1;       // ½ m1 lc1² θ̇1² = 0.125
#pragma once

#include "dynlab/model/model.hpp"

namespace dynlab {

/// The textbook's parameters of a planar two-link arm.
struct Planar2rParameters {
  double m1 = 0, m2 = 0;    ///< link masses (kg)
  double l1 = 0;            ///< length of link 1, joint 1 to joint 2 (m)
  double lc1 = 0, lc2 = 0;  ///< joint i to the centre of mass of link i, along the link (m)
  double I1 = 0, I2 = 0;    ///< inertia of link i about its centre of mass, joint-axis direction (kg m²)
  double g = 0;             ///< gravitational acceleration (m/s²), pulling along -y0
};

/// Reads the parameters off a compiled planar 2R model such as `twolink`: two revolute joints
/// without offsets, body frame {1} = frame {0} (up to a shift along the axis), {2} = {1} shifted
/// by l1 along x1 (parallel axes), each centre of mass on its link's x axis, no armature, and
/// gravity in the plane along y0 (for twolink, base = trotx(pi/2) turns the world's upward
/// [0 0 9.81] into [0 9.81 0] in {0}). Example: twolink gives m1 = m2 = 1, l1 = 1,
/// lc1 = lc2 = 0.5, I1 = I2 = 0, g = 9.81. Cost: O(1).
/// Throws std::invalid_argument naming the first condition the model does not meet.
Planar2rParameters planar_2r_parameters(const Model& model);

/// The arm of parameters p as a model, the inverse of planar_2r_parameters (which reads p back):
/// base = trotx(π/2) and gravity as twolink, link 1 of length l1 and link 2 ending at its centre
/// of mass (its length does not enter the dynamics), each a slender rod along its x axis whose
/// inertia about z is I1 or I2. Throws std::invalid_argument naming the first parameter that is
/// negative or not finite, a mass that is not positive, or lc1 beyond l1.
Robot planar_2r_robot(const Planar2rParameters& p);

/// M(θ), 2 x 2 (lecture: "Inertia matrix"). Example: twolink at θ2 = 0: [[2.5 0.75]; [0.75 0.25]].
/// Cost: O(1).
Eigen::Matrix2d planar_2r_inertia(const Planar2rParameters& p, const Eigen::Vector2d& theta);

/// C(θ, θ̇), 2 x 2, the Christoffel-symbol form with h = -m2 l1 lc2 s2 (lecture: "Coriolis
/// matrix"). Example: twolink at θ2 = pi/2, θ̇ = [1 0]: [[0 -0.5]; [0.5 0]]. Cost: O(1).
Eigen::Matrix2d planar_2r_coriolis(const Planar2rParameters& p, const Eigen::Vector2d& theta,
                                   const Eigen::Vector2d& thetad);

/// G(θ), 2 values (lecture: "Gravity term"). Example: twolink at θ = 0: [19.62 4.905].
/// Cost: O(1).
Eigen::Vector2d planar_2r_gravity(const Planar2rParameters& p, const Eigen::Vector2d& theta);

/// Every step of the derivation, as numbers, in the order a lesson prints them.
struct Planar2rTerms {
  // L = k - u (lecture: "L = kinetic - potential energy")
  double k1 = 0, k2 = 0;  ///< kinetic energies of links 1 and 2 (J)
  double u1 = 0, u2 = 0;  ///< potential energies of links 1 and 2 (J), zero at joint 1's height
  double k = 0, u = 0, L = 0;
  // Euler-Lagrange equation d/dt ∂L/∂θ̇ - ∂L/∂θ = τ
  Eigen::Vector2d dL_dthetad = Eigen::Vector2d::Zero();      ///< ∂L/∂θ̇ (= M θ̇)
  Eigen::Vector2d ddt_dL_dthetad = Eigen::Vector2d::Zero();  ///< d/dt ∂L/∂θ̇
  Eigen::Vector2d dL_dtheta = Eigen::Vector2d::Zero();       ///< ∂L/∂θ = ∂k/∂θ - ∂u/∂θ
  // Collected into τ = M θ̈ + C θ̇ + G
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  double h = 0;  ///< -m2 l1 lc2 s2
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  Eigen::Vector2d G = Eigen::Vector2d::Zero();
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();  ///< d/dt ∂L/∂θ̇ - ∂L/∂θ (= M θ̈ + C θ̇ + G)
};

/// The closed form at (θ, θ̇, θ̈). Example: at rest, tau = G and k1 = k2 = 0. Cost: O(1).
Planar2rTerms planar_2r_dynamics(const Planar2rParameters& p, const Eigen::Vector2d& theta,
                                 const Eigen::Vector2d& thetad, const Eigen::Vector2d& thetadd);

}  // namespace dynlab
