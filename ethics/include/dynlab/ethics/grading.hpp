// Grading a reflection: the checks a program can make honestly, and the rubric's criteria left to
// the instructor. Each check is one result (name, points, max, passed, message), ready to become
// one Gradescope test.
//
// Automatic checks (points and parameters from ethics/data/rubric.xml; src/checks.cpp has one
// function per check id, src/sentence_analysis.cpp the rules of the principles check):
//   answered         every question has an answer in sentences (points in proportion)
//   length Q<n>      each answer has at least min-words words in sentences (a sentence holds one
//                    of the <clause-words>; a list of nouns does not count)
//   principle <p>    each principle the scenario requires is named AND tied to the scenario: some
//                    sentence of an answer (1) names it (its word forms, e.g. "accountable"),
//                    (2) names a stakeholder or a term of the scenario's data, (3) has at least
//                    min-sentence-words words, (4) contains a verb (the vocabulary's
//                    <clause-words>: auxiliaries, modals and common verbs), (5) is not mostly keywords (principle names and
//                    scenario terms are at most max-keyword-share of its words, and it names at
//                    most two principles: a list of them is not an application), (6) is not copied
//                    from the scenario's own text, and (7) is not the same sentence as one that
//                    tied another principle with only the principle's name swapped, (8) says what
//                    follows for someone: it holds one of the vocabulary's <consequence-words>
//                    (because, if, could, must, risks, ...), so "Transparency is about the
//                    assembler and the arm" does not count, and (9) sits in an answer whose words
//                    of four letters or more are at most max-principle-share principle names
//                    (keyword stuffing spread over many sentences). This finds
//                    a principle applied to the facts in a sentence; whether the application is
//                    good is the rubric's "application" criterion, graded by the instructor.
//   safety <value>   the stated force along u, limiting joint, strongest force and verdict agree
//                    with lib's (forces within the relative tolerance)
// Manual: one result per rubric criterion, passed = unset, points 0 of the criterion's maximum.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/reflection.hpp"

namespace dynlab::ethics {

struct CheckResult {
  std::string name;      ///< "answered", "length Q2", "principle accountability", ...
  std::string category;  ///< answered, length, principles, safety, rubric
  double points = 0, max = 0;
  std::optional<bool> passed;  ///< unset: graded by the instructor
  std::string message;         ///< what was found, for the student
};

struct GradeReport {
  std::string scenario, title, student, file;
  int questions = 0, answered = 0;
  std::vector<CheckResult> checks;

  double automatic_points() const;
  double automatic_max() const;
  double manual_max() const;
  /// {"scenario", "student", "file", "automatic": {"points", "max"}, "manual_max", "checks": [...]}
  std::string json() const;
  /// A report for the terminal (ANSI colours when `color`).
  std::string text(bool color = false) const;
};

struct GradeOptions {
  bool reveal_reference = false;  ///< put lib's numbers into the safety messages (instructors)
};

GradeReport grade(const Catalogue& catalogue, const Scenario& scenario,
                  const Reflection& reflection, const GradeOptions& options = {});

/// How one principle appears in a reflection.
struct PrincipleEvidence {
  std::string principle;
  bool named = false;    ///< some answer names it
  bool tied = false;     ///< some sentence qualifies (rules 1–7 above)
  std::string sentence;  ///< the qualifying sentence, else the first naming one
  int question = 0;      ///< 1-based question of `sentence`; 0 if none
  std::string reason;    ///< when named but not tied: why the first naming sentence failed
};

/// The evidence for each principle id in `principles` (in that order).
std::vector<PrincipleEvidence> principle_evidence(const Catalogue& catalogue,
                                                  const Scenario& scenario,
                                                  const Reflection& reflection,
                                                  const std::vector<std::string>& principles);

}  // namespace dynlab::ethics
