// The workbook's chapter on the torques along a real trajectory (Lecture 14: "control signals
// (torques) for our robot to stick to a predefined trajectory"): jtraj with a clock, τ(t) term
// by term, the peak and how it moves with the duration. Every number is lib's torque_terms and
// peak_torque on the examples' timed trajectory.
#include "chapters.hpp"
#include "../units.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"

namespace dynlab::workbook {

namespace {

const examples::TimedTrajectory& timed() { return examples::timed_trajectory(); }

/// lib's peak of the lecture's path over `seconds`.
PeakTorque peak_over(const Numbers& n, double seconds) {
  const examples::TimedTrajectory& e = timed();
  const Trajectory tr = jtraj(*n.puma.robot().configuration(e.from), *n.puma.robot().configuration(e.to), e.times(seconds));
  return peak_torque(torque_terms(n.puma, tr));
}

std::string seconds_text(double seconds) { return par(seconds) + " s"; }

void theory(Writer& w, Document& d, const Numbers& n) {
  d.paragraph(
      "The toolbox session's <tt>" + jtraj_call(n.session) + "</tt> has no clock: its q̇ and q̈ are per unit of "
      "the whole motion. Given a time vector t in seconds, from 0 to T, the same quintic is a "
      "function of s = t/T, and each derivative by t brings one factor 1/T:");
  d.equations({"q(t)\t = q<sub>0</sub> + (q<sub>1</sub> − q<sub>0</sub>)(10 s³ − 15 s⁴ + 6 s⁵),   s = t/T",
               "q̇(t)\t = dq/ds · 1/T,   q̈(t) = d²q/ds² · 1/T²"},
              w.next_eq());
  d.paragraph(
      "At every sample the motors must supply the four terms of the equations of motion, each "
      "from its own algorithm: M q̈ (the motors' G²Jm on M's diagonal), C q̇, G and the friction "
      "F(q̇) = −τ<sub>f</sub>:");
  d.equations({"τ(t)\t = M(q) q̈ + C(q, q̇) q̇ + G(q) + F(q̇)"}, w.next_eq());
  d.paragraph(
      "Halving T doubles q̇ and quadruples q̈: M q̈ and C q̇ grow four times, the viscous part of F "
      "twice, and G stays. A slow motion is held up by gravity; a fast one is driven by inertia.");
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  const examples::TimedTrajectory& e = timed();
  w.section("Worked example: " + figures::pose_plain(e.from) + " to " + figures::pose_plain(e.to) + " in " + seconds_text(e.duration));
  const PeakTorque p = peak_over(n, e.duration);
  const std::string f = w.next_fig();
  d.paragraph("Over " + seconds_text(e.duration) + " (" + std::to_string(e.samples) + " samples; the lecture's jtraj has no clock, so the durations are " +
              examples::to_string(e.timing.source) + ") the largest torque is τ<sub>" + std::to_string(p.joint + 1) + "</sub> = " + num(p.tau, 2) + " " +
              units::torque + " at t = " + num(p.t, 2) + " s, mostly " + torque_term_name(p.term) + " (" +
              torque_term_symbol(p.term) + " = " + num(p.term_value, 2) + " " + units::torque + "). " + f +
              " stacks the four terms of every joint that carries a share of it.");
  w.figure(f, "torque-terms", 0.8);
  std::vector<std::vector<std::string>> rows;
  for (const double T : e.durations) {
    const PeakTorque at = peak_over(n, T);
    rows.push_back({seconds_text(T), num(at.tau, 2), std::to_string(at.joint + 1), num(at.t, 3),
                    torque_term_symbol(at.term)});
  }
  d.paragraph("The same path at the lesson's other durations (<tt>lesson-trajectory-torques --durations</tt>):");
  d.table({"T", "peak τ (" + units::torque + ")", "joint", "at t (s)", "largest term"}, rows, {0.16, 0.24, 0.14, 0.18, 0.28});
}

void paper_questions(Writer& w, Document& /*d*/, const Numbers& /*n*/) {
  w.paper_question("The same path is run in a quarter of the time. By what factor do M q̈, C q̇ and G change?",
                   "q̇ grows four times and q̈ sixteen times: M q̈ and C q̇ grow sixteen times, G does not change.");
  w.paper_question("Why does τ jump at the first and last sample when friction is modelled?",
                   "Coulomb friction Tc switches on as soon as q̇ ≠ 0 and off at rest: at t = 0 and t = T, q̇ = 0.");
}

}  // namespace

Chapter trajectory_torques_chapter(const Numbers& /*n*/) {
  return {"Torques along a trajectory",
          {"• Give jtraj a clock: q̇ and q̈ in real units.", "• Split τ(t) into M q̈, C q̇, G and F.",
           "• Name the peak torque, its joint and the term that causes it."},
          "Theory",
          {theory, worked_example, paper_questions},
          "trajectory-torques",
          {"□ I can say why q̈ scales with 1/T².", "□ I can tell when gravity and when inertia sets the peak."}};
}

}  // namespace dynlab::workbook
