// The workbook's appendix: the models' parameters and the notation.
#include "chapters.hpp"

namespace dynlab::workbook {

void write_appendix(Writer& w) {
  Document& d = w.d;
  const Numbers& n = w.n;
  d.set_header("Appendix");
  d.chapter_heading("Appendix", "Model parameters and notation", "appendix");
  w.pages["appendix"] = d.page();
  w.outline_parent = d.outline(0, "Appendix: parameters and notation", "appendix");
  ++w.chapter;  // after the last chapter
  auto params = [&](const Model& m, const std::string& title) {
    std::vector<std::vector<std::string>> rows;
    const Robot& r = m.robot();
    for (int i = 0; i < r.n(); ++i) {
      const Link& l = r.links[static_cast<std::size_t>(i)];
      rows.push_back(
          {std::to_string(i + 1), num(l.dh.d, 4), num(l.dh.a, 4), num(l.dh.alpha, 4),
           num(l.dyn.m, 2),
           num(l.dyn.r(0), 3) + " " + num(l.dyn.r(1), 3) + " " + num(l.dyn.r(2), 3),
           num(l.dyn.I(0, 0), 3) + " " + num(l.dyn.I(1, 1), 3) + " " + num(l.dyn.I(2, 2), 3),
           num(l.dyn.Jm, 5), num(l.dyn.G, 2)});
    }
    d.table({"j", "d (m)", "a (m)", "α (rad)", "m (kg)", "r (m)",
             "I<sub>xx</sub> I<sub>yy</sub> I<sub>zz</sub>", "J<sub>m</sub>", "G"},
            rows, {0.05, 0.09, 0.09, 0.1, 0.09, 0.19, 0.19, 0.1, 0.1}, title);
  };
  w.section("Puma 560");
  params(n.puma,
         "Table A.1  Puma 560 (standard DH), total mass " + num(n.puma.total_mass(), 2) + " kg");
  d.paragraph("Named configurations: q<sub>z</sub> = (" + row_text(n.qz) + "), q<sub>r</sub> = (" +
              row_text(n.qr) + "), q<sub>n</sub> = (" + row_text(n.qn) + ").");
  w.section("Two-link arm");
  params(n.two, "Table A.2  twolink, total mass " + num(n.two.total_mass(), 2) + " kg");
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
          {0.3, 0.7}, "Table A.3  Notation");
}

}  // namespace dynlab::workbook
