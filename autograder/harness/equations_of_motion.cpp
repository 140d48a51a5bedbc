// Adapters of the equations-of-motion assignment: the student's functions get lib's rigid-body
// rne (the student's object file may not call lib's dynamics itself; the grader checks).
#include "equations_of_motion.hpp"
#include "harness.hpp"
#include "rigid_rne.hpp"

namespace dynlab::harness {

const std::map<std::string, Adapter>& adapters() {
  static const std::map<std::string, Adapter> table = {
      {"inertia_matrix",
       [](const json& in) {
         return json{{"M", to_json(exercise::inertia_matrix(rigid_rne_of(robot_model(in)), vec(in["q"])))}};
       }},
      {"gravity_torque",
       [](const json& in) {
         return json{{"G", to_json(exercise::gravity_torque(rigid_rne_of(robot_model(in)), vec(in["q"]), vec3(in["gravity"])))}};
       }},
      {"velocity_torque",
       [](const json& in) {
         return json{{"Cqd", to_json(exercise::velocity_torque(rigid_rne_of(robot_model(in)), vec(in["q"]), vec(in["qd"])))}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
