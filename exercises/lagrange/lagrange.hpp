// Exercise: the Lagrangian formulation for the planar two-link arm (lecture: "Langangian
// Formulation of Manipulator Dynamics"): L = k − u, d/dt ∂L/∂θ̇ − ∂L/∂θ = τ. Derive the formulas
// on paper, then code them.
#pragma once

#include "exercise.hpp"

namespace dynlab::exercise {

/// The arm: link masses m1, m2 (kg); l1 the length of link 1 (m); lc1, lc2 the distances from
/// joint i to link i's centre of mass (m); I1, I2 the links' inertias about their centres of mass
/// (kg m²); g (m/s²). θ1 is measured from the x axis, θ2 from link 1; gravity pulls along −y.
struct TwoLinkParameters {
  double m1 = 0, m2 = 0, l1 = 0, lc1 = 0, lc2 = 0, I1 = 0, I2 = 0, g = 0;
};

/// The inertia matrix M(θ) (2 × 2, kg m²), from the kinetic energy k = ½ θ̇ᵀ M(θ) θ̇.
Eigen::Matrix2d two_link_inertia(const TwoLinkParameters& p, double theta1, double theta2);

/// The gravity vector G(θ) = ∂u/∂θ (N·m), from the potential energy u.
Eigen::Vector2d two_link_gravity(const TwoLinkParameters& p, double theta1, double theta2);

/// The kinetic energy k(θ, θ̇) of the arm (J).
double two_link_kinetic_energy(const TwoLinkParameters& p, double theta1, double theta2,
                               double theta1_dot, double theta2_dot);

/// The Coriolis and centripetal matrix C(θ, θ̇) (2 × 2, kg m²/s) from the Christoffel symbols of
/// your M: C_kj = Σ_i ½ (∂M_kj/∂θ_i + ∂M_ki/∂θ_j − ∂M_ij/∂θ_k) θ̇_i, so that C θ̇ holds the
/// Coriolis and centripetal torques and Ṁ − 2C is skew-symmetric.
Eigen::Matrix2d two_link_coriolis(const TwoLinkParameters& p, double theta1, double theta2,
                                  double theta1_dot, double theta2_dot);

/// The joint torques τ (N·m) from the Euler-Lagrange equation d/dt ∂L/∂θ̇ − ∂L/∂θ = τ, collected
/// as τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + G(θ). theta, theta_dot, theta_ddot are (θ1, θ2), (θ̇1, θ̇2), (θ̈1, θ̈2).
Eigen::Vector2d two_link_torque(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                                const Eigen::Vector2d& theta_dot, const Eigen::Vector2d& theta_ddot);

// The second mechanism: the planar RP arm. Joint 1 is revolute (θ from the x axis), joint 2 is
// prismatic and slides link 2 along the arm; q = (θ, d), d being the distance from joint 1's axis
// to link 2's centre of mass. Change the parameters and the same derivation must still hold.

/// m1, m2 (kg); lc1 the distance from joint 1's axis to link 1's centre of mass (m); I1, I2 the
/// links' inertias about their centres of mass, about joint 1's axis direction (kg m²); g (m/s²),
/// pulling along −y.
struct RpParameters {
  double m1 = 0, m2 = 0, lc1 = 0, I1 = 0, I2 = 0, g = 0;
};

/// M(q) of the RP arm (2 × 2; M11 in kg m², M22 in kg), from k = ½ q̇ᵀ M(q) q̇.
Eigen::Matrix2d rp_inertia(const RpParameters& p, double theta, double d);

/// G(q) = ∂u/∂q of the RP arm (N·m for θ, N for d).
Eigen::Vector2d rp_gravity(const RpParameters& p, double theta, double d);

/// C(q, q̇) of the RP arm from the Christoffel symbols of your M (as two_link_coriolis).
Eigen::Matrix2d rp_coriolis(const RpParameters& p, double theta, double d, double theta_dot, double d_dot);

/// τ = M(q) q̈ + C(q, q̇) q̇ + G(q) of the RP arm: the joint torque and the slide's force (N·m, N).
/// q, q_dot, q_ddot are (θ, d), (θ̇, ḋ), (θ̈, d̈).
Eigen::Vector2d rp_torque(const RpParameters& p, const Eigen::Vector2d& q, const Eigen::Vector2d& q_dot,
                          const Eigen::Vector2d& q_ddot);

}  // namespace dynlab::exercise
