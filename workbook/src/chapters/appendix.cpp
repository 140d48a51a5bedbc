// The workbook's appendix: the models' parameters and the notation.
#include "chapters.hpp"
#include "../units.hpp"
#include "dynlab/document/plain_math.hpp"
#include "dynlab/figures/figures.hpp"

namespace dynlab::workbook {

void write_appendix(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  d.set_header("Appendix");
  d.chapter_heading("Appendix", "Model parameters and notation", "appendix");
  w.pages["appendix"] = d.page();
  w.outline_parent = d.outline(0, "Appendix: parameters and notation", "appendix");
  ++w.chapter;  // after the last chapter
  // The toolbox's digits, as the model files hold them (par: the shortest form, 6 significant
  // digits): d₃ = 0.15005, Jm = 0.0002, I₆ = 0.00015; nothing rounded away.
  auto params = [&](const Model& m, const std::string& title) {
    std::vector<std::vector<std::string>> rows;
    const Robot& r = m.robot();
    for (int i = 0; i < r.n(); ++i) {
      const Link& l = r.links[static_cast<std::size_t>(i)];
      rows.push_back({std::to_string(i + 1), par(l.dh.d), par(l.dh.a), par(l.dh.alpha), par(l.dyn.m),
                      par(l.dyn.r(0)) + "  " + par(l.dyn.r(1)) + "  " + par(l.dyn.r(2)),
                      par(l.dyn.I(0, 0)) + "  " + par(l.dyn.I(1, 1)) + "  " + par(l.dyn.I(2, 2))});
    }
    d.table({"j", "d (m)", "a (m)", "α (rad)", "m (kg)", "r (m)",
             "I<sub>xx</sub>  I<sub>yy</sub>  I<sub>zz</sub> (" + units::inertia + ")"},
            rows, {0.05, 0.1, 0.1, 0.12, 0.09, 0.24, 0.3}, title);
  };
  // Motor and friction data, motor side (the toolbox's Jm, B, Tc⁺, Tc⁻ and G).
  auto motors = [&](const Model& m, const std::string& title) {
    std::vector<std::vector<std::string>> rows;
    const Robot& r = m.robot();
    for (int i = 0; i < r.n(); ++i) {
      const LinkDynamics& dyn = r.links[static_cast<std::size_t>(i)].dyn;
      rows.push_back({std::to_string(i + 1), par(dyn.Jm), par(dyn.B), par(dyn.Tc_pos), par(dyn.Tc_neg), par(dyn.G)});
    }
    d.table({"j", "J<sub>m</sub> (" + units::inertia + ")", "B (" + units::torque + "·s/rad)", "T<sub>c</sub><sup>+</sup> (" + units::torque + ")",
             "T<sub>c</sub><sup>−</sup> (" + units::torque + ")", "G"},
            rows, {0.08, 0.18, 0.2, 0.18, 0.18, 0.18}, title);
  };
  auto configurations = [&](const Model& m) {
    std::string s = "Named configurations (rad): ";
    const auto& named = m.robot().configurations;
    for (std::size_t k = 0; k < named.size(); ++k)
      // As the pose captions write it: "q_r = (…) (ready, arm up)", the words from the model.
      s += (k ? "; " : "") + document::plain_math_markup(figures::pose_plain(named[k].name)) + " = (" +
           row_text_commas(named[k].q) + ")" +
           (named[k].title.empty() ? "" : " (" + escape_markup(named[k].title) + ")");
    d.paragraph(s + ".");
  };
  const std::string& puma = n.puma.robot().display_name();
  w.section(puma);
  params(n.puma, "Table A.1  " + puma + " (standard DH), total mass " + par(n.puma.total_mass()) + " kg");
  motors(n.puma, "Table A.2  " + puma + " motors and friction, motor side (Lesson 4: the friction torque)");
  configurations(n.puma);
  w.section("Two-link arm");
  params(n.two, "Table A.3  twolink, total mass " + par(n.two.total_mass()) + " kg");
  w.section("Notation");
  d.table({"Symbol", "Meaning"},
          {{"{A}, {B}", "coordinate frames"},
           {"<sup>A</sup><sub>B</sub>R", "rotation of {B} relative to {A}"},
           {"<sup>A</sup>V<sub>Q</sub>, <sup>A</sup>V̇<sub>Q</sub>",
            "velocity and acceleration of point Q in {A}"},
           {"<sup>A</sup>Ω<sub>B</sub>, <sup>A</sup>Ω̇<sub>B</sub>",
            "angular velocity and acceleration of {B} in {A}"},
           {"<sup>C</sup>I", "inertia tensor about the centre of mass"},
           {"<sup>i</sup>P<sub>C<sub>i</sub></sub>", "centre of mass of link i in {i}"},
           {"<sup>i</sup>f<sub>i</sub>, <sup>i</sup>n<sub>i</sub>",
            "force and moment exerted on link i by link i−1"},
           {"q, q̇, q̈ (θ, θ̇, θ̈)", "joint positions, velocities, accelerations"},
           {"M, C, F, G", "inertia matrix, Coriolis matrix, friction, gravity load"},
           {"J, J<sub>p</sub>", "manipulator Jacobian and its upper (force) half"},
           {"W, F<sub>tip</sub>", "end-effector wrench and tip force"},
           {"s<sub>12</sub>, c<sub>12</sub>",
            "sin(θ<sub>1</sub>+θ<sub>2</sub>), cos(θ<sub>1</sub>+θ<sub>2</sub>)"}},
          {0.3, 0.7}, "Table A.4  Notation");
}

}  // namespace dynlab::workbook
