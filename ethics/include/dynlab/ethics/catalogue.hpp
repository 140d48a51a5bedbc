// Everything the reflection module reads, loaded and cross-checked together: the vocabulary,
// thresholds, torque limits, rubric (ethics/data/) and the scenarios (ethics/scenarios/).
#pragma once

#include <string>
#include <vector>

#include "dynlab/ethics/data.hpp"
#include "dynlab/ethics/scenario.hpp"

namespace dynlab::ethics {

struct Catalogue {
  std::string root;  ///< the ethics folder it came from
  Vocabulary vocabulary;
  ForceThresholds thresholds;
  TorqueLimits torque_limits;
  Rubric rubric;
  std::vector<Scenario> scenarios;  ///< sorted by id

  const Scenario* find(const std::string& id) const;
  /// The scenario, or std::invalid_argument "unknown scenario 'x' (known: a, b, ...)".
  const Scenario& scenario(const std::string& id) const;
};

/// The lecture's "moving forward" themes and company principles a scenario refers to, as one line
/// ("Moving forward: Continuous evaluation. Company principles: ..."), or "" when it has none.
std::string related_line(const Catalogue& catalogue, const Scenario& scenario);

/// $DYNLAB_ETHICS_DIR if set, else <prefix>/share/dynlab/ethics beside an installed executable,
/// else the ethics folder of the source tree this was built from.
std::string default_data_dir();

/// Loads <root>/data/*.xml and <root>/scenarios/*.xml and checks that every safety exercise names
/// a known body region and a robot with torque limits of the right size (DataError otherwise,
/// naming the exercise's file:line:column).
Catalogue load_catalogue(const std::string& root = default_data_dir());

}  // namespace dynlab::ethics
