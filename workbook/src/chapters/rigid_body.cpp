// The workbook's chapter on rigid-body acceleration (Lecture 14).
#include "chapters.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& /*n*/) {
  d.paragraph(
      "The linear and angular accelerations are the time derivatives of the linear and "
      "angular velocity:");
  d.equations({"<sup>B</sup>V̇<sub>Q</sub>\t = d/dt <sup>B</sup>V<sub>Q</sub> = lim<sub>Δt→0</sub> "
               "[<sup>B</sup>V<sub>Q</sub>(t+Δt) − <sup>B</sup>V<sub>Q</sub>(t)] / Δt",
               "<sup>A</sup>Ω̇<sub>B</sub>\t = d/dt <sup>A</sup>Ω<sub>B</sub> = lim<sub>Δt→0</sub> "
               "[<sup>A</sup>Ω<sub>B</sub>(t+Δt) − <sup>A</sup>Ω<sub>B</sub>(t)] / Δt",
               "v̇<sub>A</sub>\t = <sup>U</sup>V̇<sub>AORG</sub>,   ω̇<sub>A</sub> = "
               "<sup>U</sup>Ω̇<sub>A</sub>"},
              w.next_eq());
  const std::string e_lin = w.next_eq("linear acceleration");
  d.paragraph(
      "<b>Linear acceleration.</b> For a point Q fixed in {B}, the rate of change of its "
      "velocity seen from {A} is (Equation " +
      e_lin + ")");
  d.equations(
      {"<sup>A</sup>V̇<sub>Q</sub>\t = <sup>A</sup>V̇<sub>BORG</sub> + <sup>A</sup>Ω<sub>B</sub> × "
       "(<sup>A</sup>Ω<sub>B</sub> × <sup>A</sup><sub>B</sub>R <sup>B</sup>Q)",
       "\t + <sup>A</sup>Ω̇<sub>B</sub> × <sup>A</sup><sub>B</sub>R <sup>B</sup>Q"},
      e_lin);
  d.paragraph(
      "<b>Angular acceleration.</b> For a frame {C} rotating in {B}, which rotates in {A}:");
  d.equations(
      {"<sup>A</sup>Ω̇<sub>C</sub>\t = <sup>A</sup>Ω̇<sub>B</sub> + <sup>A</sup><sub>B</sub>R "
       "<sup>B</sup>Ω̇<sub>C</sub> + <sup>A</sup>Ω<sub>B</sub> × <sup>A</sup><sub>B</sub>R "
       "<sup>B</sup>Ω<sub>C</sub>"},
      w.next_eq());
  const std::string f1 = w.next_fig();
  d.paragraph("The terms are drawn in " + f1 + ".");
  w.figure(f1, "rigid-body", 0.7);
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  w.section("Worked example");
  const examples::RotatingBody& e = n.body;
  d.paragraph("An arm {B} on a turntable is turned by <sup>A</sup><sub>B</sub>R = rpy" + par3(e.rpy) + " (" +
              par(n.body_turn_deg) + "° about z) from {A}; it turns with Ω = " +
              par3(e.body.omega) + " rad/s and speeds up with Ω̇ = " + par3(e.body.omegadot) +
              " rad/s², on a cart whose "
              "acceleration is <sup>A</sup>V̇<sub>BORG</sub> = " +
              par3(e.body.vdot) + " m/s². The point Q = " + par3(e.point.position) +
              " m is fixed in {B}. (The numbers are " + escape_markup(origin(e.provenance)) +
              "; the lesson and the figure use the same.) lib's <tt>point_acceleration</tt> gives, "
              "term by term:");
  d.table({"Term", "Expression", "Value (m/s²)"},
          {{"origin", "<sup>A</sup>V̇<sub>BORG</sub>", vec3(n.acc.origin)},
           {"tangential", "Ω̇ × R Q", vec3(n.acc.tangential)},
           {"centripetal", "Ω × (Ω × R Q)", vec3(n.acc.centripetal)},
           {"total", "<sup>A</sup>V̇<sub>Q</sub>", vec3(n.acc.total)}},
          {0.25, 0.35, 0.4});
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question(
      "Why does a point fixed in a frame that rotates at constant angular velocity "
      "still accelerate? Name the term and its direction.",
      "The centripetal term Ω × (Ω × R Q) is non-zero whenever Ω ≠ 0 and Q is off the "
      "axis; it points from Q towards the rotation axis (here " +
          vec3(n.acc.centripetal) + " m/s²).");
  w.paper_question(
      "Q moves in {B} with velocity <sup>B</sup>V<sub>Q</sub>. Which two terms must be added "
      "to Equation " +
          w.equation("linear acceleration") + "?",
      "The Coriolis term 2 Ω × R <sup>B</sup>V<sub>Q</sub> and the relative acceleration "
      "R <sup>B</sup>V̇<sub>Q</sub>.");
}

}  // namespace

Chapter rigid_body_chapter(const Numbers& /*n*/) {
  return {"Rigid-body acceleration",
          {"• Define the linear and angular acceleration of a rigid body as time derivatives.",
           "• Compute the acceleration of a point of a rotating frame, term by term.",
           "• Compose the angular accelerations of two frames."},
          "Theory",
          {theory, worked_example, paper_questions},
          "rigid-body-acceleration",
          {"□ I can write <sup>A</sup>V̇<sub>Q</sub> from memory and name each term.",
           "□ I know why the angular accelerations of chained frames need a cross-product term."}};
}

}  // namespace dynlab::workbook
