#include "dynlab/ethics/catalogue.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "dynlab/model/robot_file.hpp"

#ifndef DYNLAB_ETHICS_DEFAULT_DIR
#define DYNLAB_ETHICS_DEFAULT_DIR "ethics"
#endif

namespace dynlab::ethics {

const Scenario* Catalogue::find(const std::string& id) const {
  for (const Scenario& s : scenarios)
    if (s.id == id) return &s;
  return nullptr;
}

const Scenario& Catalogue::scenario(const std::string& id) const {
  if (const Scenario* s = find(id)) return *s;
  std::string known;
  for (const Scenario& s : scenarios) known += (known.empty() ? "" : ", ") + s.id;
  throw std::invalid_argument(fmt::format("unknown scenario '{}' (known: {})", id, known));
}

std::string related_line(const Catalogue& catalogue, const Scenario& scenario) {
  std::string themes, company;
  for (const Reference& r : scenario.themes)
    themes +=
        (themes.empty() ? "" : ", ") + Vocabulary::find(catalogue.vocabulary.themes, r.id)->title;
  for (const Reference& r : scenario.company_principles)
    company += (company.empty() ? "" : "; ") +
               Vocabulary::find(catalogue.vocabulary.company_principles, r.id)->title;
  std::string line;
  if (!themes.empty()) line += "Moving forward: " + themes + ".";
  if (!company.empty())
    line += std::string(line.empty() ? "" : " ") + "Company principles (" +
            catalogue.vocabulary.company_source + "): " + company + ".";
  return line;
}

// $DYNLAB_ETHICS_DIR, then an installed copy (<prefix>/bin/ethics-reflection beside
// <prefix>/share/dynlab/ethics), then the source folder this was built from.
std::string default_data_dir() {
  const char* env = std::getenv("DYNLAB_ETHICS_DIR");
  if (env && *env) return env;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "dynlab" / "ethics";
    if (fs::is_regular_file(installed / "data" / "vocabulary.xml", ec)) return installed.string();
  }
  return DYNLAB_ETHICS_DEFAULT_DIR;
}

Catalogue load_catalogue(const std::string& root) {
  Catalogue c;
  c.root = root;
  c.vocabulary = load_vocabulary(root + "/data/vocabulary.xml");
  c.thresholds = load_force_thresholds(root + "/data/force-thresholds.xml");
  c.torque_limits = load_torque_limits(root + "/data/torque-limits.xml");
  c.rubric = load_rubric(root + "/data/rubric.xml");
  c.scenarios = load_scenarios(root + "/scenarios", c.vocabulary);
  for (const Scenario& s : c.scenarios) {
    if (!s.safety) continue;
    const SafetyExercise& e = *s.safety;
    const auto fail = [&](const std::string& message) {
      throw DataError(e.where.str() + ": error: " + message);
    };
    if (!c.thresholds.find(e.region)) {
      std::string known;
      for (const auto& r : c.thresholds.regions) known += (known.empty() ? "" : ", ") + r.id;
      fail(
          fmt::format("region=\"{}\" is not in force-thresholds.xml (known: {})", e.region, known));
    }
    const TorqueLimitSet* limits = c.torque_limits.find(e.robot);
    if (!limits)
      fail(fmt::format("robot=\"{}\" has no torque limits in torque-limits.xml", e.robot));
    if (limits->tau_max.size() != e.q.size())
      fail(fmt::format("torque-limits.xml has {} joints for {}; the pose has {}",
                       limits->tau_max.size(), e.robot, e.q.size()));
  }
  return c;
}

}  // namespace dynlab::ethics
