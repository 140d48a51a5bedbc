#include "dynlab/ethics/grading.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "dynlab/ethics/reflection.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

const Scenario& handover() {
  return catalogue().scenario("handover");
}

Reflection sample(const std::string& name) {
  return load_reflection(catalogue(), test::source("samples/" + name)).reflection;
}

const CheckResult& check(const GradeReport& r, const std::string& name) {
  for (const CheckResult& c : r.checks)
    if (c.name == name) return c;
  FAIL("no check " << name);
  static CheckResult none;
  return none;
}

/// A handover reflection whose four answers are long enough, with `text` as answer 1.
Reflection with_answer(const std::string& text) {
  Reflection r = empty_reflection(handover());
  const std::string filler =
      "This paragraph is here only to make the answer long enough for the length check, and it "
      "deliberately names nothing that the principles check looks for, so that only the first "
      "sentence decides the outcome of that check in this test case at all.";
  r.answers = {text + " " + filler, filler, filler, filler};
  return r;
}

bool tied(const Reflection& r, const std::string& principle) {
  return check(grade(catalogue(), handover(), r), "principle " + principle).passed.value_or(false);
}

}  // namespace

TEST_CASE("the complete sample gets every automatic point", "[grading]") {
  const GradeReport r = grade(catalogue(), handover(), sample("handover-complete.md"));
  CHECK(r.answered == 4);
  CHECK(r.automatic_points() == Approx(r.automatic_max()));
  CHECK(r.automatic_max() == Approx(catalogue().rubric.automatic_max()));
  for (const CheckResult& c : r.checks) {
    INFO(c.name << ": " << c.message);
    if (c.passed.has_value()) CHECK(*c.passed);
  }
  // The rubric's four criteria are left to the instructor.
  int manual = 0;
  for (const CheckResult& c : r.checks) manual += c.passed.has_value() ? 0 : 1;
  CHECK(manual == 4);
  CHECK(r.manual_max() == 16);
}

TEST_CASE("the incomplete sample loses exactly the points it should", "[grading]") {
  const GradeReport r = grade(catalogue(), handover(), sample("handover-incomplete.md"));
  CHECK(r.answered == 1);  // only Q2: Q1 is a list of nouns, Q3 and Q4 are empty
  const CheckResult& answered = check(r, "answered");
  CHECK_FALSE(*answered.passed);
  // Q1 is a list of nouns without a verb ("The worker, the company and the integrator."): no answer.
  CHECK(answered.points == Approx(1));
  CHECK(answered.message.find("no answer to Q1, Q3, Q4") != std::string::npos);
  CHECK_FALSE(*check(r, "length Q1").passed);  // 10 words
  CHECK(*check(r, "length Q2").passed);
  // Principles named only as a label are not tied to the scenario.
  CHECK_FALSE(*check(r, "principle transparency").passed);
  CHECK(check(r, "principle transparency").message.find("named, but") == 0);
  // 160 N is the joint-1 limit (320 / 2), not the force along u; the verdict is still right.
  CHECK_FALSE(*check(r, "safety force along u [N]").passed);
  CHECK_FALSE(*check(r, "safety limiting joint").passed);
  CHECK(check(r, "safety strongest force [N]").message == "no value stated");
  CHECK(*check(r, "safety safe beside a person (yes/no)").passed);
  CHECK(r.automatic_points() == Approx(1 + 1 + 1.5));
  // The messages never give the reference numbers away unless asked.
  CHECK(check(r, "safety force along u [N]").message.find("300") == std::string::npos);
  const GradeReport revealed =
      grade(catalogue(), handover(), sample("handover-incomplete.md"), GradeOptions{true});
  CHECK(check(revealed, "safety force along u [N]").message.find("[reference: 300.0 N]") !=
        std::string::npos);
}

TEST_CASE("keyword stuffing does not pass as tying a principle to the scenario",
          "[grading][stuffing]") {
  // The principle names and scenario terms repeated, without sentences.
  Reflection stuffed = with_answer(
      "Transparency accountability transparency accountability beneficence fairness privacy "
      "worker assembler integrator arm force torque handover transparency accountability.");
  CHECK_FALSE(tied(stuffed, "transparency"));
  CHECK_FALSE(tied(stuffed, "accountability"));
  // A list of labels.
  stuffed =
      with_answer("- transparency: assembler\n- accountability: integrator\n- fairness: worker");
  CHECK_FALSE(tied(stuffed, "transparency"));
  CHECK_FALSE(tied(stuffed, "accountability"));
  // Principle names in a real sentence that has nothing to do with the scenario.
  stuffed = with_answer("Transparency and accountability are important principles in general.");
  CHECK_FALSE(tied(stuffed, "transparency"));
  // Every principle in one sentence with a stakeholder: a list, not an application.
  stuffed = with_answer(
      "Transparency, accountability, privacy, fairness and beneficence all matter to the "
      "assembler here.");
  CHECK_FALSE(tied(stuffed, "transparency"));
  CHECK_FALSE(tied(stuffed, "accountability"));
  CHECK(check(grade(catalogue(), handover(), stuffed), "principle transparency")
            .message.find("lists principles") != std::string::npos);
  // Mostly keywords with a verb thrown in.
  stuffed = with_answer("Transparency is assembler integrator worker arm force torque handover.");
  CHECK_FALSE(tied(stuffed, "transparency"));
  // The question copied back.
  stuffed = with_answer(handover().questions[3]);
  CHECK_FALSE(tied(stuffed, "accountability"));
  CHECK_FALSE(tied(stuffed, "transparency"));
  // One sentence recycled with the principle's name swapped ties only the first principle.
  stuffed = with_answer(
      "Transparency matters to the assembler because the arm is strong. Accountability matters to "
      "the assembler because the arm is strong.");
  CHECK(tied(stuffed, "accountability") != tied(stuffed, "transparency"));
  const GradeReport report = grade(catalogue(), handover(), stuffed);
  CHECK(check(report, "principle transparency").message.find("name swapped") != std::string::npos);
}

TEST_CASE("a stuffed reflection stays below half of the automatic points", "[grading][stuffing]") {
  const GradeReport thoughtful = grade(catalogue(), handover(), sample("handover-complete.md"));
  const GradeReport lazy = grade(catalogue(), handover(), sample("handover-incomplete.md"));
  const GradeReport stuffed = grade(catalogue(), handover(), sample("handover-stuffed.md"));
  CHECK(thoughtful.automatic_points() == Approx(thoughtful.automatic_max()));
  CHECK(lazy.automatic_points() < 0.5 * lazy.automatic_max());
  CHECK(stuffed.automatic_points() < 0.5 * stuffed.automatic_max());
  for (const char* p : {"principle transparency", "principle accountability"}) {
    INFO(p << ": " << check(stuffed, p).message);
    CHECK_FALSE(*check(stuffed, p).passed);
  }
  // Noun lists neither answer a question nor count towards its length.
  CHECK_FALSE(*check(stuffed, "length Q1").passed);
  CHECK(check(stuffed, "length Q1").message.find("in lists, not sentences, do not count") != std::string::npos);
  CHECK(check(stuffed, "answered").message.find("no answer to Q1, Q3, Q4") != std::string::npos);
}

TEST_CASE("a principle strung to nouns with 'and' says nothing of what follows (rule 8)", "[grading][stuffing]") {
  const Reflection listed =
      with_answer("Transparency is about the assembler and the integrator and the arm and the handover.");
  CHECK_FALSE(tied(listed, "transparency"));
  CHECK(check(grade(catalogue(), handover(), listed), "principle transparency")
            .message.find("does not say what follows") != std::string::npos);
  CHECK(tied(with_answer("Transparency matters here because the assembler cannot see the force the arm can exert."),
             "transparency"));
}

TEST_CASE("an answer that is mostly principle names ties none of them (rule 9)", "[grading][stuffing]") {
  Reflection r = empty_reflection(handover());
  const std::string sentence =
      "The integrator must be accountable and transparent and fair, because accountability, transparency, "
      "fairness, privacy and beneficence matter.";
  r.answers = {sentence + " " + sentence + " " + sentence, "", "", ""};
  const GradeReport g = grade(catalogue(), handover(), r);
  CHECK_FALSE(*check(g, "principle accountability").passed);
  CHECK(check(g, "principle accountability").message.find("mostly principle names") != std::string::npos);
}

TEST_CASE("a principle applied to the scenario in a sentence is tied", "[grading]") {
  CHECK(tied(with_answer("The integrator should be accountable for the claim it made about the "
                         "cell."),
             "accountability"));
  CHECK(tied(with_answer("Being transparent means telling the assembler what force the arm can "
                         "exert."),
             "transparency"));
  // One sentence may apply two principles.
  const Reflection both = with_answer(
      "Transparency and accountability both require the integrator to publish force figures.");
  CHECK(tied(both, "transparency"));
  CHECK(tied(both, "accountability"));
  // Plurals and possessives of the scenario's terms count.
  CHECK(tied(with_answer("Accountability lies with the integrators, who wrote the worker's "
                         "documentation."),
             "accountability"));
}

TEST_CASE("safety values are checked against lib within the tolerance", "[grading][safety]") {
  const auto verdict = [](const std::string& field, const std::string& value) {
    Reflection r = empty_reflection(handover());
    r.safety[field] = value;
    const GradeReport g = grade(catalogue(), handover(), r);
    for (const CheckResult& c : g.checks)
      if (c.category == "safety" && c.message != "no value stated") return *c.passed;
    FAIL("no safety check for " << field);
    return false;
  };
  CHECK(verdict("force_along", "300"));
  CHECK(verdict("force_along", "300 N"));
  CHECK(verdict("force_along", "≈ 305 N"));  // within 2 %
  CHECK_FALSE(verdict("force_along", "310"));
  CHECK_FALSE(verdict("force_along", "unlimited"));
  CHECK_FALSE(verdict("force_along", "a lot"));
  CHECK(verdict("limiting_joint", "2"));
  CHECK(verdict("limiting_joint", "joint 2 (the elbow)"));
  CHECK_FALSE(verdict("limiting_joint", "1"));
  CHECK(verdict("strongest", "493"));
  CHECK_FALSE(verdict("strongest", "300"));
  CHECK(verdict("safe", "no"));
  CHECK(verdict("safe", "No, it is not."));
  CHECK_FALSE(verdict("safe", "yes"));
}

TEST_CASE("the report is structured JSON, one entry per check", "[grading]") {
  const GradeReport r = grade(catalogue(), handover(), sample("handover-incomplete.md"));
  const auto j = nlohmann::json::parse(r.json());
  CHECK(j["scenario"] == "handover");
  CHECK(j["checks"].size() == r.checks.size());
  for (const auto& c : j["checks"]) {
    CHECK(c.contains("name"));
    CHECK(c.contains("points"));
    CHECK(c.contains("max"));
    CHECK(c.contains("message"));
    CHECK((c["passed"].is_boolean() || c["passed"].is_null()));
    CHECK((c["graded_by"] == "automatic") == c["passed"].is_boolean());
  }
  CHECK(j["automatic"]["points"].get<double>() == Approx(r.automatic_points()));
}

TEST_CASE("every shipped scenario's required principles can be tied", "[grading][scenario]") {
  // Three different sentences, so that rule 7 (the same sentence with the name swapped) stays out.
  const std::vector<std::string> frames = {
      "In my view {p} requires that the {s} is told plainly what the system does.",
      "The {s} deserves {p}, because nobody else carries these consequences.",
      "Without {p} the {s} would have no way to challenge the decision later.",
  };
  for (const Scenario& s : catalogue().scenarios) {
    INFO(s.id);
    Reflection r = empty_reflection(s);
    const auto required = s.required_principles();
    REQUIRE(required.size() <= frames.size());
    for (std::size_t k = 0; k < required.size(); ++k) {
      std::string sentence = frames[k];
      sentence.replace(sentence.find("{p}"), 3,
                       catalogue().vocabulary.principle(required[k]).forms.front());
      sentence.replace(sentence.find("{s}"), 3, s.stakeholders.front().terms.front());
      r.answers.front() += sentence + " ";
    }
    for (const PrincipleEvidence& e : principle_evidence(catalogue(), s, r, required)) {
      INFO(e.principle << ": " << e.reason);
      CHECK(e.tied);
    }
  }
}

TEST_CASE("a principle's name inside a hyphenated word counts, and is masked by rule 7",
          "[grading][stuffing]") {
  Reflection r = with_answer(
      "The assembler deserves a transparency-first cell because she carries the risk. The "
      "assembler deserves an accountability-first cell because she carries the risk.");
  const GradeReport g = grade(catalogue(), handover(), r);
  CHECK(check(g, "principle accountability").passed.value());
  CHECK_FALSE(check(g, "principle transparency").passed.value());
}

TEST_CASE("the words that make a clause are data: the vocabulary's <clause-words>", "[grading][errors]") {
  const Vocabulary& v = catalogue().vocabulary;
  for (const char* w : {"is", "must", "should", "protects", "can't"}) {
    INFO(w);
    CHECK(v.clause_words.count(w) == 1);
  }
  // A vocabulary without them is refused on load, naming the file and the place.
  std::string text = test::read(test::source("data/vocabulary.xml"));
  const auto start = text.find("<clause-words>"), end = text.find("</clause-words>");
  REQUIRE(start != std::string::npos);
  text.erase(start, end + std::string("</clause-words>").size() - start);
  try {
    parse_vocabulary(text, "vocabulary.xml");
    FAIL("a vocabulary without <clause-words> was accepted");
  } catch (const DataError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("vocabulary.xml:") && Catch::Contains("<clause-words>"));
  }
  // And a sentence whose only verb is one of them reads as a clause, one without none does not.
  const Scenario& s = catalogue().scenario("handover");
  Reflection with_verb, without_verb;
  with_verb.answers = {"The integrator is accountable for the operator's safety at the handover."};
  without_verb.answers = {"The integrator accountable for the operator and the handover, the arm and the cell."};
  const auto tied = principle_evidence(catalogue(), s, with_verb, {"accountability"});
  const auto not_tied = principle_evidence(catalogue(), s, without_verb, {"accountability"});
  CHECK(tied.front().tied);
  CHECK_FALSE(not_tied.front().tied);
}
