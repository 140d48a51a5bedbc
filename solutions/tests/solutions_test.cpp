// The model answers against lib, function by function, on the lecture's examples and random
// inputs: two independent codes that must agree to 1e-9.
#include <catch2/catch.hpp>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/inertia_tensor.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "equations_of_motion.hpp"
#include "inertia_tensors.hpp"
#include "lagrange.hpp"
#include "newton_euler.hpp"
#include "rigid_body_acceleration.hpp"
#include "statics.hpp"
#include "toolbox_dynamics.hpp"
#include "trajectory_torques.hpp"
#include "test_support.hpp"

using namespace dynlab;
namespace ex = dynlab::exercise;

namespace {
const test::Tolerance tight{1e-9, 1e-9};
const char* const robots[] = {"puma560", "puma560akb", "stanford", "twolink"};

RneOptions rigid(const Model& m, const Vec3& g0) {
  RneOptions o;
  o.gravity = m.base().R * g0;
  o.friction = false;
  o.motor_inertia = false;
  return o;
}
}  // namespace

TEST_CASE("solution: rigid-body acceleration equals lib's", "[solutions]") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    FrameMotion B;
    B.R = rpy_to_matrix(test::random_vector(3, 3, seed));
    B.vdot = test::random_vector(3, 2, seed + 1);
    B.omega = test::random_vector(3, 2, seed + 2);
    B.omegadot = test::random_vector(3, 2, seed + 3);
    const Vec3 Q = test::random_vector(3, 1, seed + 4), wC = test::random_vector(3, 2, seed + 5),
               wdC = test::random_vector(3, 2, seed + 6);
    CHECK_CLOSE(ex::point_acceleration(B.vdot, B.omega, B.omegadot, B.R, Q), point_acceleration(B, {Q}).total, tight);
    CHECK_CLOSE(ex::angular_acceleration(B.omega, B.omegadot, B.R, wC, wdC),
                angular_acceleration(B.R, B.omega, B.omegadot, wC, wdC).total, tight);
  }
}

TEST_CASE("solution: inertia tensors equal lib's", "[solutions]") {
  CHECK_CLOSE(ex::box_inertia(12, 1, 2, 3), Mat3(Vec3(13, 10, 5).asDiagonal()), tight);
  CHECK_CLOSE(ex::box_inertia(3, 0.2, 0.5, 0.7), solid_box(3, 0.2, 0.5, 0.7).I_com, tight);
  const Mat3 R = rpy_to_matrix(Vec3(0.3, -0.2, 1.1));
  const Mat3 I = R * Vec3(0.2, 0.5, 0.6).asDiagonal() * R.transpose();
  CHECK_CLOSE(ex::parallel_axis(I, 2.5, Vec3(0.1, -0.4, 0.3)), shift_from_com(I, 2.5, Vec3(0.1, -0.4, 0.3)), tight);
}

TEST_CASE("solution: Newton-Euler equals lib's rne, intermediates included", "[solutions]") {
  for (const char* name : robots) {
    const Model& m = test::model(name);
    for (unsigned seed = 1; seed <= 3; ++seed) {
      INFO(name << " seed " << seed);
      const VecX q = test::random_q(m, seed), qd = test::random_vector(m.n(), 2, seed + 10),
                 qdd = test::random_vector(m.n(), 2, seed + 20);
      NewtonEulerData d;
      rne(m, q, qd, qdd, rigid(m, m.gravity_base()), d);
      ex::NewtonEulerTrace t;
      ex::outward_pass(m, q, qd, qdd, m.gravity_base(), t);
      ex::inward_pass(m, q, t);
      for (int i = 0; i < m.n(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        CHECK_CLOSE(t.omega[k], d.omega[k], tight);
        CHECK_CLOSE(t.omega_dot[k], d.omega_dot[k], tight);
        CHECK_CLOSE(t.v_dot_c[k], d.v_dot_c[k], tight);
        CHECK_CLOSE(t.N[k], d.N[k], tight);
        CHECK_CLOSE(t.f[k], d.f[k], tight);
        CHECK_CLOSE(t.n[k], d.n[k], tight);
      }
      CHECK_CLOSE(ex::rne(m, q, qd, qdd, m.gravity_base()), d.tau_rigid, tight);
    }
  }
  const Model& puma = test::model("puma560");
  CHECK_CLOSE(ex::rne(puma, *puma.robot().configuration("qn"), VecX::Zero(6), VecX::Zero(6), puma.gravity_base()).transpose(),
              test::row({0, 31.6399, 6.0351, 0, 0.0283, 0}), test::printed_digits(4));
}

TEST_CASE("solution: the equations of motion equal lib's", "[solutions]") {
  for (const char* name : robots) {
    INFO(name);
    const Model& m = test::model(name);
    const ex::InverseDynamics id = [&m](const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& g0) {
      return rne(m, q, qd, qdd, rigid(m, g0));
    };
    const VecX q = test::random_q(m, 5), qd = test::random_vector(m.n(), 2, 6);
    CHECK_CLOSE(ex::inertia_matrix(id, q), inertia(m, q, InertiaOptions{false}), tight);
    CHECK_CLOSE(ex::gravity_torque(id, q, m.gravity_base()), gravload(m, q), tight);
    CHECK_CLOSE(ex::velocity_torque(id, q, qd), coriolis(m, q, qd) * qd, tight);
  }
}

TEST_CASE("solution: the two-link Lagrangian equals lib's closed form and general code", "[solutions]") {
  const Planar2rParameters p = planar_2r_parameters(test::model("twolink"));
  const ex::TwoLinkParameters e{p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2, p.g};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Vector2d th = test::random_vector(2, 3, seed), thd = test::random_vector(2, 2, seed + 1);
    CHECK_CLOSE(ex::two_link_inertia(e, th(0), th(1)), inertia(test::model("twolink"), th), tight);
    CHECK_CLOSE(ex::two_link_gravity(e, th(0), th(1)), planar_2r_gravity(p, th), tight);
    CHECK(ex::two_link_kinetic_energy(e, th(0), th(1), thd(0), thd(1)) ==
          Approx(planar_2r_dynamics(p, th, thd, Eigen::Vector2d::Zero()).k).epsilon(1e-12));
  }
}

TEST_CASE("solution: the two-link C and τ equal lib's closed form, its Christoffel code and rne", "[solutions]") {
  const Model& two = test::model("twolink");
  const Planar2rParameters p = planar_2r_parameters(two);
  const ex::TwoLinkParameters e{p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2, p.g};
  const RneOptions o = rigid(two, two.gravity_base());
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::Vector2d th = test::random_vector(2, 3, seed), thd = test::random_vector(2, 2, seed + 1),
                          thdd = test::random_vector(2, 2, seed + 2);
    const Eigen::Matrix2d C = ex::two_link_coriolis(e, th(0), th(1), thd(0), thd(1));
    CHECK_CLOSE(C, planar_2r_coriolis(p, th, thd), tight);
    CHECK_CLOSE(C, lagrange_coriolis(two, th, thd), tight);  // the general autodiff Christoffel code
    const Eigen::Vector2d tau = ex::two_link_torque(e, th, thd, thdd);
    CHECK_CLOSE(tau, planar_2r_dynamics(p, th, thd, thdd).tau, tight);
    CHECK_CLOSE(tau, rne(two, th, thd, thdd, o), tight);  // Newton-Euler, an independent code
  }
}

TEST_CASE("solution: statics equals lib's", "[solutions]") {
  const Eigen::Vector2d tau = ex::two_link_tip_torques(1, 1, 0, 0, Eigen::Vector2d(0, -98));
  CHECK_CLOSE(tau, Eigen::Vector2d(-196, -98), tight);
  const Model& puma = test::model("puma560");
  const VecX q = test::random_q(puma, 3);
  const Vec6 W = test::random_vector(6, 20, 4);
  CHECK_CLOSE(ex::joint_torques(jacob0(puma, q), W), statics(puma, q, W), tight);
  CHECK_CLOSE(ex::joint_torques_from_force(jacob0(puma, q), W.head<3>()), statics_force(puma, q, W.head<3>()), tight);
  CHECK_CLOSE(ex::two_link_tip_torques(0.7, 0.4, 0.3, -1.1, Eigen::Vector2d(10, -5)),
              planar_2r_statics(0.7, 0.4, 0.3, -1.1, Eigen::Vector2d(10, -5)), tight);
}

TEST_CASE("solution: the toolbox session's friction, payload, Wb, JᵀW and motors equal lib's", "[solutions]") {
  for (const char* name : robots) {
    INFO(name);
    const Model& m = test::model(name);
    const Robot& robot = m.robot();
    const VecX q = test::random_q(m, 7), qd = test::random_vector(m.n(), 2, 8), qdd = test::random_vector(m.n(), 2, 9);
    CHECK_CLOSE(ex::friction_torque(robot, qd), friction(m, qd), tight);
    CHECK_CLOSE(ex::friction_torque(robot, VecX::Zero(m.n())), VecX::Zero(m.n()), tight);  // no Coulomb at rest
    const Vec3 p(0.01, -0.02, 0.1);
    const Robot loaded = ex::payload(robot, 2.5, p), lib_loaded = with_payload(robot, 2.5, p);
    for (std::size_t i = 0; i < robot.links.size(); ++i) {
      CHECK(loaded.links[i].dyn.m == lib_loaded.links[i].dyn.m);
      CHECK_CLOSE(loaded.links[i].dyn.r, lib_loaded.links[i].dyn.r, tight);
      CHECK_CLOSE(loaded.links[i].dyn.I, robot.links[i].dyn.I, tight);  // the tensor stays
    }
    const VecX zero = VecX::Zero(m.n());
    for (const Model& at : {m, Model(lib_loaded)}) {  // Wb before and after the payload
      NewtonEulerData d;
      rne(at, q, zero, zero, RneOptions{}, d);
      CHECK_CLOSE(ex::base_wrench_at_rest(at, q), d.base_wrench, tight);
    }
    const Vec6 W = test::random_vector(6, 20, 10);
    RneOptions with_W = rigid(m, Vec3::Zero());
    with_W.fext = W;
    if (robot.tool.matrix().isIdentity())  // fext is in frame n, jacobe in the tool frame: one frame without a tool
      CHECK_CLOSE(ex::external_wrench_torque(m, q, W), rne(m, q, zero, zero, with_W), tight);  // rne with fext
    VecX armature(m.n());
    for (int i = 0; i < m.n(); ++i) armature(i) = m.body(i).armature;
    CHECK_CLOSE(ex::motor_inertia(robot), armature, tight);
    CHECK_CLOSE(ex::inertial_torque(inertia(m, q, InertiaOptions{false}), robot, qdd), itorque(m, q, qdd), tight);
  }
}

TEST_CASE("solution: jtraj in seconds, the torque terms and the peak equal lib's jtraj and torque_terms and peak_torque", "[solutions]") {
  for (const char* name : robots) {
    INFO(name);
    const Model& m = test::model(name);
    const ex::InverseDynamics id = [&m](const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& g0) {
      return rne(m, q, qd, qdd, rigid(m, g0));
    };
    const VecX q0 = test::random_q(m, 11), q1 = test::random_q(m, 12), t = VecX::LinSpaced(9, 0, 1.7);
    const ex::Motion mine = ex::jtraj_seconds(q0, q1, t);
    const Trajectory tr = jtraj(q0, q1, t);
    CHECK_CLOSE(mine.q, tr.q, tight);
    CHECK_CLOSE(mine.qd, tr.qd, tight);
    CHECK_CLOSE(mine.qdd, tr.qdd, tight);
    const VecX q = test::random_q(m, 13), qd = test::random_vector(m.n(), 2, 14), qdd = test::random_vector(m.n(), 3, 15);
    const ex::Terms terms = ex::torque_terms(id, m, q, qd, qdd);
    const TorqueTerms lib = torque_terms(m, Trajectory{VecX::Zero(1), q.transpose(), qd.transpose(), qdd.transpose()});
    CHECK_CLOSE(terms.inertial, VecX(lib.inertial.row(0).transpose()), tight);
    CHECK_CLOSE(terms.coriolis, VecX(lib.coriolis.row(0).transpose()), tight);
    CHECK_CLOSE(terms.gravity, VecX(lib.gravity.row(0).transpose()), tight);
    CHECK_CLOSE(terms.friction, VecX(lib.friction.row(0).transpose()), tight);
    // The four terms sum to rne with motors and friction: an identity with a third algorithm.
    RneOptions full;
    CHECK_CLOSE(VecX(terms.inertial + terms.coriolis + terms.gravity + terms.friction), rne(m, q, qd, qdd, full), tight);
  }
  // The peak along the lecture's path, at every duration of the lesson's sweep.
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const Model& puma = test::model(e.robot);
  const ex::InverseDynamics id = [&puma](const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& g0) {
    return rne(puma, q, qd, qdd, rigid(puma, g0));
  };
  const VecX from = *puma.robot().configuration(e.from), to = *puma.robot().configuration(e.to);
  for (const double T : e.durations) {
    INFO("T = " << T);
    const ex::Peak mine = ex::peak_torque(id, puma, from, to, e.times(T));
    const PeakTorque lib = peak_torque(torque_terms(puma, jtraj(from, to, e.times(T))));
    CHECK(mine.joint == lib.joint + 1);
    CHECK(mine.term == static_cast<int>(lib.term) + 1);
    CHECK_CLOSE(VecX(Vec3(mine.t, mine.tau, mine.term_value)), VecX(Vec3(lib.t, lib.tau, lib.term_value)), tight);
  }
}

TEST_CASE("solution: the RP arm's M and C and G and τ equal lib's closed form and Newton-Euler on its model", "[solutions]") {
  for (unsigned seed = 20; seed < 24; ++seed) {
    const VecX draw = test::random_vector(6, 1, seed);  // in [−1, 1]: parameters a student could pick
    const ex::RpParameters p{3 + 2 * draw(0), 3 + 2 * draw(1), 0.35 + 0.25 * draw(2), 0.15 + 0.15 * draw(3),
                             0.15 + 0.15 * draw(4), 9.81};
    const PlanarRpParameters P{p.m1, p.m2, p.lc1, p.I1, p.I2, p.g};
    const Model arm(planar_rp_robot(P));
    const Eigen::Vector2d q(3 * draw(5), 0.8 + 0.5 * draw(0)), qd = test::random_vector(2, 2, seed + 10),
                          qdd = test::random_vector(2, 3, seed + 20);
    INFO("seed " << seed);
    CHECK_CLOSE(ex::rp_inertia(p, q(0), q(1)), planar_rp_inertia(P, q), tight);
    CHECK_CLOSE(ex::rp_gravity(p, q(0), q(1)), planar_rp_gravity(P, q), tight);
    CHECK_CLOSE(ex::rp_coriolis(p, q(0), q(1), qd(0), qd(1)), planar_rp_coriolis(P, q, qd), tight);
    // The identity: the hand derivation against Newton-Euler and the CRBA on the arm's model.
    CHECK_CLOSE(ex::rp_inertia(p, q(0), q(1)), inertia(arm, q), tight);
    CHECK_CLOSE(ex::rp_coriolis(p, q(0), q(1), qd(0), qd(1)), coriolis(arm, q, qd), tight);
    CHECK_CLOSE(ex::rp_gravity(p, q(0), q(1)), gravload(arm, q), tight);
    CHECK_CLOSE(ex::rp_torque(p, q, qd, qdd), rne(arm, q, qd, qdd, rigid(arm, arm.gravity_base())), tight);
  }
}
