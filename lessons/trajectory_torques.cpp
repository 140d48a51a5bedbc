// Lesson 7: the torques along a real trajectory, τ(t) = M(q)q̈ + C(q,q̇)q̇ + G(q) + F(q̇) (lecture:
// "the reason why we study Dynamics is ... control signals (torques) for our robot to stick to a
// predefined trajectory"): the toolbox session's jtraj(qz, qr) with a clock in seconds.
#include <fmt/format.h>

#include <algorithm>

#include "commentary.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/util/number_format.hpp"
#include "lesson.hpp"

using namespace dynlab;

namespace {

/// The worked example (dynlab/examples): the lecture's path, the courseware's clock.
const examples::TimedTrajectory& example() {
  return examples::timed_trajectory();
}

struct Args {
  cli::RobotOptions robot;
  std::string from = example().from, to = example().to, durations;
  double duration = example().duration;
  int samples = example().samples;
  int every = 5;
  bool json = false;
  std::string figures;  ///< --figures DIR
};

std::string typed(double value) {
  return format_number(value, NumberStyle::shortest());
}

/// Every `every`-th row of m, and always the last one.
MatX every_row(const MatX& m, int every) {
  std::vector<Eigen::Index> rows;
  for (Eigen::Index k = 0; k < m.rows(); k += every) rows.push_back(k);
  if (rows.back() != m.rows() - 1) rows.push_back(m.rows() - 1);
  MatX out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t r = 0; r < rows.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = m.row(rows[r]);
  return out;
}

std::vector<double> sweep_durations(const std::string& text) {
  if (text.empty()) return example().durations;
  std::vector<double> out;
  const VecX v = cli::fixed_vector(
      text, static_cast<int>(std::count(text.begin(), text.end(), ',')) + 1, "--durations");
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v(i) > 0))
      throw cli::UsageError("--durations: every duration must be positive (seconds)");
    out.push_back(v(i));
  }
  return out;
}

/// "joint 2 at t = 0.8 s: τ = 37.2 N·m, most of it gravity G(q) (37.5 N·m)".
std::string peak_sentence(const Model& m, const PeakTorque& p) {
  return fmt::format("joint {} at t = {} s: τ = {} {}, its largest term {} {} ({} {})", p.joint + 1,
                     format_number(p.t, NumberStyle::decimals(3)), format_number(p.tau),
                     lesson::joint_unit(m, p.joint, "N·m", "N"), torque_term_name(p.term),
                     torque_term_symbol(p.term), format_number(p.term_value),
                     lesson::joint_unit(m, p.joint, "N·m", "N"));
}

nlohmann::json peak_json(const PeakTorque& p) {
  return {{"joint", p.joint + 1},
          {"t", p.t},
          {"tau", p.tau},
          {"term", torque_term_name(p.term)},
          {"term_value", p.term_value}};
}

int run(const Args& a) {
  if (!(a.duration > 0)) throw cli::UsageError("--duration must be positive (seconds)");
  cli::note_input("--duration", MatX::Constant(1, 1, a.duration));
  const std::vector<double> durations = sweep_durations(a.durations);
  const Model m = cli::load_model(a.robot);
  // The figures draw the worked example's motion (torque-terms, and jtraj-motion animated): a run
  // with another motion would write figures that contradict its own numbers.
  if (!a.figures.empty() && (m.robot().name != example().robot || a.from != example().from ||
                             a.to != example().to || a.duration != example().duration ||
                             a.samples != example().samples))
    throw cli::UsageError("--figures draws the lecture's motion (figures torque-terms and jtraj-motion): "
                          "use it without --robot, --from, --to, --duration and --samples");
  const VecX q0 = cli::joint_vector(m, a.from, "--from"), q1 = cli::joint_vector(m, a.to, "--to");
  const std::string units = lesson::joint_units(m, "N·m", "N");
  const VecX t = VecX::LinSpaced(a.samples, 0.0, a.duration);
  const Trajectory tr = jtraj(q0, q1, t);
  const TorqueTerms terms = torque_terms(m, tr);
  const PeakTorque peak = peak_torque(terms);

  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  doc = {{"lesson", "trajectory-torques"},
         {"robot", m.robot().name},
         {"duration", a.duration},
         {"samples", a.samples},
         {"t", cli::json_vector(t)}};
  page.title("Lesson 7 — Torques along a real trajectory: the control signals");
  page.equation("τ(t) = M(q) q̈ + C(q, q̇) q̇ + G(q) + F(q̇)");
  page.text(
      fmt::format("{} from {} to {} in {} s: jtraj(q0, q1, t), t = {} samples from 0 to {} s, so\n"
                  "q̇ and q̈ are per second.\n  The path: {}.\n  The clock: {}.",
                  m.robot().name, a.from, a.to, typed(a.duration), a.samples, typed(a.duration),
                  example().path.note, example().timing.note));

  page.section(fmt::format("The motion, one sample in {} (and the last)", a.every));
  page.text("  rows at t = " +
            format_row(every_row(t, a.every).transpose(), NumberStyle::shortest(), ", ") + " s");
  page.matrix("q", every_row(tr.q, a.every), lesson::joint_units(m, "rad", "m"));
  page.matrix("q̇", every_row(tr.qd, a.every), lesson::joint_units(m, "rad/s", "m/s"));
  page.matrix("q̈", every_row(tr.qdd, a.every), lesson::joint_units(m, "rad/s²", "m/s²"));

  page.section(
      "The four terms at each sample (M by CRBA, C by Christoffel symbols, gravload, friction)");
  for (const TorqueTerm which : torque_term_order) {
    page.matrix(torque_term_symbol(which), every_row(terms.term(which), a.every), units);
    doc["terms"][torque_term_name(which)] = cli::json_rows(terms.term(which));
  }
  page.matrix("τ", every_row(terms.total, a.every), units);
  const MatX by_rne = rne_trajectory(m, tr.q, tr.qd, tr.qdd);
  const double gap = (terms.total - by_rne).cwiseAbs().maxCoeff();
  page.text(fmt::format(
      "  Their sum against one Newton-Euler pass, rne(q, q̇, q̈): largest difference {} {}.",
      format_number(gap, NumberStyle::significant(2)), units));
  doc["tau"] = cli::json_rows(terms.total);
  doc["rne_difference"] = gap;

  page.section("The peak torque");
  page.text("  " + peak_sentence(m, peak) + ".");
  doc["peak"] = peak_json(peak);

  page.section("The same path, faster and slower: M q̈ and C q̇ scale as 1/T², viscous friction as 1/T, G not at all");
  page.text(fmt::format("  {:>8}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}   {}", "T [s]", "max|Mq̈|",
                        "max|Cq̇|", "max|G|", "max|F|", "peak |τ|", "where, and its largest term"));
  for (const double T : durations) {
    const TorqueTerms sweep = torque_terms(m, jtraj(q0, q1, VecX::LinSpaced(a.samples, 0.0, T)));
    const PeakTorque p = peak_torque(sweep);
    std::string row = fmt::format("  {:>8}", typed(T));
    nlohmann::json entry = {{"duration", T}, {"peak", peak_json(p)}};
    for (const TorqueTerm which : torque_term_order) {
      const double largest = sweep.term(which).cwiseAbs().maxCoeff();
      row += fmt::format("  {:>10}", format_number(largest));
      entry["max_abs"][torque_term_name(which)] = largest;
    }
    row += fmt::format("  {:>10}   joint {}, {}", format_number(std::abs(p.tau)), p.joint + 1,
                       torque_term_name(p.term));
    page.text(row);
    doc["sweep"].push_back(entry);
  }
  page.try_this(
      fmt::format("--duration {} makes the same path four times as fast: which term takes over?\n"
                  "--from qz --to qn moves the wrist too; --durations 0.1,0.2,0.4 zooms in.",
                  typed(a.duration / 4)));
  lesson::write_figures(a.figures, {"torque-terms", "jtraj-motion"}, {});  // the PNG is animated
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      fmt::format(
          "Lesson 7: the joint torques along a timed trajectory, split into Mq̈, Cq̇, G and F, "
          "with the peak named.\nDefault: the lecture's jtraj({}, {}) of the {} over {} s.",
          example().from, example().to, example().robot, typed(example().duration)),
      "lesson-trajectory-torques");
  Args a;
  cli::add_robot_options(app, a.robot);
  app.add_option("--from", a.from, "start pose: a named configuration or n numbers")
      ->capture_default_str();
  app.add_option("--to", a.to, "end pose: a named configuration or n numbers")
      ->capture_default_str();
  app.add_option("--duration", a.duration, "the motion's duration T in seconds")
      ->capture_default_str();
  app.add_option("--samples", a.samples, "samples from 0 to T")
      ->capture_default_str()
      ->check(CLI::Range(2, 10000));
  app.add_option("--every", a.every, "print every N-th sample")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000));
  app.add_option("--durations", a.durations,
                 fmt::format("the durations of the sweep, seconds (default {})", [] {
                   std::string s;
                   for (const double d : example().durations)
                     s += (s.empty() ? "" : ",") + typed(d);
                   return s;
                 }()));
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-trajectory-torques", [&] { return run(a); });
}
