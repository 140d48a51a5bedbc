// The workbook's chapter on the toolbox session's second half (Lecture 14): friction, the
// payload, the base wrench before and after it, the JᵀW term and the motors' inertia.
#include "chapters.hpp"
#include "../units.hpp"
#include "dynlab/document/plain_math.hpp"
#include "dynlab/figures/figures.hpp"

namespace dynlab::workbook {

namespace {

std::string row_of(const VecX& v) {
  std::string out;
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + num(v(i));
  return out;
}

void friction_part(Writer& w, Document& d, const Numbers& n) {
  d.paragraph(
      "The last terms of Q = M(q)q̈ + C(q, q̇)q̇ + F(q̇) + G(q) + J(q)<sup>T</sup>W come from "
      "parameters the toolbox prints with <tt>p560.links(1).dyn</tt>: the motor's viscous friction "
      "B, its Coulomb friction Tc (one value for each direction), its rotor inertia Jm, and the gear "
      "ratio G between motor and link. Seen from the link, through the gearbox:");
  d.equations({"τ<sub>f</sub>\t = −|G| (B |G| q̇ + Tc),   F(q̇) = −τ<sub>f</sub>",
               "Tc\t = Tc⁺ for q̇ > 0,  Tc⁻ for q̇ &lt; 0,  none at rest"},
              w.next_eq());
  const LinkDynamics& j1 = n.puma.robot().links[0].dyn;
  d.paragraph("Joint 1 of the " + n.puma.robot().display_name() + " has B = " + par(j1.B) + ", Tc⁺ = " + par(j1.Tc_pos) + ", Tc⁻ = " + par(j1.Tc_neg) +
              ", G = " + par(j1.G) + ". At q̇ = (" + row_text_commas(n.qd1) +
              ") rad/s lib's <tt>friction</tt> gives τ<sub>f</sub> = (" + row_of(n.tau_f_qd1) + ") " + units::torque + ".");
}

void payload_part(Writer& w, Document& d, const Numbers& n) {
  w.section("The payload and the base wrench Wb");
  const Vec3& p = n.session.payload_offset;
  d.paragraph("<tt>p560.payload(" + par(n.session.payload_mass) + ", [" + par(p.x()) + " " + par(p.y()) + " " +
              par(p.z()) + "])</tt> replaces the last link's mass and centre of mass (it does not add to them; the "
              "inertia tensor stays). At rest the base carries the whole weight, so W<sub>b</sub> = "
              "[f; n] needs no dynamics:");
  d.equations({"f\t = Σ<sub>i</sub> m<sub>i</sub> g,   n = Σ<sub>i</sub> p<sub>Ci</sub> × m<sub>i</sub> g"}, w.next_eq());
  const std::string& pose = n.session.configuration;  // the session's named configuration
  d.table({"At " + document::plain_math_markup(figures::pose_plain(pose)), "f (N)", "n (" + units::torque + ")"},
          {{"before the payload", vec3(n.base_wrench_unloaded.head<3>()), vec3(n.base_wrench_unloaded.tail<3>())},
           {"after it (the lecture's W<sub>b</sub>)", vec3(n.base_wrench.head<3>()), vec3(n.base_wrench.tail<3>())}},
          {0.34, 0.33, 0.33});
}

void wrench_and_motors(Writer& w, Document& d, const Numbers& n) {
  w.section("The JᵀW term and the motors");
  d.paragraph(
      "A wrench W = [F; M] that the end-effector exerts on its surroundings, given in the "
      "end-effector frame (<tt>rne(..., 'fext', W)</tt>), adds J<sub>e</sub>(q)<sup>T</sup>W to τ, with the "
      "Jacobian in that same frame (<tt>jacobe</tt>). The rotors add their inertia to M's diagonal:");
  d.equations({"τ<sub>W</sub>\t = J<sub>e</sub>(q)<sup>T</sup> W",
               "itorque(q, q̈)\t = (M(q) + diag(G² Jm)) q̈"},
              w.next_eq());
  d.paragraph("For the " + n.puma.robot().display_name() + ", G² Jm = (" + row_of(n.armature) + ") " + units::inertia + ".");
}

void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question("Why does W<sub>b</sub>'s vertical force change with the payload by less than its weight?",
                   "payload() replaces the last link's mass: the base carries " + num(n.base_wrench(2) - n.base_wrench_unloaded(2)) +
                       " N more, the payload's weight minus the last link's.");
  w.paper_question("Why is the motor inertia G² Jm and not Jm?",
                   "The rotor turns G times as fast as the link, and its torque reaches the link multiplied by G.");
}

}  // namespace

Chapter toolbox_dynamics_chapter(const Numbers& /*n*/) {
  return {"Friction, payload, wrenches and motors",
          {"• Compute friction through the gear ratio.", "• Apply a payload and compute the base wrench before and after.",
           "• Add an end-effector wrench with J<sub>e</sub><sup>T</sup>W, and the motors' inertia."},
          "Friction",
          {friction_part, payload_part, wrench_and_motors, paper_questions},
          "toolbox-dynamics",
          {"□ I can write τ<sub>f</sub> from B, Tc and G.", "□ I know why W<sub>b</sub>'s force is Σ m g at rest."}};
}

}  // namespace dynlab::workbook
