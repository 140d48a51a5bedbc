// The workbook's chapter on the equations of motion (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"
#include "dynlab/examples/falling_arm.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& /*n*/) {
  d.equations({"Q\t = M(q) q̈ + C(q, q̇) q̇ + F(q̇) + G(q) + J(q)<sup>T</sup> W"}, w.next_eq());
  d.paragraph(
      "M is the joint-space inertia matrix, C the Coriolis and centripetal matrix, F the "
      "friction, G the gravity load and J<sup>T</sup>W the torque of a wrench W at the "
      "end-effector. Each term is one call of inverse dynamics: G(q) = rne(q, 0, 0), "
      "column j of M(q) = rne(q, 0, e<sub>j</sub>) without gravity, C(q, q̇) q̇ = rne(q, q̇, 0) "
      "without gravity.");
}

void toolbox_session(Writer& w, Document& d, const Numbers& n) {
  w.section("The toolbox session, computed by lib");
  d.paragraph("Gravity load at the nominal pose (<tt>p560.gravload(qn)</tt>):");
  d.math_row({MathItem::t("G(q<sub>n</sub>) = "), MathItem::m({cells(n.G_qn)})});
  d.paragraph("Inertia matrix (<tt>p560.inertia(qn)</tt>), diagonal " +
              row_text(n.M_qn.diagonal()) + ":");
  d.math_row({MathItem::t("M(q<sub>n</sub>) = "), MathItem::m(matrix_cells(n.M_qn))}, w.next_eq());
  d.paragraph(
      "Like the toolbox's, this M includes the motors' inertia G²J<sub>m</sub> on the diagonal. "
      "The rigid-body M of the links alone, which the programming exercise asks for, has "
      "diagonal " +
      row_text(n.M_rigid_qn.diagonal()) + ".");
  const std::string f1 = w.next_fig(), f2 = w.next_fig();
  d.paragraph(f1 + " shows M(q<sub>n</sub>) as an image; " + f2 +
              " the joint trajectory "
              "<tt>" +
              jtraj_call(n.session) + "</tt> whose gravity torques are listed in Table " +
              std::to_string(w.chapter) + ".1.");
  w.figure(f1, "inertia-qn", 0.55);
  w.figure(f2, "jtraj", 0.75);
  std::vector<std::vector<std::string>> rows;
  for (int i = 0; i < n.q_traj.rows(); ++i)
    rows.push_back({std::to_string(i + 1), num(n.q_traj(i, 1)), num(n.q_traj(i, 2)),
                    num(n.tau_traj(i, 1)), num(n.tau_traj(i, 2))});
  d.table(
      {"step", "q<sub>2</sub>", "q<sub>3</sub>", "τ<sub>2</sub> (" + units::torque + ")", "τ<sub>3</sub> (" + units::torque + ")"},
      rows, {0.12, 0.22, 0.22, 0.22, 0.22},
      "Table " + std::to_string(w.chapter) + ".1  rne(q, 0·q, 0·q) along " + jtraj_maths(n.session));
  d.paragraph("Coriolis matrix for q̇ = (" + row_text_commas(n.qd_coriolis) +
              ") (<tt>p560.coriolis(qn, qd)</tt>):");
  d.math_row({MathItem::t("C = "), MathItem::m(matrix_cells(n.C_qn))});
  const std::string f3 = w.next_fig();
  d.paragraph(
      "Friction of joint 1 (viscous and Coulomb, motor side times the gear ratio) is "
      "plotted in " +
      f3 + ".");
  w.figure(f3, "friction-joint1", 0.7);
  const std::string f_move = w.next_fig(), f_fall = w.next_fig();
  d.paragraph("The motion itself: " + f_move + " is <tt>jtraj</tt> with a clock, " + f_fall +
              " the arm released at rest under gravity and the toolbox's full friction, viscous "
              "and Coulomb (<tt>fdyn</tt>; the Coulomb step is smoothed below " +
              par(examples::falling_arm().coulomb_velocity) + " rad/s, so a joint it holds creeps "
              "slower than that). The fall ends when a joint or the tool reaches the floor, " +
              par(examples::falling_arm().floor_below_base) + " m below the base, or after " +
              par(examples::falling_arm().duration) + " s. On paper each is its still, the motion ghosted; "
              "<tt>figures</tt> and the lessons' <tt>--figures</tt> write them as animated PNGs "
              "(<tt>jtraj-motion.png</tt>, <tt>fdyn-fall.png</tt>) that a browser plays.");
  w.figure(f_move, "jtraj-motion", 0.7);
  w.figure(f_fall, "fdyn-fall", 0.7);
}

void payload_and_base_force(Writer& w, Document& d, const Numbers& n) {
  w.section("Payload and base force");
  d.paragraph("After <tt>p560.payload(" + par(n.session.payload_mass) + ", [" +
              par(n.session.payload_offset.x()) + " " + par(n.session.payload_offset.y()) + " " +
              par(n.session.payload_offset.z()) + "])</tt> the inertia grows:");
  d.math_row(
      {MathItem::t("M<sub>loaded</sub>(q<sub>n</sub>) = "), MathItem::m(matrix_cells(n.M_loaded))});
  d.paragraph("The wrench the base exerts on link 1 (<tt>[Q, Wb] = rne(qn, qz, qz)</tt>):");
  std::vector<std::string> wb;
  for (int i = 0; i < 6; ++i) wb.push_back(num(n.base_wrench(i)));
  d.math_row({MathItem::t("W<sub>b</sub><sup>T</sup> = "), MathItem::m({wb})});
  d.paragraph("The vertical force " + num(n.base_wrench(2)) + " N equals the total mass " +
              num(n.loaded_mass, 2) + " kg times g = " + par(n.puma_g) +
              " m/s²: at rest the base carries the whole arm.");
  const std::string f4 = w.next_fig();
  d.paragraph(f4 + " draws this wrench at the base of the loaded arm.");
  w.figure(f4, "base-wrench", 0.7);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question(
      "Why is the vertical base force " + num(n.base_wrench(2)) + " N, independent of the pose?",
      "At rest the base must carry the weight of every link: Σ m g = " + num(n.loaded_mass, 2) +
          " × " + par(n.puma_g) + " = " + num(n.loaded_weight) + " N.");
  w.paper_question(
      "Which entries of M change most with the payload, and why?",
      "M<sub>11</sub>, M<sub>22</sub>, M<sub>33</sub> (the big joints) gain most: the payload "
      "sits far from their axes; M<sub>66</sub> is unchanged because the payload is on joint 6's "
      "axis.");
}

}  // namespace

Chapter equations_of_motion_chapter(const Numbers& n) {
  return {"The equations of motion",
          {"• Read the rigid-body equations of motion term by term.",
           "• Obtain M(q), C(q, q̇), G(q), friction and the base wrench from inverse dynamics.",
           "• See the effect of a payload on the inertia and on the base force."},
          "Theory",
          {theory, toolbox_session, payload_and_base_force, paper_questions},
          "equations-of-motion",
          {"□ I can obtain each term of the equations of motion from rne.",
           "□ I can explain " + num(n.base_wrench(2)) + " N = " + num(n.loaded_mass, 2) + " kg × " +
               par(n.puma_g) + " m/s²."}};
}

}  // namespace dynlab::workbook
