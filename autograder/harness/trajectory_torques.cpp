// Adapters of the trajectory-torques assignment: the student's functions get lib's rigid-body
// rne (the student's object file may not call lib's dynamics itself; the grader checks), as in
// the equations-of-motion assignment.
#include "harness.hpp"
#include "rigid_rne.hpp"
#include "trajectory_torques.hpp"

namespace dynlab::harness {

const std::map<std::string, Adapter>& adapters() {
  static const std::map<std::string, Adapter> table = {
      {"jtraj_seconds",
       [](const json& in) {
         const exercise::Motion m = exercise::jtraj_seconds(vec(in["q0"]), vec(in["q1"]), vec(in["t"]));
         return json{{"q", to_json(m.q)}, {"qd", to_json(m.qd)}, {"qdd", to_json(m.qdd)}};
       }},
      {"torque_terms",
       [](const json& in) {
         const Model& m = robot_model(in);
         const exercise::Terms s = exercise::torque_terms(rigid_rne_of(m), m, vec(in["q"]), vec(in["qd"]), vec(in["qdd"]));
         return json{{"inertial", to_json(s.inertial)}, {"coriolis", to_json(s.coriolis)},
                     {"gravity", to_json(s.gravity)}, {"friction", to_json(s.friction)}};
       }},
      {"peak_torque",
       [](const json& in) {
         const Model& m = robot_model(in);
         const exercise::Peak p = exercise::peak_torque(rigid_rne_of(m), m, vec(in["q0"]), vec(in["q1"]), vec(in["t"]));
         return json{{"t", p.t}, {"joint", p.joint}, {"tau", p.tau}, {"term", p.term}, {"term_value", p.term_value}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
