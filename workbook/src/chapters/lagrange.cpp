// The workbook's chapter on the Lagrangian formulation (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& /*n*/) {
  d.equations({"ℒ(Θ, Θ̇)\t = k(Θ, Θ̇) − u(Θ)", "d/dt ∂ℒ/∂Θ̇ − ∂ℒ/∂Θ\t = τ"}, w.next_eq());
  d.paragraph(
      "For the planar two-link arm (θ<sub>1</sub> from x<sub>0</sub>, θ<sub>2</sub> from link 1, "
      "gravity along −y<sub>0</sub>):");
  d.equations(
      {"k<sub>1</sub>\t = ½ m<sub>1</sub> l<sub>c1</sub>² θ̇<sub>1</sub>² + ½ I<sub>1</sub> "
       "θ̇<sub>1</sub>²",
       "k<sub>2</sub>\t = ½ m<sub>2</sub> (l<sub>1</sub>² θ̇<sub>1</sub>² + l<sub>c2</sub>² "
       "(θ̇<sub>1</sub>+θ̇<sub>2</sub>)² "
       "+ 2 l<sub>1</sub> l<sub>c2</sub> c<sub>2</sub> θ̇<sub>1</sub>(θ̇<sub>1</sub>+θ̇<sub>2</sub>)) "
       "+ ½ I<sub>2</sub> (θ̇<sub>1</sub>+θ̇<sub>2</sub>)²",
       "u<sub>1</sub>\t = m<sub>1</sub> g l<sub>c1</sub> s<sub>1</sub>,   u<sub>2</sub> = "
       "m<sub>2</sub> g "
       "(l<sub>1</sub> s<sub>1</sub> + l<sub>c2</sub> s<sub>12</sub>)",
       "M<sub>11</sub>\t = m<sub>1</sub> l<sub>c1</sub>² + m<sub>2</sub> (l<sub>1</sub>² + "
       "l<sub>c2</sub>² + "
       "2 l<sub>1</sub> l<sub>c2</sub> c<sub>2</sub>) + I<sub>1</sub> + I<sub>2</sub>",
       "M<sub>12</sub>\t = M<sub>21</sub> = m<sub>2</sub> (l<sub>c2</sub>² + l<sub>1</sub> "
       "l<sub>c2</sub> c<sub>2</sub>) + I<sub>2</sub>,"
       "   M<sub>22</sub> = m<sub>2</sub> l<sub>c2</sub>² + I<sub>2</sub>",
       "G<sub>1</sub>\t = (m<sub>1</sub> l<sub>c1</sub> + m<sub>2</sub> l<sub>1</sub>) g "
       "c<sub>1</sub> + "
       "m<sub>2</sub> l<sub>c2</sub> g c<sub>12</sub>,   G<sub>2</sub> = m<sub>2</sub> "
       "l<sub>c2</sub> g c<sub>12</sub>"},
      w.next_eq());
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  w.section("Worked example: the twolink model");
  d.paragraph("With m<sub>1</sub> = " + num(n.p2.m1, 1) + ", m<sub>2</sub> = " + num(n.p2.m2, 1) +
              " kg, l<sub>1</sub> = " + num(n.p2.l1, 1) +
              " m, l<sub>c1</sub> = l<sub>c2</sub> = " + num(n.p2.lc1, 2) +
              " m, at θ = q<sub>n</sub> = (" + num(n.lag_theta(0)) + ", " + num(n.lag_theta(1)) +
              ") rad, θ̇ = (" + par(n.lag_thetad(0)) + ", " + par(n.lag_thetad(1)) +
              ") rad/s, θ̈ = (" + par(n.lag_thetadd(0)) + ", " + par(n.lag_thetadd(1)) +
              ") rad/s², lib's "
              "<tt>planar_2r_dynamics</tt> gives:");
  d.table({"Quantity", "Value"},
          {{"k<sub>1</sub>, k<sub>2</sub> (J)", num(n.lag.k1) + ", " + num(n.lag.k2)},
           {"u<sub>1</sub>, u<sub>2</sub> (J)", num(n.lag.u1) + ", " + num(n.lag.u2)},
           {"ℒ = k − u (J)", num(n.lag.L)},
           {"M<sub>11</sub>, M<sub>12</sub>, M<sub>22</sub>",
            num(n.lag.M(0, 0)) + ", " + num(n.lag.M(0, 1)) + ", " + num(n.lag.M(1, 1))},
           {"G (" + units::torque + ")", num(n.lag.G(0)) + ", " + num(n.lag.G(1))},
           {"τ (" + units::torque + ")", num(n.lag.tau(0)) + ", " + num(n.lag.tau(1))}},
          {0.4, 0.6});
  const std::string f = w.next_fig();
  d.paragraph(f + " compares the Lagrangian torques with Newton-Euler along a motion.");
  w.figure(f, "ne-vs-lagrange", 0.75);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question("Show that ∂ℒ/∂θ̇ = M(θ) θ̇ for the two-link arm.",
                   "k = ½ θ̇<sup>T</sup> M(θ) θ̇ with M symmetric and u independent of θ̇, so "
                   "∂ℒ/∂θ̇ = ∂k/∂θ̇ = M θ̇. Here: (" +
                       num(n.lag.dL_dthetad(0)) + ", " + num(n.lag.dL_dthetad(1)) + ").",
                   5);
  w.paper_question("When would you prefer Lagrange over Newton-Euler?",
                   "For closed-form, symbolic models of small arms (insight, control design); "
                   "Newton-Euler is O(n) and better for numeric inverse dynamics of long chains.");
}

}  // namespace

Chapter lagrange_chapter(const Numbers& /*n*/) {
  return {"The Lagrangian formulation",
          {"• Build the Lagrangian L = k − u of the two-link arm.",
           "• Apply the Euler-Lagrange equation and collect M, C and G.",
           "• Compare with the Newton-Euler result."},
          "Theory",
          {theory, worked_example, paper_questions},
          "lagrange",
          {"□ I can write k and u for a two-link arm.",
           "□ I know that both formulations give the same τ."}};
}

}  // namespace dynlab::workbook
