// A robot as the Python module holds it: the description (payload() changes it, as the toolbox's
// p560.payload does), its compiled model, and the warnings of the load.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynlab/model/model.hpp"
#include "dynlab/model/robot.hpp"

namespace dynlab::python {

class RobotHandle {
 public:
  /// A shipped model's name, a dynlab robot XML or a URDF (cut to base..tip). Throws ModelError.
  RobotHandle(const std::string& name_or_path, const std::string& base, const std::string& tip,
              bool strict);

  const Model& model() const { return *model_; }
  const Robot& robot() const { return model_->robot(); }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The named configuration ("qn"); ModelError naming the ones the robot has.
  VecX configuration(const std::string& config_name) const;
  std::vector<std::string> configuration_names() const;

  /// The toolbox's payload(m, [x y z]): replaces the last link's mass and COM.
  void payload(double mass, const Vec3& com);

 private:
  std::shared_ptr<const Model> model_;
  std::vector<std::string> warnings_;
};

}  // namespace dynlab::python
