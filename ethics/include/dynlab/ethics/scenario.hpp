// Scenarios: one XML file each under ethics/scenarios/ (format: ethics/README.md). A scenario is a
// short situation, its stakeholders, the lecture's impact areas, principles and dilemmas it
// touches, 2–4 open questions, and optionally a quantitative safety exercise.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/ethics/data.hpp"
#include "dynlab/model/robot.hpp"
#include "dynlab/types.hpp"

namespace dynlab::ethics {

/// A reference from a scenario to a vocabulary entry, with the scenario's own note on it.
struct Reference {
  std::string id;
  std::string note;       ///< why it matters here (may be empty)
  bool required = false;  ///< principles: the grader checks that the reflection applies it
};

struct Stakeholder {
  std::string id, name, description;
  std::vector<std::string> terms;  ///< words that name this stakeholder in an answer
};

/// The safety exercise: the largest static force the tool can exert at a pose (τ = J_pᵀF within
/// the joints' torque limits), compared with a body region's threshold.
struct SafetyExercise {
  std::string robot;               ///< a shipped model (lib/models)
  VecX q;                          ///< the pose
  std::string q_text;              ///< as written ("pi/3 -pi/2")
  Vec3 direction = Vec3::UnitX();  ///< unit, world frame: towards the person
  std::string direction_name;      ///< in words
  MatX plane;                     ///< 3 x 2 world axes of the strongest-direction search; empty: 3D
  std::string plane_text;         ///< "x z", or empty
  std::string region;             ///< a region of force-thresholds.xml
  double contact_area = 0;        ///< cm² of the part that touches the person; 0: not given
  std::string contact_name;       ///< what touches, e.g. "the bracket's edge"
  std::array<int, 2> view{0, 2};  ///< world axes of the figure (x = 0, y = 1, z = 2)
  std::string note;
  SourceLocation where;  ///< the <safety-exercise> element
};

struct Scenario {
  std::string id, title, summary, situation;
  std::vector<std::string> dilemmas;
  std::vector<Reference> impacts, principles, themes, company_principles;
  std::vector<Stakeholder> stakeholders;
  std::vector<std::string> terms;  ///< scenario-specific words (besides the stakeholders')
  std::optional<SafetyExercise> safety;
  std::vector<std::string> questions;  ///< 2–4
  std::string file;

  /// The ids of the principles marked required, in order.
  std::vector<std::string> required_principles() const;
  /// The scenario's terms and every stakeholder's, in that order, without repeats.
  std::vector<std::string> all_terms() const;
};

/// Reads a scenario and validates it against the vocabulary: unknown area, principle, dilemma or
/// theme names, missing elements, fewer than 2 or more than 4 questions, a pose of the wrong size
/// for its robot, or a zero direction are DataErrors naming file:line:column.
Scenario parse_scenario(const std::string& text, const std::string& origin,
                        const Vocabulary& vocabulary);
Scenario load_scenario(const std::string& path, const Vocabulary& vocabulary);

/// Every *.xml under `dir`, sorted by id; a repeated id is an error.
std::vector<Scenario> load_scenarios(const std::string& dir, const Vocabulary& vocabulary);

}  // namespace dynlab::ethics
