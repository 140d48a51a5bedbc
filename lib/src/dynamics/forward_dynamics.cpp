// Forward dynamics: solve M(q) q̈ = τ + τ_f - (C q̇ + G) with the bias from rne(q, q̇, 0) and the
// friction τ_f (regularised_friction.hpp), then integrate [q; q̇; W] with Boost.Odeint (adaptive
// Dormand-Prince 5(4), dense output), step by step so that a budget and a stop event can end it.
#include "dynlab/dynamics/forward_dynamics.hpp"

#include <Eigen/Cholesky>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <string>

#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/regularised_friction.hpp"
#include "dynlab/kinematics/fkine.hpp"

namespace dynlab {

VecX accel(const Model& model, const VecX& q, const VecX& qd, const VecX& tau,
           const RneOptions& options) {
  check_size(model, tau, "tau");
  const VecX bias = rne(model, q, qd, VecX::Zero(model.n()), options);  // C q̇ + F + G (+ fext)
  InertiaOptions inertia_options;
  inertia_options.motor_inertia = options.motor_inertia;
  const MatX M = inertia(model, q, inertia_options);
  const Eigen::LDLT<MatX> ldlt(M);
  const double smallest = ldlt.vectorD().cwiseAbs().minCoeff();
  if (ldlt.info() != Eigen::Success || !(smallest > 1e-12 * M.diagonal().cwiseAbs().maxCoeff()))
    throw std::runtime_error("accel: the inertia matrix M(q) is singular at this configuration "
                             "(a joint moves no mass and has no motor inertia)");
  return ldlt.solve(tau - bias);
}

namespace {

using State = std::vector<double>;  // [q; q̇; W]

void check_options(double T, const FdynOptions& o) {
  if (!(T > 0) || !std::isfinite(T) || o.samples < 2)
    throw std::invalid_argument("fdyn: T must be finite and > 0, and samples >= 2");
  if (!(o.coulomb_velocity >= 0) || !std::isfinite(o.coulomb_velocity))
    throw std::invalid_argument("fdyn: coulomb_velocity must be finite and >= 0");
  if (o.max_evaluations < 1 || !(o.stop_time_tol > 0))
    throw std::invalid_argument("fdyn: max_evaluations must be >= 1 and stop_time_tol > 0");
}

/// The right-hand side d/dt [q; q̇; W] = [q̇; q̈; q̇ᵀ τ_f], counting evaluations against the budget.
struct Rhs {
  const Model& model;
  const TorqueFunction& torque;
  const FdynOptions& options;
  RneOptions rigid;  // options.dynamics without friction: τ_f is added to τ instead
  long* evaluations;

  void operator()(const State& x, State& dxdt, double t) const {
    if (++*evaluations > options.max_evaluations)
      throw FdynBudgetExceeded("fdyn: more than " + std::to_string(options.max_evaluations) +
                               " evaluations of q̈ before t = " + std::to_string(t) +
                               " s (a stiff or discontinuous model; try coulomb_velocity > 0)");
    const int n = model.n();
    const VecX q = Eigen::Map<const VecX>(x.data(), n);
    const VecX qd = Eigen::Map<const VecX>(x.data() + n, n);
    const VecX tau = torque ? torque(t, q, qd) : VecX::Zero(n);
    const VecX tau_f = options.dynamics.friction
                           ? friction_regularised(model, qd, options.coulomb_velocity)
                           : VecX::Zero(n);
    const VecX qdd = accel(model, q, qd, tau + tau_f, rigid);  // M q̈ = τ + τ_f − C q̇ − G
    for (int i = 0; i < n; ++i) {
      dxdt[static_cast<std::size_t>(i)] = qd(i);
      dxdt[static_cast<std::size_t>(n + i)] = qdd(i);
    }
    dxdt[static_cast<std::size_t>(2 * n)] = qd.dot(tau_f);  // dW/dt = q̇ᵀ τ_f
  }
};

/// Appends the state x at time t as the next row of out.
void record(FdynResult& out, Eigen::Index row, double t, const State& x, int n) {
  out.t(row) = t;
  out.q.row(row) = Eigen::Map<const VecX>(x.data(), n).transpose();
  out.qd.row(row) = Eigen::Map<const VecX>(x.data() + n, n).transpose();
  out.friction_work(row) = x[static_cast<std::size_t>(2 * n)];
}

double stop_value(const StopFunction& stop, double t, const State& x, int n) {
  return stop(t, Eigen::Map<const VecX>(x.data(), n), Eigen::Map<const VecX>(x.data() + n, n));
}

}  // namespace

FdynResult fdyn(const Model& model, double T, const VecX& q0, const VecX& qd0,
                const TorqueFunction& torque, const FdynOptions& options) {
  check_size(model, q0, "q0");
  check_size(model, qd0, "qd0");
  check_options(T, options);
  const int n = model.n();
  FdynResult out;
  RneOptions rigid = options.dynamics;
  rigid.friction = false;
  const Rhs rhs{model, torque, options, rigid, &out.evaluations};

  State x(static_cast<std::size_t>(2 * n + 1), 0.0);
  Eigen::Map<VecX>(x.data(), n) = q0;
  Eigen::Map<VecX>(x.data() + n, n) = qd0;
  if (options.stop && !(stop_value(options.stop, 0.0, x, n) > 0))
    throw std::invalid_argument("fdyn: the stop condition already holds at t = 0");

  const VecX times = VecX::LinSpaced(options.samples, 0.0, T);
  out.t.resize(options.samples);
  out.q.resize(options.samples, n);
  out.qd.resize(options.samples, n);
  out.friction_work.resize(options.samples);
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(options.abs_tol, options.rel_tol,
                                           odeint::runge_kutta_dopri5<State>());
  stepper.initialize(x, 0.0, T / (options.samples - 1));
  Eigen::Index row = 0;
  State xs(x.size());
  while (row < options.samples) {
    const auto [t0, t1] = stepper.do_step(rhs);
    for (double v : stepper.current_state())
      if (!std::isfinite(v)) throw std::runtime_error("fdyn: the state became non-finite");
    double t_end = t1;  // the event's time, if it happens in this step
    bool event = false;
    if (options.stop && !(stop_value(options.stop, t1, stepper.current_state(), n) > 0)) {
      double lo = t0, hi = t1;  // g > 0 at lo, ≤ 0 at hi: bisect on the dense output
      while (hi - lo > options.stop_time_tol) {
        const double mid = 0.5 * (lo + hi);
        stepper.calc_state(mid, xs);
        (stop_value(options.stop, mid, xs, n) > 0 ? lo : hi) = mid;
      }
      t_end = hi;
      event = t_end < T;
    }
    while (row < options.samples && times(row) <= t_end && !(event && times(row) >= t_end)) {
      stepper.calc_state(times(row), xs);
      record(out, row, times(row), xs, n);
      ++row;
    }
    if (event) {
      stepper.calc_state(t_end, xs);
      record(out, row, t_end, xs, n);
      ++row;
      out.stopped = true;
      break;
    }
  }
  out.t.conservativeResize(row);
  out.q.conservativeResize(row, n);
  out.qd.conservativeResize(row, n);
  out.friction_work.conservativeResize(row);
  return out;
}

}  // namespace dynlab
