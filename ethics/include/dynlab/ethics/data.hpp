// The module's reference data, read from XML under ethics/data/ (formats: ethics/README.md):
// the lecture's vocabulary, body-region force thresholds, joint torque limits, and the rubric.
// Every loader validates on load and throws DataError naming file:line:column.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "dynlab/ethics/errors.hpp"
#include "dynlab/types.hpp"

namespace dynlab::ethics {

/// One named entry of the vocabulary: an impact area, principle, dilemma, theme or company
/// principle.
struct Entry {
  std::string id, title, description;
  std::vector<std::string> forms;  ///< principles: the words that name it (lower case)
};

/// The names of Lecture 14 that scenarios may use.
struct Vocabulary {
  std::vector<Entry> areas, principles, dilemmas, themes, company_principles;
  std::string company_source;
  std::set<std::string> clause_words;  ///< words that make a sentence a clause (grading's rule 4)
  std::set<std::string> consequence_words;  ///< words that say what follows for someone (rule 8)
  std::set<std::string> function_words;     ///< words that join nouns into prose (length, answered)

  static const Entry* find(const std::vector<Entry>& entries, const std::string& id);
  const Entry& principle(const std::string& id) const;  ///< throws std::out_of_range
};
Vocabulary load_vocabulary(const std::string& path);
Vocabulary parse_vocabulary(const std::string& text, const std::string& origin);

/// A body region's quasi-static force threshold.
struct ForceThreshold {
  std::string id, title, status;
  double force = 0;     ///< N, quasi-static
  double pressure = 0;  ///< N/cm², quasi-static
  bool transient_allowed = true;  ///< false: no transient contact at all (skull, forehead, face)
};
struct ForceThresholds {
  std::string source, caveat, contact;
  double transient_factor = 1;  ///< transient limit = factor × quasi-static, where allowed
  std::vector<ForceThreshold> regions;
  const ForceThreshold* find(const std::string& id) const;
};
ForceThresholds load_force_thresholds(const std::string& path);
ForceThresholds parse_force_thresholds(const std::string& text, const std::string& origin);

/// Symmetric joint torque limits |τ_i| ≤ tau_max_i of one robot model, with their provenance.
struct TorqueLimitSet {
  std::string model, basis, source;
  VecX tau_max;
};
struct TorqueLimits {
  std::vector<TorqueLimitSet> robots;
  const TorqueLimitSet* find(const std::string& model) const;
};
TorqueLimits load_torque_limits(const std::string& path);
TorqueLimits parse_torque_limits(const std::string& text, const std::string& origin);

/// The rubric: automatic checks (points, parameters) and criteria graded by the instructor.
struct RubricLevel {
  int points = 0;
  std::string name, descriptor;
};
struct RubricCriterion {
  std::string id, title;
  std::vector<RubricLevel> levels;  ///< highest points first
  int max_points() const;
};
struct AutomaticCheck {
  std::string id;  ///< answered, length, principles, safety
  double points = 0;
  std::string description;
  std::map<std::string, double> parameters;  ///< e.g. min-words, tolerance
};
struct Rubric {
  std::string id, source;
  std::vector<AutomaticCheck> automatic;
  std::vector<RubricCriterion> criteria;

  const AutomaticCheck* check(const std::string& id) const;
  /// A check's parameter, or `fallback` when the check or parameter is absent.
  double parameter(const std::string& check_id, const std::string& key, double fallback) const;
  double automatic_max() const;
  int manual_max() const;
};
Rubric load_rubric(const std::string& path);
Rubric parse_rubric(const std::string& text, const std::string& origin);

}  // namespace dynlab::ethics
