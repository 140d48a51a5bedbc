// The workbook's chapter on ethics in robotics (Lecture 14).
#include "chapters.hpp"
#include "../units.hpp"
#ifdef DYNLAB_WORKBOOK_HAVE_ETHICS
#include "dynlab/ethics/catalogue.hpp"
#endif

namespace dynlab::workbook {

namespace {

void impact(Writer& w, Document& d, const Numbers& /*n*/) {
  const std::string table = "Table " + std::to_string(w.chapter) + ".1";
  d.paragraph(
      "Ethics in robotics refers to the moral principles that govern the design, development, "
      "deployment and use of robots and autonomous systems. It involves considering the "
      "societal, environmental and individual implications of these technologies. " + table +
      " lists the areas the lecture names, with the question each raises.");
  d.table(
      {"Impact area", "Question to ask"},
      {{"Safety", "Can the robot harm people around it? What forces can it exert? (Chapter 4–6)"},
       {"Privacy", "What does it sense and record, and who sees it?"},
       {"Employment", "Whose work does it change or replace?"},
       {"Autonomy", "Which decisions does it take without a human?"},
       {"Bias", "Does it work equally well for everyone?"}},
      {0.25, 0.75}, table + "  The lecture's impact areas");
}

void ethical_dilemmas(Writer& w, Document& d, const Numbers& /*n*/) {
  w.section("Ethical dilemmas");
  d.bullets(
      {"<b>Human-robot interaction.</b> As robots become integrated into society, dilemmas arise "
       "in "
       "how humans interact with them; robot rights, responsibilities and moral agency challenge "
       "traditional frameworks.",
       "<b>Autonomous weapons.</b> Delegating life-and-death decisions to machines raises grave "
       "concerns; international regulation to prevent misuse is paramount."});
}

void principles_and_moving_forward(Writer& w, Document& d, const Numbers& /*n*/) {
  w.section("Principles and moving forward");
  d.paragraph(
      "<b>Principles for ethical robotics:</b> transparency, accountability, privacy, fairness, "
      "beneficence. <b>Moving forward:</b> a collaborative approach, education and awareness, "
      "continuous evaluation. Company statements such as Boston Dynamics' ethical principles "
      "(curiosity and respect for humans and animals; the human element in human-robot "
      "partnerships) are one example of putting these into words.");
}

void scenarios(Writer& w, Document& d, const Numbers& /*n*/) {
  w.section("Scenarios");
  bool listed = false;
#ifdef DYNLAB_WORKBOOK_HAVE_ETHICS
  try {
    const ethics::Catalogue cat = ethics::load_catalogue();
    d.paragraph(
        "The reflection module (<tt>build/bin/ethics-reflection --scenario ID</tt>, in the source "
        "tree and in the student bundle) ships these scenarios; "
        "pick one, answer its questions there, and use the space below for notes.");
    for (const auto& s : cat.scenarios) {
      std::vector<std::string> lines{escape_markup(s.summary)};
      for (const auto& q : s.questions) lines.push_back("• " + escape_markup(q));
      d.box(s.title + "  (" + s.id + ")", lines, scenario_fill);
    }
    listed = !cat.scenarios.empty();
  } catch (const std::exception&) {
    listed = false;
  }
#endif
  if (!listed)
    d.box("Scenarios — to be filled in",
          {"The ethics module's scenario list was not available when this workbook was built. "
           "Your instructor will hand out the scenarios; note the one you discuss here."},
          missing_fill);
}

/// The chapter's paper questions (written with its "Check yourself" box).
void paper_questions(Writer& w, Document& /*d*/, const Numbers& n) {
  w.paper_question(
      "A collaborative arm holds a " + par(n.arm.load_mass) +
          " kg part near a worker. Which impact "
          "areas and principles apply, and which number from Chapter 6 matters?",
      "Safety first (joint 1's motor must supply τ<sub>hold</sub> = " + units::with_unit(num(n.statics_hold(0), 0), units::torque) +
          " just to hold the part, Chapter 6's sign convention; a fault "
          "could release or swing it), then accountability and transparency: the worker must know "
          "the arm's limits. Look for force limits and a protective stop.",
      6);
  w.paper_question(
      "Name one argument for and one against autonomous weapons, and the principle each uses.",
      "For: fewer soldiers at risk (beneficence, contested). Against: no human accountable "
      "for a lethal decision (accountability); calls for international regulation.",
      6);
}

}  // namespace

Chapter ethics_chapter(const Numbers& /*n*/) {
  return {"Ethics in robotics",
          {"• Define ethics in robotics and its impact areas.",
           "• Discuss dilemmas of human-robot interaction and autonomous weapons.",
           "• Apply the principles for ethical robotics to a scenario."},
          "Understanding the impact",
          {impact, ethical_dilemmas, principles_and_moving_forward, scenarios, paper_questions},
          "",
          {"□ I can name the five impact areas and the five principles.",
           "□ I can connect a torque or force number to a safety argument."}};
}

}  // namespace dynlab::workbook
