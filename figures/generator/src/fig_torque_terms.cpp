// τ(t) = G + F + M q̈ + C q̇ along the timed jtraj, stacked by term per joint, the peak marked
// (lecture: "control signals (torques) for our robot to stick to a predefined trajectory").
#include "fig_torque_terms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"

namespace dynlab::figures::detail {

using namespace plot2d;

namespace {

/// The order of the stack, from the baseline up: what holds the arm, what friction costs, then
/// what the motion itself needs.
constexpr std::array<TorqueTerm, 4> stack_order{TorqueTerm::gravity, TorqueTerm::friction,
                                                TorqueTerm::inertial, TorqueTerm::coriolis};

/// The joints whose torque reaches 1 % of the peak (the others carry nothing worth drawing).
std::vector<int> drawn_joints(const TorqueTerms& terms) {
  const double peak = terms.total.cwiseAbs().maxCoeff();
  std::vector<int> joints;
  for (int j = 0; j < terms.total.cols(); ++j)
    if (terms.total.col(j).cwiseAbs().maxCoeff() >= 0.01 * peak) joints.push_back(j);
  return joints;
}

LinePlot joint_panel(const TorqueTerms& terms, int joint, const PeakTorque& peak, bool legend) {
  LinePlot plot;
  plot.title = peak.joint == joint
                   ? fmt::format("joint {}: the peak, {} N·m at t = {} s, mostly {}", joint + 1,
                                 num(peak.tau, "%.2f"), num(peak.t, "%.2f"), torque_term_symbol(peak.term))  // the text's digits
                   : fmt::format("joint {}", joint + 1);
  plot.x.label = "t [s]";
  plot.y.label = fmt::format("τ<sub>{}</sub> [N·m]", joint + 1);
  plot.add("", {terms.t(0), terms.t(terms.t.size() - 1)}, {0.0, 0.0},
           SeriesStyle{Color::hex(0x999999), Dash::dotted});
  VecX sum = VecX::Zero(terms.t.size());
  for (std::size_t k = 0; k < stack_order.size(); ++k) {
    const TorqueTerm term = stack_order[k];
    sum += terms.term(term).col(joint);
    const bool last = k + 1 == stack_order.size();
    const std::string label = (k ? "+ " : "") + torque_term_symbol(term) + (last ? " = τ" : "");
    plot.add_eigen(legend ? label : "", terms.t, sum,
                   SeriesStyle{last ? okabe_ito::black : series_color(static_cast<int>(k) + 1),
                               last ? Dash::solid : Dash::dashed, Marker::none, last ? 1.6 : 1.4});
  }
  if (peak.joint == joint) {  // a drop line from the axis to the peak, and the peak itself
    plot.add("", {peak.t, peak.t}, {0.0, peak.tau},
             SeriesStyle{okabe_ito::vermillion, Dash::dotted});
    plot.add("peak", {peak.t}, {peak.tau},
             SeriesStyle{okabe_ito::vermillion, Dash::solid, Marker::diamond, 0, false});
  }
  // Every panel has the same legend beside it, so that their time axes line up.
  plot.legend = legend ? LegendPlace::outside_right : LegendPlace::none;
  return plot;
}

}  // namespace

FigurePtr fig_torque_terms(Context& ctx) {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const Model& robot = session_robot(ctx);
  const Trajectory tr =
      jtraj(session_config(ctx, e.from), session_config(ctx, e.to), e.times(e.duration));
  const TorqueTerms terms = torque_terms(robot, tr);
  const PeakTorque peak = peak_torque(terms);
  const std::vector<int> joints = drawn_joints(terms);
  Panels panels(1, static_cast<int>(joints.size()));
  auto name = [](const std::string& c) {
    return c.size() > 1 && c[0] == 'q' ? "q<sub>" + c.substr(1) + "</sub>" : c;
  };
  panels.title = fmt::format("τ(t) along jtraj({}, {}) over {} s, {}: stacked G + F + Mq̈ + Cq̇",
                             name(e.from), name(e.to), num(e.duration, "%g"), robot_title(ctx));
  for (std::size_t k = 0; k < joints.size(); ++k)
    panels.add(joint_panel(terms, joints[k], peak, true));
  return std::make_shared<Panels>(std::move(panels));
}

}  // namespace dynlab::figures::detail
