// The plots and heat maps: jtraj, gravity torques along it, M(qn) and the payload effect, M11 and
// M22 over (q2, q3), C(qn, q̇), friction of joint 1, and Newton-Euler against Lagrange.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "common.hpp"
#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/joint_range.hpp"

namespace dynlab::figures::detail {

using namespace plot2d;

namespace {

std::vector<std::string> joint_labels(int n) {
  std::vector<std::string> labels;
  for (int i = 1; i <= n; ++i) labels.push_back(std::to_string(i));
  return labels;
}

HeatMap matrix_map(const MatX& values, std::string title, std::string unit, const char* format) {
  HeatMap map;
  map.values = values;
  map.title = std::move(title);
  map.row_labels = joint_labels(static_cast<int>(values.rows()));
  map.column_labels = joint_labels(static_cast<int>(values.cols()));
  map.cell_format = format;
  map.colorbar_label = std::move(unit);
  return map;
}

}  // namespace

// The toolbox session's figures draw the context's session state (FigureState): the Puma at qn
// with the lecture's payload and trajectory, or a lesson's robot and pose.

namespace {

/// "jtraj(q<sub>z</sub>, q<sub>r</sub>, 10)" for the session's trajectory.
std::string jtraj_markup(const Context& ctx) {
  const examples::ToolboxSession& s = ctx.state().session;
  auto name = [](const std::string& c) {
    return c.size() > 1 && c[0] == 'q' ? "q<sub>" + c.substr(1) + "</sub>" : c;
  };
  return fmt::format("jtraj({}, {}, {})", name(s.jtraj_from), name(s.jtraj_to), s.jtraj_steps);
}

Trajectory session_jtraj(const Context& ctx) {
  const examples::ToolboxSession& s = ctx.state().session;
  return jtraj(session_config(ctx, s.jtraj_from), session_config(ctx, s.jtraj_to), s.jtraj_steps);
}

}  // namespace

FigurePtr fig_jtraj(Context& ctx) {
  const int n = session_robot(ctx).n();
  const Trajectory traj = session_jtraj(ctx);
  Panels panels(1, 3);
  panels.title = jtraj_markup(ctx);
  const MatX* data[3] = {&traj.q, &traj.qd, &traj.qdd};
  const char* symbols[3] = {"q", "q̇", "q̈"};
  const char* units[3] = {"[rad]", "[rad/T]", "[rad/T²]"};
  std::string still;  // the joints that do not move, named in the first panel
  for (int j = 0; j < n; ++j)
    if (traj.q.col(j).cwiseAbs().maxCoeff() < 1e-12)
      still += (still.empty() ? "" : ", ") + std::to_string(j + 1);
  // One left margin for the three panels, the widest any of them needs, so their axes line up.
  const double plot_left = 6 * Theme{}.base_size;
  for (int k = 0; k < 3; ++k) {
    LinePlot plot;
    plot.min_plot_left = plot_left;
    plot.min_plot_right = 6 * Theme{}.base_size;  // and one legend column beside all three
    plot.legend = LegendPlace::outside_right;
    plot.x.label = k == 2 ? "t / T (normalised time)" : "";
    plot.y.label = fmt::format("{} {}", symbols[k], units[k]);
    int series = 0;
    for (int j = 0; j < n; ++j) {
      if (data[k]->col(j).cwiseAbs().maxCoeff() < 1e-12) continue;
      plot.add_eigen(fmt::format("{}<sub>{}</sub>", symbols[k], j + 1), traj.t, data[k]->col(j),
                     SeriesStyle{series_color(series), series ? Dash::dashed : Dash::solid,
                                 series ? Marker::square : Marker::circle});
      ++series;
    }
    plot.add("", {0.0, 1.0}, {0.0, 0.0}, SeriesStyle{Color::hex(0x999999), Dash::dotted});
    plot.title = k == 0 && !still.empty()
                     ? (still.find(',') == std::string::npos ? "joint " : "joints ") + still +
                           (still.find(',') == std::string::npos ? " stays at 0" : " stay at 0")
                     : "";
    panels.add(std::move(plot));
  }
  return std::make_shared<Panels>(std::move(panels));
}

FigurePtr fig_gravity_torques(Context& ctx) {
  const Model& robot = session_robot(ctx);
  const Trajectory traj = session_jtraj(ctx);
  const MatX zero = MatX::Zero(traj.q.rows(), traj.q.cols());
  const MatX tau = rne_trajectory(robot, traj.q, zero, zero);
  LinePlot plot;
  plot.title = "Gravity torques along " + jtraj_markup(ctx) + ": rne(q, 0, 0)";
  plot.x.label = "t / T";
  plot.y.label = "τ [N·m]";
  // The shoulder and elbow of a six-joint arm (the lecture's two); every joint of a smaller one.
  const std::vector<int> joints = robot.n() >= 3 ? std::vector<int>{1, 2} : std::vector<int>{0, 1};
  for (std::size_t k = 0; k < joints.size() && joints[k] < robot.n(); ++k)
    plot.add_eigen(fmt::format("τ<sub>{}</sub>", joints[k] + 1), traj.t, tau.col(joints[k]),
                   SeriesStyle{series_color(static_cast<int>(k)), k ? Dash::dashed : Dash::solid,
                               k ? Marker::square : Marker::circle});
  plot.legend = LegendPlace::top_right;
  return std::make_shared<LinePlot>(std::move(plot));
}

FigurePtr fig_inertia_qn(Context& ctx) {
  const MatX M = inertia(session_robot(ctx), session_q(ctx));
  HeatMap map =
      matrix_map(M, "M(" + session_q_markup(ctx) + "), " + robot_title(ctx), "kg·m²", "%.4f");
  return std::make_shared<HeatMap>(std::move(map));
}

FigurePtr fig_payload_effect(Context& ctx) {
  const examples::ToolboxSession& s = ctx.state().session;
  const VecX q = session_q(ctx);
  const MatX M = inertia(session_robot(ctx), q);
  const Model loaded(with_payload(session_robot(ctx).robot(), s.payload_mass, s.payload_offset));
  const MatX ML = inertia(loaded, q);
  Panels panels(3, 1);
  panels.title = fmt::format("Payload effect at {}: payload({}, {})", session_q_markup(ctx),
                             num(s.payload_mass, "%g"), bracket(s.payload_offset));
  const double limit = std::max(M.cwiseAbs().maxCoeff(), ML.cwiseAbs().maxCoeff());
  HeatMap a = matrix_map(M, "M", "kg·m²", "%.3f");
  HeatMap b = matrix_map(ML, "M<sub>loaded</sub>", "kg·m²", "%.3f");
  HeatMap d = matrix_map(ML - M, "M<sub>loaded</sub> − M", "kg·m²", "%.3f");
  a.limit = limit;
  b.limit = limit;
  panels.add(std::move(a));
  panels.add(std::move(b));
  panels.add(std::move(d));
  return std::make_shared<Panels>(std::move(panels));
}

FigurePtr fig_inertia_grid(Context& ctx) {
  const Model& puma = ctx.puma();
  VecX q = puma_config(ctx, "qn");
  const int steps = 13;  // −180° ... 180° in 30° steps
  MatX m11(steps, steps), m22(steps, steps);
  // Every other angle is labelled (60° apart): thirteen labels do not fit above the columns.
  std::vector<std::string> labels;
  for (int i = 0; i < steps; ++i) {
    const int deg = -180 + 30 * i;
    labels.push_back(i % 2 ? std::string() : deg < 0 ? "−" + std::to_string(-deg) : std::to_string(deg));
  }
  for (int r = 0; r < steps; ++r)
    for (int c = 0; c < steps; ++c) {
      q(1) = (-180 + 30 * r) * M_PI / 180;
      q(2) = (-180 + 30 * c) * M_PI / 180;
      const MatX M = inertia(puma, q);
      m11(r, c) = M(0, 0);
      m22(r, c) = M(1, 1);
    }
  Panels panels(2, 1);
  panels.title = "M<sub>11</sub> and M<sub>22</sub> [kg·m²] over q<sub>2</sub> (rows) and "
                 "q<sub>3</sub> (columns) in degrees; q<sub>1</sub>, q<sub>4</sub>–q<sub>6</sub> "
                 "as q<sub>n</sub>";
  // M11 and M22 are positive (diagonal of a positive-definite M): a sequential map each, over its
  // own range, with its own colour bar, so the variation of each shows.
  for (int k = 0; k < 2; ++k) {
    HeatMap map;
    map.values = k == 0 ? m11 : m22;
    map.title = k == 0 ? "M<sub>11</sub>(q<sub>2</sub>, q<sub>3</sub>)" : "M<sub>22</sub>(q<sub>2</sub>, q<sub>3</sub>)";
    map.row_labels = labels;
    map.column_labels = labels;
    map.cell_format = "%.1f";
    map.colorbar_label = "kg·m²";
    panels.add(std::move(map));
  }
  return std::make_shared<Panels>(std::move(panels));
}

FigurePtr fig_coriolis(Context& ctx) {
  const VecX qd = session_qd(ctx);
  const MatX C = coriolis(session_robot(ctx), session_q(ctx), qd);
  HeatMap map = matrix_map(C, "C(" + session_q_markup(ctx) + ", q̇), q̇ = " + bracket(qd) + " rad/s",
                           "N·m·s", "%.4f");
  return std::make_shared<HeatMap>(std::move(map));
}

FigurePtr fig_friction(Context& ctx) {
  const Body& body = session_robot(ctx).body(0);
  Body viscous = body;
  viscous.Tc_pos_link = viscous.Tc_neg_link = 0;
  Body coulomb = body;
  coulomb.B_link = 0;
  std::vector<double> x, total, vis, cou;
  const int samples = 401;
  for (int i = 0; i < samples; ++i) {
    const double qd = -2.0 + 4.0 * i / (samples - 1);
    x.push_back(qd);
    total.push_back(joint_friction(body, qd));
    vis.push_back(joint_friction(viscous, qd));
    cou.push_back(joint_friction(coulomb, qd));
  }
  // The jump at rest: break the Coulomb and total lines there.
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] == 0) total[i] = cou[i] = std::nan("");
  LinePlot plot;
  plot.title = "Friction of " + robot_title(ctx) +
               " joint 1 (link side): τ<sub>f</sub> = −|G|(B|G|q̇<sub>1</sub> + T<sub>c</sub>)";
  plot.x.label = "q̇<sub>1</sub> [rad/s]";
  plot.y.label = "τ<sub>f</sub> [N·m]";
  plot.add("total", x, total, SeriesStyle{series_color(0), Dash::solid, Marker::none, 2});
  plot.add("viscous", x, vis, SeriesStyle{series_color(1), Dash::dashed});
  // The legend names the constants it prints (|G|Tc⁺, |G|Tc⁻), so their signs are not read as
  // the curve's: τ_f is their negative.
  plot.add(fmt::format("Coulomb, |G|T<sub>c</sub><sup>+</sup> / |G|T<sub>c</sub><sup>−</sup>\n= {} / {} N·m",
                       num(coulomb.Tc_pos_link), num(coulomb.Tc_neg_link)),
           x, cou, SeriesStyle{series_color(2), Dash::dotted});
  plot.legend = LegendPlace::best;  // a corner the curves leave free, or beside the plot
  return std::make_shared<LinePlot>(std::move(plot));
}

namespace {

/// The arm of chapter 5's worked example when the worked examples are a student's (their own
/// two-link arm, the one their workbook's text points to); none for the lecture's.
std::optional<Model> students_lagrange_arm() {
  const examples::LagrangeArm& arm = examples::lagrange_arm();
  if (arm.provenance.source != examples::Source::student) return std::nullopt;
  return Model(planar_2r_robot(arm.parameters));
}

}  // namespace

FigurePtr fig_ne_vs_lagrange(Context& ctx) {
  // The motion drawn: the one a lesson computed (on its robot), else a random jtraj on the
  // student's own two-link arm (a student's workbook), else on the Puma (the generator's audit).
  const bool given = ctx.state().motion.has_value();
  const std::optional<Model> own = given ? std::nullopt : students_lagrange_arm();
  const Model& puma = given ? session_robot(ctx) : own ? *own : ctx.puma();
  const int n = puma.n();
  FigureState::Motion motion;
  if (given) {
    motion = *ctx.state().motion;
  } else {
    std::mt19937 rng(14);
    auto random_q = [&] {
      VecX q(n);
      for (int j = 0; j < n; ++j) {
        const JointLimits range = joint_range(puma.robot().links[static_cast<std::size_t>(j)]);
        q(j) = std::uniform_real_distribution<double>(range.lower, range.upper)(rng);
      }
      return q;
    };
    const VecX q0 = random_q(), q1 = random_q();
    motion.t = VecX::LinSpaced(60, 0, 2);
    const Trajectory traj = jtraj(q0, q1, motion.t);
    motion.q = traj.q;
    motion.qd = traj.qd;
    motion.qdd = traj.qdd;
    motion.label = "a random jtraj (2 s)";
  }
  const int steps = static_cast<int>(motion.t.size());
  const VecX& t = motion.t;
  struct {
    const MatX &q, &qd, &qdd;
  } traj{motion.q, motion.qd, motion.qdd};
  RneOptions rne_options;
  rne_options.friction = false;
  rne_options.motor_inertia = true;
  LagrangeOptions lagrange_options;
  lagrange_options.motor_inertia = true;
  // The shoulder and elbow of a six-joint arm; every joint of a smaller one.
  const int first = n >= 3 ? 1 : 0;
  std::vector<double> err_max, err_2, err_3, times;
  double tau_max = 0;
  for (int k = 0; k < steps; ++k) {
    const VecX q = traj.q.row(k).transpose(), qd = traj.qd.row(k).transpose(),
               qdd = traj.qdd.row(k).transpose();
    const VecX tau = rne(puma, q, qd, qdd, rne_options);
    tau_max = std::max(tau_max, tau.cwiseAbs().maxCoeff());
    const VecX diff = (tau - lagrange_inverse_dynamics(puma, q, qd, qdd, lagrange_options)).cwiseAbs();
    times.push_back(t(k));
    err_max.push_back(diff.maxCoeff());
    err_2.push_back(diff(first));
    if (first + 1 < n) err_3.push_back(diff(first + 1));
  }
  // A log axis cannot show an exact 0: differences below the floor (the power of ten under
  // machine epsilon times the largest torque, where rounding lives) are drawn at it, and said so.
  const int floor_exponent = static_cast<int>(
      std::floor(std::log10(std::numeric_limits<double>::epsilon() * std::max(tau_max, 1.0))));
  const double floor_value = std::pow(10.0, floor_exponent);
  int clipped = 0;
  for (std::vector<double>* e : {&err_max, &err_2, &err_3})
    for (double& v : *e)
      if (v < floor_value) {
        v = floor_value;
        ++clipped;
      }
  LinePlot plot;
  plot.title = "Newton–Euler vs Lagrange along " + motion.label + ", " +
               (given ? robot_title(ctx) : own ? std::string("your own two-link arm") : robot_title(ctx.puma()));
  plot.x.label = fmt::format("t [s]   (differences below {} N·m, {} of them, drawn at it)",
                             format_power_of_ten(floor_exponent), clipped);
  plot.y = AxisOptions{"|τ<sub>NE</sub> − τ<sub>L</sub>| [N·m]", {}, {}, Scale::log};
  plot.add("", {times.front(), times.back()}, {floor_value, floor_value},
           SeriesStyle{Color::hex(0x999999), Dash::dotted});
  plot.add("max over joints", times, err_max, SeriesStyle{series_color(0), Dash::solid, Marker::none, 2});
  plot.add(fmt::format("joint {}", first + 1), times, err_2,
           SeriesStyle{series_color(1), Dash::dashed, Marker::circle});
  if (!err_3.empty())
    plot.add(fmt::format("joint {}", first + 2), times, err_3,
             SeriesStyle{series_color(2), Dash::dotted, Marker::square});
  plot.legend = LegendPlace::outside_right;
  return std::make_shared<LinePlot>(std::move(plot));
}

}  // namespace dynlab::figures::detail
