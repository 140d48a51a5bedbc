#include "robot_handle.hpp"

#include "dynlab/model/diagnostics.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::python {

namespace {

bool is_urdf(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
}

}  // namespace

RobotHandle::RobotHandle(const std::string& name_or_path, const std::string& base,
                         const std::string& tip, bool strict) {
  if (!is_urdf(name_or_path) && !(base.empty() && tip.empty()))
    throw ModelError("base= and tip= choose a chain in a .urdf robot; " + name_or_path + " is not one");
  LoadedRobot loaded = load_robot(name_or_path, LoadOptions{strict, base, tip});
  for (const Diagnostic& d : loaded.warnings) warnings_.push_back(d.str());
  model_ = std::make_shared<const Model>(std::move(loaded.robot));
}

VecX RobotHandle::configuration(const std::string& config_name) const {
  if (const VecX* q = robot().configuration(config_name)) return *q;
  std::string known;
  for (const std::string& name : configuration_names()) known += (known.empty() ? "" : ", ") + name;
  throw ModelError(robot().name + " has no configuration named '" + config_name + "' (it has: " +
                   (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> RobotHandle::configuration_names() const {
  std::vector<std::string> names;
  for (const NamedConfiguration& c : robot().configurations) names.push_back(c.name);
  return names;
}

void RobotHandle::payload(double mass, const Vec3& com) {
  if (!(mass >= 0)) throw ModelError("payload: the mass must not be negative");
  model_ = std::make_shared<const Model>(with_payload(robot(), mass, com));
}

}  // namespace dynlab::python
