// What Lecture 14's ethics part names, and the scenarios ask: robot rights, responsibility and
// moral agency; a company's stated principles against its practice (quoting only the lecture);
// the "moving forward" themes. And the grader's stuffing rules hold on the scenarios that ask it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/grading.hpp"
#include "dynlab/ethics/reflection.hpp"
#include "dynlab/ethics/safety.hpp"
#include "dynlab/util/number_format.hpp"
#include "dynlab/ethics/text.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

/// The scenarios this test file is about.
const std::vector<std::string> lecture_scenarios = {"robot-rights", "stated-principles"};

/// True when `text` contains `word` as a whole word, case-insensitively.
bool names(const std::string& text, const std::string& word) {
  const std::regex re("(^|[^a-z-])" + word + "($|[^a-z-])", std::regex::icase);
  return std::regex_search(text, re);
}

bool lists(const std::vector<Reference>& refs, const std::string& id) {
  return std::any_of(refs.begin(), refs.end(), [&](const Reference& r) { return r.id == id; });
}

std::string all_questions(const Scenario& s) {
  std::string out;
  for (const std::string& q : s.questions) out += q + "\n";
  return out;
}

/// The lecture's Boston Dynamics text (tests/data), comment lines dropped, white space folded.
std::string lecture_company_text() {
  std::istringstream in(test::read(test::source("tests/data/lecture14-company-principles.txt")));
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + " ";
  return out;
}

/// The passages between straight double quotes in `text`.
std::vector<std::string> quoted(const std::string& text) {
  std::vector<std::string> out;
  const std::regex re("\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1].str());
  return out;
}

/// The quoted passages of the scenario that are neither the lecture's words nor the scenario's own
/// situation (a question may quote what the situation says). The situation quotes only the lecture.
std::vector<std::string> unsourced_quotes(const Scenario& s, const std::string& lecture) {
  std::vector<std::string> out;
  for (const std::string& q : quoted(s.situation))
    if (lecture.find(q) == std::string::npos) out.push_back(q);
  for (const std::string& q : quoted(all_questions(s)))
    if (lecture.find(q) == std::string::npos && s.situation.find(q) == std::string::npos)
      out.push_back(q);
  return out;
}

/// A reflection of `s` that repeats principle names and the scenario's terms in every answer.
Reflection stuffed(const Scenario& s) {
  std::string words;
  for (const Entry& p : catalogue().vocabulary.principles) words += p.forms.front() + " ";
  for (const std::string& t : s.all_terms()) words += t + " ";
  Reflection r = empty_reflection(s);
  for (std::string& a : r.answers) a = words + words + ".";
  return r;
}

}  // namespace

TEST_CASE("robot rights, responsibility and moral agency have a scenario", "[scenario][lecture]") {
  const Scenario& s = catalogue().scenario("robot-rights");
  CHECK(std::count(s.dilemmas.begin(), s.dilemmas.end(), "human-robot-interaction") == 1);
  const std::string q = all_questions(s);
  CHECK(names(q, "rights"));
  CHECK(names(q, "moral agency"));
  CHECK(names(q, "responsible"));
  // Each of the three is a question of its own, not one question naming all.
  int asked = 0;
  for (const std::string& one : s.questions)
    asked += names(one, "rights") + names(one, "moral agency") + names(one, "accountability");
  CHECK(asked >= 3);
}

TEST_CASE("stated principles are tested against practice, quoting only the lecture",
          "[scenario][lecture]") {
  const Catalogue& c = catalogue();
  const Scenario& s = c.scenario("stated-principles");
  // Every company principle the lecture quotes is under test.
  for (const Entry& p : c.vocabulary.company_principles)
    CHECK(lists(s.company_principles, p.id));
  const std::string lecture = lecture_company_text();
  REQUIRE(lecture.find("enrich people's lives") != std::string::npos);
  const auto in_situation = quoted(s.situation);
  CHECK(in_situation.size() >= 3);  // the principles themselves are quoted, not paraphrased
  const auto unsourced = unsourced_quotes(s, lecture);
  CHECK(unsourced.empty());
  for (const std::string& u : unsourced) INFO("not the lecture's words: " << u);
  // The lecture quotes no pledge on weapons: the scenario must not put one in its mouth.
  for (const std::string& q : in_situation) CHECK_FALSE(names(q, "weapon[a-z]*"));
  CHECK(names(all_questions(s), "weaponise"));
  // The check can fail: a paraphrase in quotes is caught.
  Scenario changed = s;
  changed.situation += " Its mission is to \"build robots that never hurt anyone\".";
  CHECK(unsourced_quotes(changed, lecture) ==
        std::vector<std::string>{"build robots that never hurt anyone"});
}

TEST_CASE("every moving-forward theme of the lecture is asked about", "[scenario][lecture]") {
  const Catalogue& c = catalogue();
  REQUIRE(c.vocabulary.themes.size() == 3);
  const auto asks = [](const Scenario& s, const Entry& theme) {
    for (const std::string& q : s.questions)
      for (const std::string& w : theme.forms)
        if (names(q, w)) return true;
    return false;
  };
  for (const Entry& theme : c.vocabulary.themes) {
    INFO(theme.id);
    REQUIRE_FALSE(theme.forms.empty());
    int asked = 0;
    for (const Scenario& s : c.scenarios)
      if (lists(s.themes, theme.id) && asks(s, theme)) ++asked;
    CHECK(asked >= 1);
  }
  // The scenarios written for the lecture ask about every theme they list.
  for (const std::string& id : lecture_scenarios) {
    const Scenario& s = c.scenario(id);
    REQUIRE_FALSE(s.themes.empty());
    for (const Reference& t : s.themes) {
      INFO(id << " " << t.id);
      CHECK(asks(s, *Vocabulary::find(c.vocabulary.themes, t.id)));
    }
  }
}

TEST_CASE("the stuffing rules hold on the lecture's new scenarios", "[grading][stuffing][lecture]") {
  for (const std::string& id : lecture_scenarios) {
    INFO(id);
    const Scenario& s = catalogue().scenario(id);
    const GradeReport r = grade(catalogue(), s, stuffed(s));
    CHECK(r.automatic_points() < 0.5 * r.automatic_max());
    for (const PrincipleEvidence& e :
         principle_evidence(catalogue(), s, stuffed(s), s.required_principles())) {
      INFO(e.principle << ": " << e.reason);
      CHECK_FALSE(e.tied);
    }
    // The questions copied back as answers tie nothing either.
    Reflection copied = empty_reflection(s);
    copied.answers = s.questions;
    for (const PrincipleEvidence& e :
         principle_evidence(catalogue(), s, copied, s.required_principles()))
      CHECK_FALSE(e.tied);
  }
}

TEST_CASE("the thresholds carry pressure limits, the transient factor and where it is banned",
          "[scenario][safety][lecture]") {
  const ForceThresholds& t = catalogue().thresholds;
  CHECK(t.transient_factor > 1);
  std::set<std::string> banned;
  for (const ForceThreshold& r : t.regions) {
    INFO(r.id);
    CHECK(r.pressure > 0);
    CHECK(r.status.find("verify") != std::string::npos);
    if (!r.transient_allowed) banned.insert(r.id);
  }
  CHECK(banned == std::set<std::string>{"skull-forehead", "face"});
  for (const std::string& text : {t.source, t.caveat}) {
    CHECK(text.find("ISO 10218-2:2025") != std::string::npos);
    CHECK(text.find("verify") != std::string::npos);
  }
  // A value without "verify" is refused, naming the file and line.
  const std::string file = test::read(test::source("data/force-thresholds.xml"));
  std::string unverified = file;
  unverified.replace(unverified.find("often quoted, verify"), 20, "often quoted");
  CHECK_THROWS_WITH(parse_force_thresholds(unverified, "t.xml"),
                    Catch::Contains("t.xml:") && Catch::Contains("verify"));
  std::string no_pressure = file;
  no_pressure.replace(no_pressure.find(" pressure=\"130\""), 15, "");
  CHECK_THROWS_WITH(parse_force_thresholds(no_pressure, "t.xml"), Catch::Contains("pressure"));
}

TEST_CASE("puma-retrofit: the edge's pressure governs, and head contact is designed out",
          "[scenario][safety][lecture]") {
  const Catalogue& c = catalogue();
  const SafetyExercise& e = *c.scenario("puma-retrofit").safety;
  REQUIRE(e.contact_area > 0);
  const SafetyReference r = solve_safety(c, e);
  CHECK(r.pressure_force == Approx(r.threshold.pressure * e.contact_area).epsilon(1e-12));
  CHECK(r.limit == Approx(std::min(r.threshold.force, r.pressure_force)).epsilon(1e-12));
  CHECK(r.limit < r.threshold.force);  // for this edge, pressure governs
  CHECK_FALSE(r.threshold.transient_allowed);
  CHECK(r.transient_limit == 0);
  CHECK_FALSE(r.safe);
  const std::string task = describe_safety(c, e);
  const auto n = [](double x) { return dynlab::format_number(x, dynlab::NumberStyle::shortest()); };
  CHECK(task.find(n(r.pressure_force) + " N") != std::string::npos);
  CHECK(task.find(n(r.threshold.pressure) + " N/cm²") != std::string::npos);
  CHECK(task.find("not allowed") != std::string::npos);
  CHECK(task.find("designed out") != std::string::npos);
  CHECK(e.note.find("designed out") != std::string::npos);
  // The handover's chest allows transient contact: its limit is the factor times the force.
  const SafetyReference h = solve_safety(c, *c.scenario("handover").safety);
  CHECK(h.pressure_force == 0);
  CHECK(h.limit == h.threshold.force);
  CHECK(h.transient_limit == Approx(c.thresholds.transient_factor * h.limit).epsilon(1e-12));
  const std::string handover_task = describe_safety(c, *c.scenario("handover").safety);
  CHECK(handover_task.find(n(c.thresholds.transient_factor) + " times") != std::string::npos);
  CHECK(handover_task.find("skull and forehead, face") != std::string::npos);
}
