// Adapters of the statics assignment.
#include "harness.hpp"
#include "statics.hpp"

namespace dynlab::harness {

const std::map<std::string, Adapter>& adapters() {
  static const std::map<std::string, Adapter> table = {
      {"joint_torques",
       [](const json& in) {
         const Vec6 F = vector_from_json<Vec6>(in["F"], "F");
         return json{{"tau", to_json(exercise::joint_torques(mat(in["J"]), F))}};
       }},
      {"joint_torques_from_force",
       [](const json& in) { return json{{"tau", to_json(exercise::joint_torques_from_force(mat(in["J"]), vec3(in["F"])))}}; }},
      {"two_link_tip_torques",
       [](const json& in) {
         const auto F = vector_from_json<Eigen::Vector2d>(in["F_tip"], "F_tip");
         return json{{"tau", to_json(VecX(exercise::two_link_tip_torques(in["l1"], in["l2"], in["theta"][0],
                                                                          in["theta"][1], F)))}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
