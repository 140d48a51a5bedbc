// Adapters of the lagrange assignment.
#include "harness.hpp"
#include "lagrange.hpp"

namespace dynlab::harness {

namespace {

/// inputs["parameters"] = [m1, m2, l1, lc1, lc2, I1, I2, g]
exercise::TwoLinkParameters params(const json& in) {
  const auto p = vector_from_json<Eigen::Matrix<double, 8, 1>>(in["parameters"], "parameters");
  exercise::TwoLinkParameters t;
  t.m1 = p(0);
  t.m2 = p(1);
  t.l1 = p(2);
  t.lc1 = p(3);
  t.lc2 = p(4);
  t.I1 = p(5);
  t.I2 = p(6);
  t.g = p(7);
  return t;
}

/// inputs["parameters"] = [m1, m2, lc1, I1, I2, g] of the RP arm
exercise::RpParameters rp_params(const json& in) {
  const auto p = vector_from_json<Eigen::Matrix<double, 6, 1>>(in["parameters"], "parameters");
  exercise::RpParameters t;
  t.m1 = p(0);
  t.m2 = p(1);
  t.lc1 = p(2);
  t.I1 = p(3);
  t.I2 = p(4);
  t.g = p(5);
  return t;
}

Eigen::Vector2d pair_of(const json& in, const char* name) { return vector_from_json<Eigen::Vector2d>(in[name], name); }

}  // namespace

const std::map<std::string, Adapter>& adapters() {
  static const std::map<std::string, Adapter> table = {
      {"two_link_inertia",
       [](const json& in) {
         return json{{"M", to_json(MatX(exercise::two_link_inertia(params(in), in["theta"][0], in["theta"][1])))}};
       }},
      {"two_link_gravity",
       [](const json& in) {
         return json{{"G", to_json(VecX(exercise::two_link_gravity(params(in), in["theta"][0], in["theta"][1])))}};
       }},
      {"two_link_kinetic_energy",
       [](const json& in) {
         return json{{"k", exercise::two_link_kinetic_energy(params(in), in["theta"][0], in["theta"][1],
                                                             in["theta_dot"][0], in["theta_dot"][1])}};
       }},
      {"two_link_coriolis",
       [](const json& in) {
         return json{{"C", to_json(MatX(exercise::two_link_coriolis(params(in), in["theta"][0], in["theta"][1],
                                                                    in["theta_dot"][0], in["theta_dot"][1])))}};
       }},
      {"two_link_torque",
       [](const json& in) {
         const auto v2 = [&in](const char* name) { return vector_from_json<Eigen::Vector2d>(in[name], name); };
         return json{{"tau", to_json(VecX(exercise::two_link_torque(params(in), v2("theta"), v2("theta_dot"),
                                                                     v2("theta_ddot"))))}};
       }},
      {"rp_inertia",
       [](const json& in) { return json{{"M", to_json(MatX(exercise::rp_inertia(rp_params(in), in["q"][0], in["q"][1])))}}; }},
      {"rp_gravity",
       [](const json& in) { return json{{"G", to_json(VecX(exercise::rp_gravity(rp_params(in), in["q"][0], in["q"][1])))}}; }},
      {"rp_coriolis",
       [](const json& in) {
         return json{{"C", to_json(MatX(exercise::rp_coriolis(rp_params(in), in["q"][0], in["q"][1], in["q_dot"][0],
                                                              in["q_dot"][1])))}};
       }},
      {"rp_torque",
       [](const json& in) {
         return json{{"tau", to_json(VecX(exercise::rp_torque(rp_params(in), pair_of(in, "q"), pair_of(in, "q_dot"), pair_of(in, "q_ddot"))))}};
       }},
  };
  return table;
}

}  // namespace dynlab::harness
