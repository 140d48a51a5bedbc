// Adapters of the toolbox-dynamics assignment: the shipped robot named in the case, its
// parameters as the toolbox prints them; a case with a payload gets the robot with it (lib's
// with_payload, the model layer's), so that Wb can be asked before and after.
#include "harness.hpp"
#include "toolbox_dynamics.hpp"

namespace dynlab::harness {

namespace {

/// The case's robot, with the payload inputs["payload_m"] (kg) at inputs["payload_p"] (m, the
/// last link's frame) when the case has one.
Model loaded_model(const json& in) {
  const Model& shipped = robot_model(in);
  if (!in.contains("payload_m")) return shipped;
  return Model(with_payload(shipped.robot(), in["payload_m"].get<double>(), vec3(in["payload_p"])));
}

json masses_and_coms(const Robot& robot) {
  VecX m(static_cast<Eigen::Index>(robot.links.size()));
  std::vector<Vec3> r;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    m(static_cast<Eigen::Index>(i)) = robot.links[i].dyn.m;
    r.push_back(robot.links[i].dyn.r);
  }
  return json{{"m", to_json(m)}, {"r", to_json(r)}};
}

}  // namespace

const std::map<std::string, Adapter>& adapters() {
  static const std::map<std::string, Adapter> table = {
      {"friction_torque",
       [](const json& in) {
         return json{{"tau_f", to_json(exercise::friction_torque(robot_model(in).robot(), vec(in["qd"])))}};
       }},
      {"payload",
       [](const json& in) {
         return masses_and_coms(exercise::payload(robot_model(in).robot(), in["m"].get<double>(), vec3(in["p"])));
       }},
      {"base_wrench_at_rest",
       [](const json& in) {
         const Vec6 Wb = exercise::base_wrench_at_rest(loaded_model(in), vec(in["q"]));
         return json{{"f", to_json(VecX(Wb.head<3>()))}, {"n", to_json(VecX(Wb.tail<3>()))}};
       }},
      {"external_wrench_torque",
       [](const json& in) {
         const Vec6 W = vector_from_json<Vec6>(in["W"], "W");
         return json{{"tau", to_json(exercise::external_wrench_torque(robot_model(in), vec(in["q"]), W))}};
       }},
      {"motor_inertia",
       [](const json& in) { return json{{"Jm_link", to_json(exercise::motor_inertia(robot_model(in).robot()))}}; }},
      {"inertial_torque",
       [](const json& in) {
         return json{{"tau", to_json(exercise::inertial_torque(mat(in["M"]), robot_model(in).robot(), vec(in["qdd"])))}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
