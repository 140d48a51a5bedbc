// The workbook's chapter on inertia tensors (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"

namespace dynlab::workbook {

namespace {

void theory(Writer& w, Document& d, const Numbers& /*n*/) {
  d.paragraph("The inertia tensor of a body in frame {A}:");
  d.math_row({MathItem::t("<sup>A</sup>I = "),
              MathItem::m({{"I<sub>xx</sub>", "−I<sub>xy</sub>", "−I<sub>xz</sub>"},
                           {"−I<sub>xy</sub>", "I<sub>yy</sub>", "−I<sub>yz</sub>"},
                           {"−I<sub>xz</sub>", "−I<sub>yz</sub>", "I<sub>zz</sub>"}})},
             w.next_eq());
  d.equations(
      {"I<sub>xx</sub>\t = ∭<sub>V</sub> (y² + z²) ρ dV,   I<sub>xy</sub> = ∭<sub>V</sub> x y ρ dV",
       "I<sub>yy</sub>\t = ∭<sub>V</sub> (x² + z²) ρ dV,   I<sub>xz</sub> = ∭<sub>V</sub> x z ρ dV",
       "I<sub>zz</sub>\t = ∭<sub>V</sub> (x² + y²) ρ dV,   I<sub>yz</sub> = ∭<sub>V</sub> y z ρ "
       "dV"},
      w.next_eq());
  d.paragraph(
      "The diagonal entries are the <i>moments</i> of inertia, the others the <i>products</i> "
      "of inertia. In the principal axes the products vanish. The parallel-axis theorem "
      "moves the tensor from the centre of mass C to a point A at P<sub>C</sub>:");
  d.equations({"<sup>A</sup>I\t = <sup>C</sup>I + m (P<sub>C</sub><sup>T</sup>P<sub>C</sub> 𝟙 − "
               "P<sub>C</sub>P<sub>C</sub><sup>T</sup>)"},
              w.next_eq());
}

void worked_example(Writer& w, Document& d, const Numbers& n) {
  const std::string f = w.next_fig();
  w.section("Worked example");
  d.paragraph("A solid box of mass " + par(n.solid.mass) +
              " kg with sides a = " + par(n.solid.size.x()) + ", b = " + par(n.solid.size.y()) +
              ", c = " + par(n.solid.size.z()) + " m (" + f + "; " +
              escape_markup(origin(n.solid.provenance)) +
              ", as in the lesson); lib's <tt>solid_box</tt> gives the tensor "
              "about its centre:");
  d.math_row({MathItem::t("<sup>C</sup>I = "), MathItem::m(matrix_cells(n.box.I_com, 5)),
              MathItem::t(" " + units::inertia)});
  w.figure(f, "box-inertia", 0.6);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question("Show that I<sub>xx</sub> of a box with sides a, b, c is m (b² + c²)/12.",
                   "∭ (y² + z²) ρ dV over the box: ρ a c b³/12 + ρ a b c³/12 = m (b² + c²)/12. For "
                   "the example: " +
                       num(n.box.I_com(0, 0), 5) + " " + units::inertia + ".",
                   5);
  w.paper_question(
      "Why are the products of inertia of the box zero in its centre frame?",
      "The box is symmetric about each coordinate plane through C, so the odd integrands "
      "x y, x z, y z integrate to zero.");
}

}  // namespace

Chapter inertia_tensors_chapter(const Numbers& /*n*/) {
  return {"Inertia tensors",
          {"• Describe the mass distribution of a rigid body by its inertia tensor.",
           "• Compute the moments and products of inertia of a box.",
           "• Move a tensor to another point with the parallel-axis theorem."},
          "Theory",
          {theory, worked_example, paper_questions},
          "inertia-tensors",
          {"□ I know the sign convention of the off-diagonal entries.",
           "□ I can apply the parallel-axis theorem to a tensor."}};
}

}  // namespace dynlab::workbook
