// The automatic checks of a reflection, one function each, in a table keyed by the rubric's check
// ids (ethics/data/rubric.xml): grade() runs the rubric's checks in its order through this table.
#include "checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/util/number_format.hpp"
#include "sentence_analysis.hpp"

namespace dynlab::ethics {

namespace {

std::string excerpt(const std::string& s, std::size_t max = 90) {
  if (s.size() <= max) return s;
  std::size_t cut = max;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut) + "…";
}


std::optional<int> stated_joint(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) continue;
    int n = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && n < 1000)
      n = n * 10 + (text[i++] - '0');
    return n;
  }
  const std::string t = lower(trim(text));
  if (t == "none" || t == "no joint" || t == "-") return 0;
  return std::nullopt;
}

std::optional<bool> stated_verdict(const std::string& text) {
  const std::string t = lower(trim(text));
  for (const char* yes : {"yes", "y", "true", "safe"})
    if (t == yes) return true;
  for (const char* no : {"no", "n", "false", "unsafe", "not safe"})
    if (t == no) return false;
  if (t.rfind("yes", 0) == 0) return true;
  if (t.rfind("no", 0) == 0) return false;
  return std::nullopt;
}

std::string force_text(double f) {
  return std::isinf(f) ? std::string("unlimited") : format_number(f, NumberStyle::decimals(1)) + " N";
}


/// The words of an answer that are in sentences: a run of words without a verb (a list of nouns)
/// is not prose, and neither answers a question nor counts towards its length.
int prose_words(const std::string& answer, const Catalogue& catalogue) {
  const double share = catalogue.rubric.parameter("length", "min-function-share", 0.2);
  int count = 0;
  for (const std::string& s : sentences(answer)) {
    const std::vector<std::string> w = words(s);
    if (analysis::reads_as_prose(w, catalogue.vocabulary, share)) count += static_cast<int>(w.size());
  }
  return count;
}

std::string answer_of(const Reflection& reflection, std::size_t i) {
  return i < reflection.answers.size() ? reflection.answers[i] : std::string();
}

}  // namespace

std::vector<std::size_t> unanswered_questions(const Catalogue& catalogue, const Scenario& scenario,
                                              const Reflection& reflection) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < scenario.questions.size(); ++i)
    if (!reflection.answered(i) || prose_words(answer_of(reflection, i), catalogue) == 0) out.push_back(i);
  return out;
}

namespace {

/// answered: every question has an answer in sentences (points in proportion).
std::vector<CheckResult> check_answered(const CheckInput& in, const AutomaticCheck* check) {
  const Scenario& scenario = in.scenario;
  const Reflection& reflection = in.reflection;
  std::vector<CheckResult> out;
  const int questions = static_cast<int>(scenario.questions.size());
  std::vector<std::string> missing;
  for (const std::size_t i : unanswered_questions(in.catalogue, scenario, reflection))
    missing.push_back(fmt::format("Q{}", i + 1));
  const int answered = questions - static_cast<int>(missing.size());
  const auto n = static_cast<double>(scenario.questions.size());
  CheckResult r{"answered",    "answered", check->points * answered / n,
                check->points, {},         ""};
  r.passed = answered == questions;
  r.message = missing.empty() ? fmt::format("all {} questions answered", questions)
                              : fmt::format("{} of {} answered; no answer to {}", answered,
                                            questions, fmt::join(missing, ", ")) +
                                  " (a list of words is not an answer)";
  out.push_back(r);
  return out;
}

/// length Q<n>: each answer has at least min-words words.
std::vector<CheckResult> check_length(const CheckInput& in, const AutomaticCheck* check) {
  const Scenario& scenario = in.scenario;
  const Reflection& reflection = in.reflection;
  const Rubric& rubric = in.catalogue.rubric;
  std::vector<CheckResult> out;
  const auto n = static_cast<double>(scenario.questions.size());
  const int min_words = static_cast<int>(rubric.parameter("length", "min-words", 60));
  for (std::size_t i = 0; i < scenario.questions.size(); ++i) {
    const std::string answer = answer_of(reflection, i);
    const int count = prose_words(answer, in.catalogue);
    CheckResult r{fmt::format("length Q{}", i + 1), "length", 0, check->points / n, {}, ""};
    r.passed = count >= min_words;
    r.points = *r.passed ? r.max : 0;
    const int listed = word_count(answer) - count;
    r.message = fmt::format("{} words in sentences; at least {} expected", count, min_words) +
                (listed > 0 ? fmt::format(" ({} words in lists, not sentences, do not count)", listed) : "");
    out.push_back(r);
  }
  return out;
}

/// principle <p>: each required principle named and tied to the scenario (rules 1–7).
std::vector<CheckResult> check_principles(const CheckInput& in, const AutomaticCheck* check) {
  const Catalogue& catalogue = in.catalogue;
  const Scenario& scenario = in.scenario;
  const Reflection& reflection = in.reflection;
  std::vector<CheckResult> out;
  const auto required = scenario.required_principles();
  const auto evidence = principle_evidence(catalogue, scenario, reflection, required);
  for (const PrincipleEvidence& e : evidence) {
    CheckResult r{"principle " + e.principle,
                  "principles",
                  0,
                  check->points / static_cast<double>(required.size()),
                  {},
                  ""};
    r.passed = e.tied;
    r.points = e.tied ? r.max : 0;
    if (e.tied)
      r.message = fmt::format("named and tied to the scenario in Q{}: \"{}\"", e.question,
                              excerpt(e.sentence));
    else if (e.named)
      r.message = fmt::format(
          "named, but not in a sentence tied to the scenario: the first, "
          "in Q{} (\"{}\"), does not count: {}",
          e.question, excerpt(e.sentence, 60), e.reason);
    else
      r.message = fmt::format("not named: the scenario asks you to apply {}",
                              catalogue.vocabulary.principle(e.principle).title);
    out.push_back(r);
  }
  return out;
}

/// safety <value>: the stated values agree with lib's.
std::vector<CheckResult> check_safety(const CheckInput& in, const AutomaticCheck* check) {
  const Catalogue& catalogue = in.catalogue;
  const Scenario& scenario = in.scenario;
  const Reflection& reflection = in.reflection;
  const Rubric& rubric = catalogue.rubric;
  std::vector<CheckResult> out;
  if (!scenario.safety) return out;
  const SafetyReference ref = solve_safety(catalogue, *scenario.safety);
  const double tol = rubric.parameter("safety", "tolerance", 0.02);
  const double each = check->points / static_cast<double>(safety_fields().size());
  for (const SafetyField& field : safety_fields()) {
    CheckResult r{"safety " + field.key, "safety", 0, each, false, ""};
    const auto v = reflection.safety.find(field.id);
    const std::string stated = v == reflection.safety.end() ? "" : trim(v->second);
    std::string reference;
    if (field.id == "force_along") reference = force_text(ref.force_along);
    if (field.id == "strongest") reference = force_text(ref.strongest);
    if (field.id == "limiting_joint")
      reference = ref.limiting_joint > 0 ? fmt::format("joint {}", ref.limiting_joint) : "none";
    if (field.id == "safe") reference = ref.safe ? "yes" : "no";
    if (stated.empty()) {
      r.message = "no value stated";
    } else if (field.id == "force_along" || field.id == "strongest") {
      const double expected = field.id == "force_along" ? ref.force_along : ref.strongest;
      const auto f = parse_stated_force(stated);
      if (!f) {
        r.message = fmt::format("'{}' is not a force in newtons (or \"unlimited\")", stated);
      } else if (std::isinf(expected) || std::isinf(*f)) {
        r.passed = std::isinf(expected) && std::isinf(*f);
        r.message = *r.passed ? "right: no joint limits it"
                              : (std::isinf(*f) ? "wrong: some joint does limit this force"
                                                : "wrong: check whether any joint feels it");
      } else {
        r.passed = std::abs(*f - expected) <= std::max(tol * std::abs(expected), 0.05);
        r.message = *r.passed ? fmt::format("{} agrees with dynlab's value (within {} %)",
                                            stated, format_number(100 * tol, NumberStyle::shortest()))
                              : fmt::format(
                                    "{} differs from dynlab's value by more than {} %: check "
                                    "J_pᵀu, the torque limits and which joint saturates first",
                                    stated, format_number(100 * tol, NumberStyle::shortest()));
      }
    } else if (field.id == "limiting_joint") {
      const auto j = stated_joint(stated);
      if (!j) {
        r.message = fmt::format("'{}' is not a joint number", stated);
      } else {
        r.passed = *j == ref.limiting_joint;
        r.message = *r.passed ? "right" : "wrong: compare τmax,i / |(J_pᵀu)_i| over the joints";
      }
    } else {  // safe
      const auto verdict = stated_verdict(stated);
      if (!verdict) {
        r.message = fmt::format("'{}': answer yes or no", stated);
      } else {
        r.passed = *verdict == ref.safe;
        r.message = *r.passed ? "agrees with the threshold comparison"
                              : fmt::format(
                                    "disagrees with comparing the forces with the {} "
                                    "threshold ({} N)",
                                    lower(ref.threshold.title),
                                    format_number(ref.threshold.force, NumberStyle::shortest()));
      }
    }
    if (in.options.reveal_reference && !reference.empty())
      r.message += fmt::format(" [reference: {}]", reference);
    r.points = r.passed.value_or(false) ? r.max : 0;
    out.push_back(r);
  }
  return out;
}

}  // namespace

const std::map<std::string, CheckFunction>& automatic_checks() {
  static const std::map<std::string, CheckFunction> table = {{"answered", check_answered},
                                                              {"length", check_length},
                                                              {"principles", check_principles},
                                                              {"safety", check_safety}};
  return table;
}

std::string format_points(double x) {
  // To the hundredth, as typed: "4", "2.5", "1.33" (never "4.00" or "-0").
  return format_number(std::round(x * 100) / 100, NumberStyle::shortest());
}

}  // namespace dynlab::ethics
