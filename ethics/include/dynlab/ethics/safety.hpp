// The quantitative safety exercise: from the arm's joint torque limits and τ = J_pᵀF, the largest
// static force the tool can exert at the exercise's pose (along the direction towards the person,
// and in the strongest direction), compared with a body region's force threshold. The numbers
// come from lib (dynlab/dynamics/static_force_limits.hpp); nothing here re-derives them.
#pragma once

#include <string>
#include <vector>

#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab::ethics {

/// lib's answer to an exercise.
struct SafetyReference {
  VecX tau_max;            ///< N·m
  VecX lever;              ///< J_pᵀu (m)
  double force_along = 0;  ///< N; +inf when no joint limits it
  int limiting_joint = 0;  ///< 1-based; 0 when unlimited
  bool strongest_bounded = true;
  double strongest = 0;  ///< N; +inf when unbounded
  Vec3 strongest_direction = Vec3::Zero();
  ForceThreshold threshold;
  /// N: the force at which the contact reaches the region's pressure limit, p_max · A (0 when the
  /// exercise gives no contact area A).
  double pressure_force = 0;
  /// N: the limit that governs, the lower of the force threshold and pressure_force (if given).
  double limit = 0;
  /// N: the transient-contact limit, transient factor × limit; 0 when transient contact with the
  /// region is not allowed.
  double transient_limit = 0;
  /// The verdict of this (static, simplified) model: the strongest force stays at or below the
  /// governing limit.
  bool safe = false;
};

/// The compiled robot of an exercise.
Model exercise_model(const SafetyExercise& exercise);
/// Computes the reference numbers with lib.
SafetyReference solve_safety(const Catalogue& catalogue, const SafetyExercise& exercise);

/// The task in words (several lines, plain text): robot, pose, limits and their source, u, what
/// to compute and with what, the threshold and its caveat.
std::string describe_safety(const Catalogue& catalogue, const SafetyExercise& exercise);

/// The values a student states, as "key: value" lines of the reflection's safety section.
struct SafetyField {
  std::string id;    ///< force_along, limiting_joint, strongest, safe
  std::string key;   ///< as written in the file: "force along u [N]"
  std::string hint;  ///< shown by the interactive session
};
const std::vector<SafetyField>& safety_fields();
/// The field whose key matches `key` (case, spaces and a bracketed unit ignored), or nullptr.
const SafetyField* find_safety_field(const std::string& key);

/// A stated force: a number (an optional trailing "N" is fine) or unlimited/unbounded/inf/∞.
/// nullopt when the text is neither.
std::optional<double> parse_stated_force(const std::string& text);

}  // namespace dynlab::ethics
