// The workbook's chapter on the iterative Newton-Euler formulation (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"
#include "dynlab/figures/figures.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& n) {
  d.equations({"F\t = m v̇<sub>C</sub>", "N\t = <sup>C</sup>I ω̇ + ω × <sup>C</sup>I ω"},
              w.next_eq());
  d.paragraph(
      "<i>Determine the joint torques required to follow a specified trajectory, assuming "
      "the joint positions, velocities and accelerations are known.</i> "
      "<b>Outward iterations</b>, i : 0 → " +
      std::to_string(n.puma.n() - 1) + ":");
  d.equations(
      {"<sup>i+1</sup>ω<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω<sub>i</sub> + "
       "θ̇<sub>i+1</sub> <sup>i+1</sup>Ẑ<sub>i+1</sub>",
       "<sup>i+1</sup>ω̇<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω̇<sub>i</sub> + "
       "<sup>i+1</sup><sub>i</sub>R <sup>i</sup>ω<sub>i</sub> × θ̇<sub>i+1</sub> "
       "<sup>i+1</sup>Ẑ<sub>i+1</sub> "
       "+ θ̈<sub>i+1</sub> <sup>i+1</sup>Ẑ<sub>i+1</sub>",
       "<sup>i+1</sup>v̇<sub>i+1</sub>\t = <sup>i+1</sup><sub>i</sub>R (<sup>i</sup>ω̇<sub>i</sub> × "
       "<sup>i</sup>P<sub>i+1</sub> + <sup>i</sup>ω<sub>i</sub> × (<sup>i</sup>ω<sub>i</sub> × "
       "<sup>i</sup>P<sub>i+1</sub>) + <sup>i</sup>v̇<sub>i</sub>)",
       "<sup>i+1</sup>v̇<sub>C<sub>i+1</sub></sub>\t = <sup>i+1</sup>ω̇<sub>i+1</sub> × "
       "<sup>i+1</sup>P<sub>C<sub>i+1</sub></sub> + <sup>i+1</sup>ω<sub>i+1</sub> × "
       "(<sup>i+1</sup>ω<sub>i+1</sub> × <sup>i+1</sup>P<sub>C<sub>i+1</sub></sub>)",
       "\t + <sup>i+1</sup>v̇<sub>i+1</sub>",
       "<sup>i+1</sup>F<sub>i+1</sub>\t = m<sub>i+1</sub> "
       "<sup>i+1</sup>v̇<sub>C<sub>i+1</sub></sub>",
       "<sup>i+1</sup>N<sub>i+1</sub>\t = <sup>C<sub>i+1</sub></sup>I<sub>i+1</sub> "
       "<sup>i+1</sup>ω̇<sub>i+1</sub> + <sup>i+1</sup>ω<sub>i+1</sub> × "
       "<sup>C<sub>i+1</sub></sup>I<sub>i+1</sub> "
       "<sup>i+1</sup>ω<sub>i+1</sub>"},
      w.next_eq());
  d.paragraph("<b>Inward iterations</b>, i : " + std::to_string(n.puma.n()) + " → 1:");
  d.equations(
      {"<sup>i</sup>f<sub>i</sub>\t = <sup>i</sup><sub>i+1</sub>R <sup>i+1</sup>f<sub>i+1</sub> + "
       "<sup>i</sup>F<sub>i</sub>",
       "<sup>i</sup>n<sub>i</sub>\t = <sup>i</sup>N<sub>i</sub> + <sup>i</sup><sub>i+1</sub>R "
       "<sup>i+1</sup>n<sub>i+1</sub> + <sup>i</sup>P<sub>C<sub>i</sub></sub> × "
       "<sup>i</sup>F<sub>i</sub>",
       "\t + <sup>i</sup>P<sub>i+1</sub> × <sup>i</sup><sub>i+1</sub>R "
       "<sup>i+1</sup>f<sub>i+1</sub>",
       "τ<sub>i</sub>\t = <sup>i</sup>n<sub>i</sub><sup>T</sup> <sup>i</sup>Ẑ<sub>i</sub>"},
      w.next_eq());
  const std::string f1 = w.next_fig();
  d.paragraph("The data flow of both passes is drawn in " + f1 + ".");
  w.figure(f1, "newton-euler-flow", 1.0);
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  w.section("Worked example: the " + n.puma.robot().display_name() + " at " + figures::pose_plain(n.session.configuration));
  d.paragraph(
      "At rest (q̇ = q̈ = 0) only gravity loads the joints. lib's <tt>rne</tt> gives, as the "
      "toolbox's <tt>p560.rne(qn, qz, qz)</tt>:");
  d.math_row(
      {MathItem::t("τ(q<sub>n</sub>) = "), MathItem::m({cells(n.tau_qn)}), MathItem::t(" " + units::torque)});
  d.paragraph("so joint 2 needs " + units::with_unit(num(n.tau_qn(1)), units::torque) + " and joint 3 " +
              units::with_unit(num(n.tau_qn(2)), units::torque) + ". Without gravity, <tt>rne(qn, qz, qz, 'gravity', [0 0 0])</tt> = " +
              row_text(n.tau_qn_nograv) + ". Spinning joint 1 at " + par(n.qd1(0)) +
              " rad/s without gravity: " + row_text(n.tau_qd1) + ".");
  const std::string f2 = w.next_fig();
  d.paragraph("The pose is shown in " + f2 + ".");
  w.figure(f2, "puma-qn", 0.6);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& /*n*/) {
  w.paper_question(
      "Why does the algorithm start the outward iterations with v̇<sub>0</sub> = (0, 0, g) "
      "instead of adding gravity to every link?",
      "Accelerating the base upward by g is equivalent to gravity acting on every link; "
      "it propagates through the outward pass at no extra cost.");
  w.paper_question("What is the cost of RNE for an n-joint arm and why?",
                   "O(n): one outward and one inward pass, each a fixed amount of work per link.");
}

}  // namespace

Chapter newton_euler_chapter(const Numbers& n) {
  return {"The iterative Newton-Euler formulation",
          {"• State Newton's and Euler's equations for one link.",
           "• Run the outward iterations (velocities, accelerations) and the inward iterations "
           "(forces, torques).",
           "• Compute the gravity torques of the " + n.puma.robot().display_name() + " at its nominal pose."},
          "Theory",
          {theory, worked_example, paper_questions},
          "newton-euler",
          {"□ I can say which quantities flow outward and which inward.",
           "□ I can reproduce τ(q<sub>n</sub>)<sub>2</sub> = " + units::with_unit(num(n.tau_qn(1)), units::torque) + "."}};
}

}  // namespace dynlab::workbook
