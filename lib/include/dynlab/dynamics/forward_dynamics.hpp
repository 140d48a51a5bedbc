// Forward dynamics: q̈ = M(q)⁻¹ (τ - C q̇ - F - G), as the toolbox's accel(), and its integration
// over time, as fdyn() (Boost.Odeint's adaptive Dormand-Prince 5(4)). fdyn also integrates the work
// of friction W(t) = ∫ q̇ᵀ τ_f dt for the energy audit, can end the run at an event (a stop
// condition crossing zero), and refuses, rather than hangs, when it needs more than a budget of q̈
// evaluations (the toolbox's Coulomb step at q̇ = 0 makes its ode45 crawl; see coulomb_velocity).
//
// Example (dynlab accel --robot puma560 --q qn --qd qz --tau 0,31.6399,6.0351,0,0.0283,0):
//   q̈ ≈ 0 (the arm holds still against gravity).
#pragma once

#include <functional>
#include <stdexcept>

#include "dynlab/dynamics/newton_euler.hpp"

namespace dynlab {

/// q̈ for applied joint torques tau. Gravity and friction as in options (default: the toolbox's,
/// both on). Throws std::runtime_error if M(q) is singular.
VecX accel(const Model& model, const VecX& q, const VecX& qd, const VecX& tau,
           const RneOptions& options = {});

/// The applied torque during fdyn: tau(t, q, qd).
using TorqueFunction = std::function<VecX(double t, const VecX& q, const VecX& qd)>;

/// A stop condition g(t, q, q̇): the run ends where g first falls from > 0 to ≤ 0.
using StopFunction = std::function<double(double t, const VecX& q, const VecX& qd)>;

struct FdynOptions {
  RneOptions dynamics;       ///< gravity, friction, motor inertia
  double abs_tol = 1e-10;    ///< integrator tolerances
  double rel_tol = 1e-10;
  int samples = 101;         ///< output rows, evenly spaced over [0, T]
  /// The Coulomb step regularised within |q̇| < coulomb_velocity (rad/s, m/s; regularised_friction.hpp):
  /// a joint the exact model holds stuck creeps slower than this instead. 0: the toolbox's step.
  double coulomb_velocity = 0;
  /// The work budget: q̈ evaluations (6 per dopri5 step). Beyond it fdyn throws FdynBudgetExceeded.
  long max_evaluations = 2'000'000;
  StopFunction stop;         ///< null: run to T
  double stop_time_tol = 1e-9;  ///< s: the event's time is located to this (bisection)
};

struct FdynResult {
  VecX t;       ///< samples x 1 (with a stop: the samples before the event, then the event's time)
  MatX q, qd;   ///< samples x n
  VecX friction_work;     ///< W(t) = ∫₀ᵗ q̇ᵀ τ_f dt at each sample (J; ≤ 0: friction takes energy out)
  bool stopped = false;   ///< the stop condition ended the run before T
  long evaluations = 0;   ///< q̈ evaluations used
};

/// fdyn needed more q̈ evaluations than options.max_evaluations (a tool maps it to exit code 2).
struct FdynBudgetExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Integrates forward dynamics from (q0, qd0) over [0, T]. A null torque means tau = 0. Friction
/// (options.dynamics.friction) is friction_regularised(q̇, options.coulomb_velocity). Throws
/// std::invalid_argument for bad sizes, T, samples or options, or a stop condition already ≤ 0 at
/// t = 0; FdynBudgetExceeded when the budget runs out; std::runtime_error for a non-finite state.
FdynResult fdyn(const Model& model, double T, const VecX& q0, const VecX& qd0,
                const TorqueFunction& torque = nullptr, const FdynOptions& options = {});

}  // namespace dynlab
