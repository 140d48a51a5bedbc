// The workbook's chapter on static forces (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"

#include <cmath>
#include <vector>

#include "dynlab/examples/statics_sign.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& /*n*/) {
  d.paragraph(
      "<b>Kinematics</b> studies motion without the forces causing it; <b>kinetics</b> (dynamics) "
      "studies the forces. Statics tells us the joint torques that counteract external "
      "forces at the end-effector:");
  d.equations({"τ\t = J(q)<sup>T</sup> F<sub>tip</sub>,   τ: n×1,  J: 6×n,  F<sub>tip</sub>: 6×1"},
              w.next_eq());
  d.paragraph(
      "With forces only (F<sub>x</sub>, F<sub>y</sub>, F<sub>z</sub>) use the upper half "
      "J<sub>p</sub> of the Jacobian. For the planar two-link arm:");
  d.math_row({MathItem::t("J<sup>T</sup> = "),
              MathItem::m({{"−l<sub>1</sub>s<sub>1</sub> − l<sub>2</sub>s<sub>12</sub>",
                            "l<sub>1</sub>c<sub>1</sub> + l<sub>2</sub>c<sub>12</sub>"},
                           {"−l<sub>2</sub>s<sub>12</sub>", "l<sub>2</sub>c<sub>12</sub>"}})},
             w.next_eq());
}

/// The example's τ = Jᵀ F_tip as an equation: the lecture's stretched arm (θ = 0) with J's
/// entries worked out, else the product with c₁ and c₁₂ left in (true at every pose).
std::vector<MathItem> torque_equation(const examples::StaticsArm& arm, const std::string& F) {
  const std::string l1 = "l<sub>1</sub>", l2 = "l<sub>2</sub>";
  if (arm.theta.isZero(0))
    return {MathItem::t("τ = "), MathItem::m({{"0", l1 + " + " + l2}, {"0", l2}}), MathItem::m({{"0"}, {"−" + F}}),
            MathItem::t(" = "), MathItem::m({{"−" + F + "(" + l1 + " + " + l2 + ")"}, {"−" + F + " " + l2}})};
  return {MathItem::t("τ = J<sup>T</sup>"), MathItem::m({{"0"}, {"−" + F}}), MathItem::t(" = "),
          MathItem::m({{"−" + F + "(" + l1 + "c<sub>1</sub> + " + l2 + "c<sub>12</sub>)"},
                       {"−" + F + " " + l2 + "c<sub>12</sub>"}})};
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  const examples::StaticsArm& arm = n.arm;
  const bool stretched = arm.theta.isZero(0);  // the lecture's pose
  const std::string F = par(-arm.tip_force()(1));  // the weight m g, printed as the lecture does
  const std::string pose = stretched ? "θ<sub>1</sub> = θ<sub>2</sub> = 0 (the lecture's stretched arm)"
                                     : "θ<sub>1</sub> = " + num(arm.theta(0) * 180 / M_PI, 1) + "°, θ<sub>2</sub> = " +
                                           num(arm.theta(1) * 180 / M_PI, 1) + "° (" +
                                           escape_markup(examples::to_string(arm.load.source)) + " pose)";
  w.section("Worked example: holding " + par(arm.load_mass) + " kg");
  // The lecture's load says so in words; a drawn one names where it was drawn.
  const std::string whence = arm.load.source == examples::Source::lecture
                                 ? ", the lecture's load and tip force"
                                 : " (" + escape_markup(origin(arm.load)) + ")";
  d.paragraph("At " + pose + " the tip force is the weight, F<sub>tip</sub> = (0, −m g) = (0, " +
              par(arm.tip_force()(1)) + ") N with m = " + par(arm.load_mass) +
              " kg and g = " + par(arm.g) + " m/s²" + whence + ":");
  d.math_row(torque_equation(arm, F), w.next_eq());
  const std::string f = w.next_fig();
  d.paragraph("<b>Sign convention.</b> " +
              examples::statics_sign_convention("F<sub>tip</sub>", "J<sup>T</sup>", "τ<sub>hold</sub>"));
  const std::string lever1 = stretched ? "(l<sub>1</sub> + l<sub>2</sub>)" : "(l<sub>1</sub>c<sub>1</sub> + l<sub>2</sub>c<sub>12</sub>)";
  const std::string lever2 = stretched ? " l<sub>2</sub>" : " l<sub>2</sub>c<sub>12</sub>";
  d.paragraph("Result: τ<sub>1</sub> = −" + F + lever1 + " and τ<sub>2</sub> = −" + F + lever2 +
              ", the weight's moment" +
              (stretched ? std::string() : " (at θ = 0 both cosines are 1: the lecture's −m g(l<sub>1</sub> + l<sub>2</sub>), −m g l<sub>2</sub>)") +
              "; the motors supply τ<sub>hold</sub> = (" + F + lever1 + ", " + F + lever2 + "). With l<sub>1</sub> = " + par(arm.l1) +
              " m, l<sub>2</sub> = " + par(arm.l2) + " m (" + escape_markup(origin(arm.arm)) +
              "), lib's <tt>planar_2r_statics</tt> gives τ = (" + num(n.statics_tau(0), 0) + ", " +
              num(n.statics_tau(1), 0) + ") " + units::torque + " and τ<sub>hold</sub> = (" + num(n.statics_hold(0), 0) + ", " +
              num(n.statics_hold(1), 0) + ") " + units::torque + " (" + f + "; the lesson and the figure use the same arm).");
  w.figure(f, "two-link-statics", 0.65);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question("What are the dimensions of τ, J and F for a 6-joint arm and a full wrench?",
                   "τ is 6×1 (n×1), J is 6×6 (6×n), so Jᵀ is n×6, F is 6×1.");
  w.paper_question("Compute τ for the " + par(n.arm.load_mass) +
                       " kg example at θ<sub>1</sub> = " + par(n.raised_deg(0)) +
                       "°, θ<sub>2</sub> = " + par(n.raised_deg(1)) + "°. Explain.",
                   "J<sup>T</sup> first row = (−(l<sub>1</sub> + l<sub>2</sub>), 0): τ = (" + num(n.raised_tau(0), 0) +
                       ", " + num(n.raised_tau(1), 0) +
                       ") — the weight acts along the vertical arm, no moment about the joints.",
                   5);
}

}  // namespace

Chapter statics_chapter(const Numbers& n) {
  return {"Static forces",
          {"• Relate joint torques and task-space forces: τ = J(q)<sup>T</sup> F<sub>tip</sub>.",
           "• State the dimensions of τ, J and F.",
           "• Compute the torques that hold a " + par(n.arm.load_mass) +
               " kg weight with a two-link arm."},
          "Theory",
          {theory, worked_example, paper_questions},
          "statics",
          {"□ I can write Jᵀ for the two-link arm.",
           "□ I get τ₁ = " + units::with_unit(num(n.statics_tau(0), 0), units::torque) + " (the motors supply " +
               units::with_unit(num(n.statics_hold(0), 0), units::torque) + ") for l₁ = " + par(n.arm.l1) + " m, l₂ = " + par(n.arm.l2) + " m."}};
}

}  // namespace dynlab::workbook
