// dynlab rne, gravload, inertia, coriolis, friction, itorque, accel, statics, cinertia.
#include <fmt/format.h>

#include <Eigen/SVD>
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "dynlab/cli/format.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "dynlab/dynamics/cartesian_inertia.hpp"
#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::calculator {

namespace {

/// The joint-state options a command takes; empty means the default (q: qn/qz, others zero).
struct State {
  std::string q, qd, qdd, tau, q_file, qd_file, qdd_file;
};

VecX zero_or(const Model& m, const std::string& text, const std::string& what) {
  return text.empty() ? VecX::Zero(m.n()) : cli::joint_vector(m, text, what);
}

struct DynamicsSwitches {
  std::string gravity, fext;
  bool no_motor_inertia = false, no_friction = false, base_wrench = false;

  RneOptions options() const {
    RneOptions o;
    if (!gravity.empty()) o.gravity = cli::fixed_vector(gravity, 3, "--gravity");
    if (!fext.empty()) o.fext = cli::fixed_vector(fext, 6, "--fext");
    o.motor_inertia = !no_motor_inertia;
    o.friction = !no_friction;
    return o;
  }
};

/// Beyond this condition number of J (σ_max / σ_min), J⁻¹ and so Mx grow as 1/σ_min and 1/σ_min²:
/// the pose is near a singularity and Mx says more about it than about the arm's inertia.
constexpr double near_singular_condition = 1e6;

/// One warning line on stderr when J is near singular at q (the result is still printed: it is
/// what the toolbox computes there).
void warn_if_near_singular(const Model& m, const VecX& q) {
  const Eigen::JacobiSVD<MatX> svd(jacob0(m, q));
  const VecX sigma = svd.singularValues();
  const double condition = sigma(sigma.size() - 1) > 0 ? sigma(0) / sigma(sigma.size() - 1) : INFINITY;
  if (condition < near_singular_condition) return;
  std::cerr << fmt::format("dynlab: warning: cinertia: J is near singular at this q (condition number {}, over {}): "
                           "Mx grows without bound there, its large entries reflect the singularity\n",
                           std::isfinite(condition) ? format_number(condition, NumberStyle::significant(2)) : "infinite",
                           format_number(near_singular_condition, NumberStyle::shortest()));
}

CLI::Option* add_q(CLI::App* sub, State& s) {
  return sub->add_option("--q", s.q, "joint coordinates: n numbers or a named configuration (default qn, else qz)");
}

int run_rne(const Common& c, const State& s, const DynamicsSwitches& sw) {
  const Model m = cli::load_model(c.robot);
  const RneOptions options = sw.options();
  if (!s.q_file.empty()) {  // trajectory mode: one row per step
    const MatX Q = cli::joint_matrix_file(m, s.q_file, "--q-file");
    const MatX QD = s.qd_file.empty() ? MatX::Zero(Q.rows(), m.n()) : cli::joint_matrix_file(m, s.qd_file, "--qd-file");
    const MatX QDD = s.qdd_file.empty() ? MatX::Zero(Q.rows(), m.n()) : cli::joint_matrix_file(m, s.qdd_file, "--qdd-file");
    if (QD.rows() != Q.rows() || QDD.rows() != Q.rows())
      throw cli::UsageError("--q-file, --qd-file and --qdd-file must have the same number of rows");
    MatX W;
    const MatX tau = rne_trajectory(m, Q, QD, QDD, options, &W);
    nlohmann::json extra;
    if (sw.base_wrench) extra["base_wrench"] = cli::json_rows(W);
    emit(c, "rne", m, "Q", tau, extra);
    if (sw.base_wrench && !c.json) std::cout << cli::toolbox_assignment("Wb", W);
    return 0;
  }
  NewtonEulerData data;
  rne(m, cli::joint_vector(m, s.q, "--q"), zero_or(m, s.qd, "--qd"), zero_or(m, s.qdd, "--qdd"), options, data);
  nlohmann::json extra;
  if (sw.base_wrench) extra["base_wrench"] = cli::json_row(data.base_wrench);
  emit(c, "rne", m, "Q", data.tau.transpose(), extra);
  if (sw.base_wrench && !c.json) {
    std::cout << cli::toolbox_assignment("Wb", data.base_wrench.transpose());
    std::cout << "total link mass = " + cli::toolbox_number(m.total_mass()) + " kg\n";
  }
  return 0;
}

}  // namespace

void add_dynamics_commands(Registry& registry) {
  {  // rne
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    auto sw = std::make_shared<DynamicsSwitches>();
    CLI::App* sub = registry.add("rne", "inverse dynamics by Newton-Euler: Q = rne(q, qd, qdd), with motor inertia and friction as the toolbox",
                                 *c, [c, s, sw] { return run_rne(*c, *s, *sw); });
    CLI::Option* q = add_q(sub, *s);
    CLI::Option* qd = sub->add_option("--qd", s->qd, "joint velocities (default zero)");
    CLI::Option* qdd = sub->add_option("--qdd", s->qdd, "joint accelerations (default zero)");
    CLI::Option* q_file = sub->add_option("--q-file", s->q_file, fmt::format("trajectory: a file of M rows of n joint coordinates (text or JSON; M at most {})", cli::max_samples))
                              ->excludes(q)->excludes(qd)->excludes(qdd);
    sub->add_option("--qd-file", s->qd_file, "trajectory velocities (default zero)")->needs(q_file);
    sub->add_option("--qdd-file", s->qdd_file, "trajectory accelerations (default zero)")->needs(q_file);
    sub->add_option("--gravity", sw->gravity, "X,Y,Z: gravity (the base's upward acceleration; default the robot's, 0,0,9.81)");
    sub->add_option("--fext", sw->fext, "FX,FY,FZ,MX,MY,MZ: wrench the end-effector exerts, in the last link frame");
    sub->add_flag("--base-wrench", sw->base_wrench, "also give the wrench the base exerts on link 1 (frame 0)");
    sub->add_flag("--no-motor-inertia", sw->no_motor_inertia, "leave out the armature G^2 Jm qdd");
    sub->add_flag("--no-friction", sw->no_friction, "leave out joint friction (the pure rigid-body torque)");
  }
  {  // gravload
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    auto gravity = std::make_shared<std::string>();
    CLI::App* sub = registry.add("gravload", "gravity torque G(q) = rne(q, 0, 0)", *c, [c, s, gravity] {
      const Model m = cli::load_model(c->robot);
      std::optional<Vec3> g;
      if (!gravity->empty()) g = cli::fixed_vector(*gravity, 3, "--gravity");
      emit(*c, "gravload", m, "gravload", gravload(m, cli::joint_vector(m, s->q, "--q"), g).transpose());
      return 0;
    });
    add_q(sub, *s);
    sub->add_option("--gravity", *gravity, "X,Y,Z (default the robot's)");
  }
  {  // inertia
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    auto no_motor = std::make_shared<bool>(false);
    CLI::App* sub = registry.add("inertia", "joint-space inertia matrix M(q) (CRBA), motor inertia on the diagonal", *c, [c, s, no_motor] {
      const Model m = cli::load_model(c->robot);
      emit(*c, "inertia", m, "M", inertia(m, cli::joint_vector(m, s->q, "--q"), InertiaOptions{!*no_motor}));
      return 0;
    });
    add_q(sub, *s);
    sub->add_flag("--no-motor-inertia", *no_motor, "leave out G^2 Jm");
  }
  {  // coriolis
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    CLI::App* sub = registry.add("coriolis", "Coriolis/centripetal matrix C(q, qd) (default qd = the lecture's [0 0 1 0 0 0])", *c, [c, s] {
      const Model m = cli::load_model(c->robot);
      VecX qd;
      if (s->qd.empty()) {
        qd = VecX::Zero(m.n());
        qd(std::min(2, m.n() - 1)) = 1;
      } else {
        qd = cli::joint_vector(m, s->qd, "--qd");
      }
      emit(*c, "coriolis", m, "C", coriolis(m, cli::joint_vector(m, s->q, "--q"), qd));
      return 0;
    });
    add_q(sub, *s);
    sub->add_option("--qd", s->qd, "joint velocities");
  }
  {  // friction
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    CLI::App* sub = registry.add("friction", "joint friction torque tau_f = -|G|(B|G| qd + Tc) (default qd = [1 0 ... 0])", *c, [c, s] {
      const Model m = cli::load_model(c->robot);
      VecX qd = s->qd.empty() ? VecX(VecX::Unit(m.n(), 0)) : cli::joint_vector(m, s->qd, "--qd");
      emit(*c, "friction", m, "tau_f", friction(m, qd).transpose());
      return 0;
    });
    sub->add_option("--qd", s->qd, "joint velocities");
  }
  {  // itorque
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    CLI::App* sub = registry.add("itorque", "inertial torque M(q) qdd", *c, [c, s] {
      const Model m = cli::load_model(c->robot);
      emit(*c, "itorque", m, "taui", itorque(m, cli::joint_vector(m, s->q, "--q"), zero_or(m, s->qdd, "--qdd")).transpose());
      return 0;
    });
    add_q(sub, *s);
    sub->add_option("--qdd", s->qdd, "joint accelerations (default zero)");
  }
  {  // accel
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    auto sw = std::make_shared<DynamicsSwitches>();
    CLI::App* sub = registry.add("accel", "forward dynamics qdd = M^-1 (tau - C qd - F - G)", *c, [c, s, sw] {
      const Model m = cli::load_model(c->robot);
      const VecX q = cli::joint_vector(m, s->q, "--q");
      const VecX tau = s->tau.empty() ? VecX::Zero(m.n()) : cli::joint_vector(m, s->tau, "--tau");
      VecX qdd;
      try {
        qdd = accel(m, q, zero_or(m, s->qd, "--qd"), tau, sw->options());
      } catch (const std::runtime_error& e) {
        throw cli::UsageError(e.what());
      }
      emit(*c, "accel", m, "qdd", qdd.transpose());
      return 0;
    });
    add_q(sub, *s);
    sub->add_option("--qd", s->qd, "joint velocities (default zero)");
    sub->add_option("--tau", s->tau, "applied joint torques (default zero)");
    sub->add_option("--gravity", sw->gravity, "X,Y,Z (default the robot's)");
    sub->add_flag("--no-friction", sw->no_friction, "leave out joint friction");
  }
  {  // statics
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    auto wrench = std::make_shared<std::string>();
    auto force = std::make_shared<std::string>();
    CLI::App* sub = registry.add("statics", "joint torques tau = J(q)^T F for a tip wrench in the base frame", *c, [c, s, wrench, force] {
      const Model m = cli::load_model(c->robot);
      const VecX q = cli::joint_vector(m, s->q, "--q");
      if (wrench->empty() == force->empty()) throw cli::UsageError("give exactly one of --wrench and --force");
      const VecX tau = wrench->empty() ? statics_force(m, q, cli::fixed_vector(*force, 3, "--force"))
                                       : statics(m, q, cli::fixed_vector(*wrench, 6, "--wrench"));
      emit(*c, "statics", m, "tau", tau.transpose());
      return 0;
    });
    add_q(sub, *s);
    sub->add_option("--wrench", *wrench, "FX,FY,FZ,MX,MY,MZ at the tool point, base frame (tau = J^T F)");
    sub->add_option("--force", *force, "FX,FY,FZ at the tool point, base frame (tau = J_p^T F)");
  }
  {  // cinertia
    auto c = std::make_shared<Common>();
    auto s = std::make_shared<State>();
    CLI::App* sub = registry.add("cinertia", "Cartesian inertia Mx = J^-T M J^-1 (6-joint robots)", *c, [c, s] {
      const Model m = cli::load_model(c->robot);
      const VecX q = cli::joint_vector(m, s->q, "--q");
      MatX Mx;
      try {
        Mx = cinertia(m, q);
      } catch (const std::runtime_error& e) {
        throw cli::UsageError(e.what());
      }
      cli::require_finite_result(Mx);  // before the warning: a refusal stays one line
      warn_if_near_singular(m, q);
      emit(*c, "cinertia", m, "Mx", Mx);
      return 0;
    });
    add_q(sub, *s);
  }
}

}  // namespace dynlab::calculator
