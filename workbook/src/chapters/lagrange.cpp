// The workbook's chapter on the Lagrangian formulation (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"
#include "cost.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/examples/planar_rp_arm.hpp"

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
  const examples::LagrangeArm& arm = examples::lagrange_arm();
  const bool own = arm.provenance.source == examples::Source::student;
  w.section(own ? "Worked example: your own two-link arm" : "Worked example: the twolink model");
  d.paragraph("With m<sub>1</sub> = " + par(n.p2.m1) + " kg, m<sub>2</sub> = " + par(n.p2.m2) +
              " kg, l<sub>1</sub> = " + par(n.p2.l1) + " m, l<sub>c1</sub> = " + par(n.p2.lc1) +
              " m, l<sub>c2</sub> = " + par(n.p2.lc2) + " m, I<sub>1</sub> = " + par(n.p2.I1) +
              " " + units::inertia + ", I<sub>2</sub> = " + par(n.p2.I2) + " " + units::inertia + " (" + escape_markup(origin(arm.provenance)) +
              "), at θ = q<sub>n</sub> = (" + num(n.lag_theta(0)) + ", " + num(n.lag_theta(1)) +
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

/// C from the Christoffel symbols and τ from the Euler-Lagrange equation: the exercise's two_link_coriolis
/// and two_link_torque, with lib's numbers at the worked example's state.
void coriolis_and_torque(Writer& w, Document& d, const Numbers& n) {
  w.section("C from the Christoffel symbols, and τ");
  d.paragraph(
      "Only c<sub>2</sub> in M depends on θ, so the only nonzero partials are ∂M<sub>11</sub>/∂θ<sub>2</sub> = 2h "
      "and ∂M<sub>12</sub>/∂θ<sub>2</sub> = ∂M<sub>21</sub>/∂θ<sub>2</sub> = h. The Christoffel sums give C, "
      "and the Euler-Lagrange equation collects into τ:");
  d.equations({"C<sub>kj</sub>\t = Σ<sub>i</sub> ½ (∂M<sub>kj</sub>/∂θ<sub>i</sub> + ∂M<sub>ki</sub>/∂θ<sub>j</sub> "
               "− ∂M<sub>ij</sub>/∂θ<sub>k</sub>) θ̇<sub>i</sub>",
               "h\t = −m<sub>2</sub> l<sub>1</sub> l<sub>c2</sub> s<sub>2</sub>,   C = [h θ̇<sub>2</sub>, "
               "h (θ̇<sub>1</sub> + θ̇<sub>2</sub>); −h θ̇<sub>1</sub>, 0]",
               "τ\t = d/dt ∂ℒ/∂θ̇ − ∂ℒ/∂θ = M(θ) θ̈ + C(θ, θ̇) θ̇ + G(θ)"},
              w.next_eq());
  d.table({"Quantity", "Value"},
          {{"h (" + units::inertia + ")", num(n.lag.h)},
           {"C<sub>11</sub>, C<sub>12</sub>", num(n.lag.C(0, 0)) + ", " + num(n.lag.C(0, 1))},
           {"C<sub>21</sub>, C<sub>22</sub>", num(n.lag.C(1, 0)) + ", " + num(n.lag.C(1, 1))},
           {"τ (" + units::torque + ")", num(n.lag.tau(0)) + ", " + num(n.lag.tau(1))}},
          {0.4, 0.6});
  d.paragraph(
      "The exercise asks for both (<tt>two_link_coriolis</tt>, <tt>two_link_torque</tt>). Check yours: "
      "Ṁ − 2C is skew-symmetric, and at rest τ = G.");
}

/// The second mechanism, the planar RP arm: the exercise's rp_* functions, with lib's numbers at
/// the courseware's example (examples/planar_rp_arm.hpp).
void rp_arm(Writer& w, Document& d, const Numbers& n) {
  const examples::PlanarRpArm& e = examples::planar_rp_arm();
  const PlanarRpParameters& p = e.parameters;
  const PlanarRpTerms t = planar_rp_dynamics(p, e.q, n.lag_thetad, n.lag_thetadd);
  w.section("A second mechanism: the RP arm");
  d.paragraph("A revolute joint θ, then a prismatic joint that slides link 2 along the arm: q = (θ, d), d "
              "from joint 1's axis to link 2's centre of mass. Only M<sub>11</sub> depends on q, through d, "
              "and the Christoffel sums of ∂M<sub>11</sub>/∂d = 2m<sub>2</sub>d give C:");
  d.equations({"k	 = ½ (m<sub>1</sub>l<sub>c1</sub>² + I<sub>1</sub> + I<sub>2</sub> + m<sub>2</sub>d²) θ̇² + "
               "½ m<sub>2</sub>ḋ²,   u = (m<sub>1</sub>l<sub>c1</sub> + m<sub>2</sub>d) g sin θ",
               "C	 = [m<sub>2</sub>dḋ, m<sub>2</sub>dθ̇; −m<sub>2</sub>dθ̇, 0],   "
               "τ<sub>2</sub> = m<sub>2</sub>d̈ − m<sub>2</sub>dθ̇² + m<sub>2</sub>g sin θ"},
              w.next_eq());
  d.paragraph("With m<sub>1</sub> = " + par(p.m1) + ", m<sub>2</sub> = " + par(p.m2) + " kg, l<sub>c1</sub> = " +
              par(p.lc1) + " m, I<sub>1</sub> = " + par(p.I1) + ", I<sub>2</sub> = " + par(p.I2) + " " +
              units::inertia + " (" + origin(e.provenance) + ") at q = (" + num(e.q(0)) + ", " + par(e.q(1)) +
              "), q̇ = (" + par(n.lag_thetad(0)) + ", " + par(n.lag_thetad(1)) + "), q̈ = (" + par(n.lag_thetadd(0)) +
              ", " + par(n.lag_thetadd(1)) + "): M<sub>11</sub> = " + num(t.M(0, 0)) + ", C<sub>21</sub> = " +
              num(t.C(1, 0)) + ", τ = (" + num(t.tau(0)) + ", " + num(t.tau(1)) +
              "). <tt>lesson-lagrange --mechanism rp</tt> derives it step by step for any masses, lengths and "
              "inertias, and checks each against Newton-Euler on the same arm.");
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
          {theory, worked_example, coriolis_and_torque, rp_arm, cost_section, paper_questions},
          "lagrange",
          {"□ I can write k and u for a two-link arm.",
           "□ I know that both formulations give the same τ."}};
}

}  // namespace dynlab::workbook
