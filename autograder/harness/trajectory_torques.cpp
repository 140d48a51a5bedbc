// Adapters of the trajectory-torques assignment: the student's functions get lib's rigid-body
// rne (the student's object file may not call lib's dynamics itself; the grader checks), as in
// the equations-of-motion assignment.
#include "dynlab/dynamics/newton_euler.hpp"
#include "harness.hpp"
#include "trajectory_torques.hpp"

namespace dynlab::harness {

namespace {

exercise::InverseDynamics rne_of(const Model& m) {
  return [&m](const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& gravity) {
    RneOptions rigid;
    rigid.gravity = m.base().R * gravity;  // given in frame {0}; RneOptions takes the world frame
    rigid.friction = false;
    rigid.motor_inertia = false;
    return rne(m, q, qd, qdd, rigid);
  };
}

}  // namespace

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
         const exercise::Terms s = exercise::torque_terms(rne_of(m), m, vec(in["q"]), vec(in["qd"]), vec(in["qdd"]));
         return json{{"inertial", to_json(s.inertial)}, {"coriolis", to_json(s.coriolis)},
                     {"gravity", to_json(s.gravity)}, {"friction", to_json(s.friction)}};
       }},
      {"peak_torque",
       [](const json& in) {
         const Model& m = robot_model(in);
         const exercise::Peak p = exercise::peak_torque(rne_of(m), m, vec(in["q0"]), vec(in["q1"]), vec(in["t"]));
         return json{{"t", p.t}, {"joint", p.joint}, {"tau", p.tau}, {"term", p.term}, {"term_value", p.term_value}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
