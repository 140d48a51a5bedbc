// The stored reference outputs (computed by the solutions) agree with lib to 1e-9: solutions and
// lib are independent, so agreement checks both.
#include <catch2/catch.hpp>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/inertia_tensor.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/robot_file.hpp"
#include "test_paths.hpp"

using namespace dynlab;
using grader::json;

namespace {

VecX v(const json& j) {
  VecX x(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) x(static_cast<Eigen::Index>(i)) = j[i].get<double>();
  return x;
}

MatX m(const json& j) {
  MatX x(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size()));
  for (std::size_t i = 0; i < j.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = v(j[i]).transpose();
  return x;
}

void close(const MatX& lib, const json& stored, const std::string& what) {
  const MatX s = stored.is_number() ? MatX::Constant(1, 1, stored.get<double>())
                 : stored[0].is_array() ? m(stored) : MatX(v(stored));
  INFO(what << "\nlib:\n" << lib << "\nstored:\n" << s);
  REQUIRE(lib.size() == s.size());
  const MatX L = Eigen::Map<const MatX>(lib.data(), s.rows(), s.cols());
  CHECK(((L - s).array().abs() <= 1e-9 + 1e-9 * s.array().abs()).all());
}

MatX per_link(const std::array<Vec3, max_joints>& a, int n) {
  MatX x(n, 3);
  for (int i = 0; i < n; ++i) x.row(i) = a[static_cast<std::size_t>(i)].transpose();
  return x;
}

const Model& model_of(const json& in) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& slot = cache[in["robot"].get<std::string>()];
  if (!slot) slot = std::make_unique<Model>(load_robot(in["robot"].get<std::string>()).robot);
  return *slot;
}

RneOptions rigid(const Model& model, const Vec3& g0) {
  RneOptions o;
  o.gravity = model.base().R * g0;
  o.friction = false;
  o.motor_inertia = false;
  return o;
}

void check_case(const grader::Case& c) {
  const json& in = c.inputs;
  const json& e = c.expected;
  const std::string& f = c.function;
  const std::string what = f + ":" + c.id;
  if (f == "point_acceleration") {
    FrameMotion B;
    B.R = m(in["A_R_B"]);
    B.vdot = v(in["A_vdot_BORG"]);
    B.omega = v(in["A_omega_B"]);
    B.omegadot = v(in["A_omegadot_B"]);
    close(point_acceleration(B, {v(in["B_Q"]), Vec3::Zero(), Vec3::Zero()}).total, e["A_vdot_Q"], what);
  } else if (f == "angular_acceleration") {
    close(angular_acceleration(m(in["A_R_B"]), v(in["A_omega_B"]), v(in["A_omegadot_B"]), v(in["B_omega_C"]),
                               v(in["B_omegadot_C"])).total, e["A_omegadot_C"], what);
  } else if (f == "box_inertia") {
    close(solid_box(in["m"], in["a"], in["b"], in["c"]).I_com, e["I"], what);
  } else if (f == "parallel_axis") {
    close(shift_from_com(m(in["I_C"]), in["m"], v(in["P_C"])), e["I_A"], what);
  } else if (f == "outward_pass" || f == "rne") {
    const Model& model = model_of(in);
    NewtonEulerData d;
    const int n = model.n();
    const Vec3 g0 = v(f == "rne" ? in["gravity"] : in["v_dot_0"]);
    rne(model, v(in["q"]), v(in["qd"]), v(in["qdd"]), rigid(model, g0), d);
    if (f == "rne") {
      close(d.tau_rigid, e["tau"], what);
      close(per_link(d.v_dot, n), e["trace.v_dot"], what + " (trace)");
      close(per_link(d.n, n), e["trace.n"], what + " (trace)");
    } else {
      close(per_link(d.omega, n), e["omega"], what);
      close(per_link(d.omega_dot, n), e["omega_dot"], what);
      close(per_link(d.v_dot, n), e["v_dot"], what);
      close(per_link(d.v_dot_c, n), e["v_dot_c"], what);
      close(per_link(d.F, n), e["F"], what);
      close(per_link(d.N, n), e["N"], what);
    }
  } else if (f == "inertia_matrix") {
    close(inertia(model_of(in), v(in["q"]), InertiaOptions{false}), e["M"], what);
  } else if (f == "gravity_torque") {
    const Model& model = model_of(in);
    close(gravload(model, v(in["q"]), Vec3(model.base().R * Vec3(v(in["gravity"])))), e["G"], what);
  } else if (f == "velocity_torque") {
    const Model& model = model_of(in);
    close(coriolis(model, v(in["q"]), v(in["qd"])) * v(in["qd"]), e["Cqd"], what);
  } else if (f == "two_link_inertia" || f == "two_link_gravity" || f == "two_link_kinetic_energy") {
    const VecX p = v(in["parameters"]);
    const Planar2rParameters P{p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7)};
    const Eigen::Vector2d theta = v(in["theta"]);
    if (f == "two_link_inertia") close(planar_2r_inertia(P, theta), e["M"], what);
    if (f == "two_link_gravity") close(planar_2r_gravity(P, theta), e["G"], what);
    if (f == "two_link_kinetic_energy") {
      const Eigen::Vector2d thetad = v(in["theta_dot"]);
      close(MatX::Constant(1, 1, planar_2r_dynamics(P, theta, thetad, Eigen::Vector2d::Zero()).k), e["k"], what);
    }
  } else if (f == "two_link_coriolis" || f == "two_link_torque") {
    const VecX p = v(in["parameters"]);
    const Planar2rParameters P{p(0), p(1), p(2), p(3), p(4), p(5), p(6), p(7)};
    const Eigen::Vector2d theta = v(in["theta"]), thetad = v(in["theta_dot"]);
    if (f == "two_link_coriolis") close(planar_2r_coriolis(P, theta, thetad), e["C"], what);
    if (f == "two_link_torque") close(planar_2r_dynamics(P, theta, thetad, v(in["theta_ddot"])).tau, e["tau"], what);
  } else if (f.rfind("rp_", 0) == 0) {
    const VecX p = v(in["parameters"]);
    const PlanarRpParameters P{p(0), p(1), p(2), p(3), p(4), p(5)};
    const Eigen::Vector2d q = v(in["q"]);
    if (f == "rp_inertia") close(planar_rp_inertia(P, q), e["M"], what);
    if (f == "rp_gravity") close(planar_rp_gravity(P, q), e["G"], what);
    if (f == "rp_coriolis") close(planar_rp_coriolis(P, q, v(in["q_dot"])), e["C"], what);
    if (f == "rp_torque") close(planar_rp_dynamics(P, q, v(in["q_dot"]), v(in["q_ddot"])).tau, e["tau"], what);
  } else if (f == "friction_torque") {
    close(friction(model_of(in), v(in["qd"])), e["tau_f"], what);
  } else if (f == "payload") {
    const Robot loaded = with_payload(model_of(in).robot(), in["m"], v(in["p"]));
    VecX mass(static_cast<Eigen::Index>(loaded.links.size()));
    MatX r(mass.size(), 3);
    for (std::size_t i = 0; i < loaded.links.size(); ++i) {
      mass(static_cast<Eigen::Index>(i)) = loaded.links[i].dyn.m;
      r.row(static_cast<Eigen::Index>(i)) = loaded.links[i].dyn.r.transpose();
    }
    close(mass, e["m"], what);
    close(r, e["r"], what);
  } else if (f == "base_wrench_at_rest") {
    const Model& shipped = model_of(in);
    const Model at = in.contains("payload_m") ? Model(with_payload(shipped.robot(), in["payload_m"], v(in["payload_p"])))
                                            : shipped;
    NewtonEulerData d;
    const VecX zero = VecX::Zero(at.n());
    rne(at, v(in["q"]), zero, zero, RneOptions{}, d);
    close(d.base_wrench.head<3>(), e["f"], what);
    close(d.base_wrench.tail<3>(), e["n"], what);
  } else if (f == "external_wrench_torque") {
    const Model& model = model_of(in);
    RneOptions o = rigid(model, Vec3::Zero());
    o.fext = v(in["W"]);
    const VecX zero = VecX::Zero(model.n());
    close(rne(model, v(in["q"]), zero, zero, o), e["tau"], what);
  } else if (f == "motor_inertia") {
    const Model& model = model_of(in);
    VecX armature(model.n());
    for (int i = 0; i < model.n(); ++i) armature(i) = model.body(i).armature;
    close(armature, e["Jm_link"], what);
  } else if (f == "inertial_torque") {
    const Model& model = model_of(in);
    const VecX qdd = v(in["qdd"]);
    // M is lib's at some q; the itorque it stands for is M q̈ plus the motors' G²Jm q̈.
    VecX motors(model.n());
    for (int i = 0; i < model.n(); ++i) motors(i) = model.body(i).armature * qdd(i);
    close(m(in["M"]) * qdd + motors, e["tau"], what);
  } else if (f == "joint_torques") {
    close(m(in["J"]).transpose() * v(in["F"]), e["tau"], what);
  } else if (f == "joint_torques_from_force") {
    close(m(in["J"]).topRows(3).transpose() * v(in["F"]), e["tau"], what);
  } else if (f == "two_link_tip_torques") {
    close(planar_2r_statics(in["l1"], in["l2"], in["theta"][0], in["theta"][1], v(in["F_tip"])), e["tau"], what);
  } else if (f == "jtraj_seconds") {
    const Trajectory tr = jtraj(v(in["q0"]), v(in["q1"]), v(in["t"]));
    close(tr.q, e["q"], what);
    close(tr.qd, e["qd"], what);
    close(tr.qdd, e["qdd"], what);
  } else if (f == "torque_terms") {
    const Trajectory one{VecX::Zero(1), v(in["q"]).transpose(), v(in["qd"]).transpose(), v(in["qdd"]).transpose()};
    const TorqueTerms terms = torque_terms(model_of(in), one);
    close(terms.inertial, e["inertial"], what);
    close(terms.coriolis, e["coriolis"], what);
    close(terms.gravity, e["gravity"], what);
    close(terms.friction, e["friction"], what);
  } else if (f == "peak_torque") {
    const PeakTorque peak = peak_torque(torque_terms(model_of(in), jtraj(v(in["q0"]), v(in["q1"]), v(in["t"]))));
    const auto scalar = [](double x) { return MatX::Constant(1, 1, x); };
    close(scalar(peak.t), e["t"], what);
    close(scalar(peak.joint + 1), e["joint"], what);  // the lecture counts joints from 1
    close(scalar(peak.tau), e["tau"], what);
    close(scalar(static_cast<int>(peak.term) + 1), e["term"], what);  // torque_term_order, from 1
    close(scalar(peak.term_value), e["term_value"], what);
  } else {
    FAIL("no lib check for " << f);
  }
}

}  // namespace

TEST_CASE("every stored reference output agrees with lib to 1e-9", "[autograder][references]") {
  int checked = 0;
  for (const auto& a : grader::assignments()) {
    for (const char* set : {"visible", "hidden"}) {
      const auto cases = grader::read_cases(std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/" + a.name + "/" + set + ".xml");
      for (const auto& c : cases.cases) {
        if (c.function == "inward_pass") continue;  // its inputs are lib's; its outputs are checked below
        check_case(c);
        ++checked;
      }
    }
  }
  CHECK(checked > 50);
}

TEST_CASE("inward_pass references equal lib's inward iterations", "[autograder][references]") {
  for (const char* set : {"visible", "hidden"}) {
    const auto cases = grader::read_cases(std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/newton-euler/" + set + ".xml");
    // inward_pass and rne cases share ids and states: lib's f, n, tau for the rne state.
    for (const auto& c : cases.cases) {
      if (c.function != "inward_pass") continue;
      const auto rne_case = std::find_if(cases.cases.begin(), cases.cases.end(),
                                         [&](const auto& k) { return k.function == "rne" && k.id == c.id; });
      REQUIRE(rne_case != cases.cases.end());
      const Model& model = model_of(rne_case->inputs);
      NewtonEulerData d;
      rne(model, v(rne_case->inputs["q"]), v(rne_case->inputs["qd"]), v(rne_case->inputs["qdd"]),
          rigid(model, v(rne_case->inputs["gravity"])), d);
      close(per_link(d.f, model.n()), c.expected["f"], "inward f " + c.id);
      close(per_link(d.n, model.n()), c.expected["n"], "inward n " + c.id);
      close(d.tau_rigid, c.expected["tau"], "inward tau " + c.id);
    }
  }
}
