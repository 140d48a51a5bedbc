// URDF import, checked through kinematics and dynamics: the UR5 URDF and the same arm written in
// standard DH (with the same bodies' inertial data transformed into the DH frames) give the same
// tool poses and the same Newton-Euler torques and base wrenches; joints with arbitrary axes behave
// like explicitly rotated z joints; the Jacobian of an imported model matches fkine's derivative.
#include <catch2/catch.hpp>

#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/model/robot_file.hpp"
#include "numeric_jacobian.hpp"
#include "test_support.hpp"
#include "test_paths.hpp"

using namespace dynlab;

namespace {

std::string data(const std::string& name) {
  return std::string(DYNLAB_SOURCE_DIR) + "/lib/tests/data/" + name;
}

const Model& ur5_urdf() {
  static const Model m(load_urdf(data("ur5.urdf"), LoadOptions{false, "", "tool0"}).robot);
  return m;
}
const Model& ur5_dh() {
  static const Model m(load_robot_xml(data("ur5_dh.xml")).robot);
  return m;
}

const test::Tolerance pose_tol{1e-12, 0};
const test::Tolerance torque_tol{1e-9, 0};

}  // namespace

TEST_CASE("urdf: the UR5 URDF and its DH model have the same tool pose", "[urdf]") {
  const Model &urdf = ur5_urdf(), &dh = ur5_dh();
  REQUIRE(urdf.n() == 6);
  REQUIRE(dh.n() == 6);
  // At zero the DH arm is stretched along the base's -x at shoulder height; the base is turned by
  // pi about z and stands at (0.3, -0.2, 0.75).
  const Vec3 zero_tool(0.3 + 0.425 + 0.39225, -0.2 + 0.10915 + 0.0823, 0.75 + 0.089159 - 0.09465);
  CHECK_CLOSE(fkine(dh, VecX::Zero(6)).p, zero_tool, pose_tol);
  CHECK_CLOSE(fkine(urdf, VecX::Zero(6)).matrix(), fkine(dh, VecX::Zero(6)).matrix(), pose_tol);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    INFO("seed " << seed);
    const VecX q = test::random_q(dh, seed);
    CHECK_CLOSE(fkine(urdf, q).matrix(), fkine(dh, q).matrix(), pose_tol);
  }
}

TEST_CASE("urdf: the UR5 URDF and its DH model have the same dynamics", "[urdf]") {
  const Model &urdf = ur5_urdf(), &dh = ur5_dh();
  CHECK(urdf.total_mass() == Approx(dh.total_mass()).epsilon(1e-15));
  NewtonEulerData a, b;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    INFO("seed " << seed);
    const VecX q = test::random_q(dh, seed);
    const VecX qd = test::random_vector(6, 2.0, 100 + seed);
    const VecX qdd = test::random_vector(6, 3.0, 200 + seed);
    rne(urdf, q, qd, qdd, {}, a);
    rne(dh, q, qd, qdd, {}, b);
    CHECK_CLOSE(a.tau, b.tau, torque_tol);
    CHECK_CLOSE(a.base_wrench, b.base_wrench, torque_tol);
    CHECK_CLOSE(inertia(urdf, q), inertia(dh, q), torque_tol);
  }
  // Not trivially equal: the state above moves every joint.
  CHECK(a.tau.norm() > 1);
}

TEST_CASE("urdf: the merged gripper weighs on the base, off-chain links do not", "[urdf]") {
  const Model gripper(load_urdf(data("ur5.urdf"), LoadOptions{false, "", "gripper_base"}).robot);
  NewtonEulerData d;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    rne(gripper, test::random_q(gripper, seed), VecX::Zero(6), VecX::Zero(6), {}, d);
    CHECK(d.base_wrench(2) == Approx((16.9939 + 0.35) * 9.81).epsilon(1e-12));
  }
  // The gripper adds to the static torques of the DH model's arm.
  const VecX q = test::random_q(ur5_dh(), 5);
  const VecX tau_arm = rne(ur5_dh(), q, VecX::Zero(6), VecX::Zero(6));
  const VecX tau_gripper = rne(gripper, q, VecX::Zero(6), VecX::Zero(6));
  CHECK((tau_gripper - tau_arm).norm() > 0.1);
}

namespace {

// Joint 1 about y, joint 2 about (0.6, 0, 0.8), joint 3 along (0, 0.6, -0.8), each link with
// products of inertia.
const char* axes_urdf = R"(<robot name="axes">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.1 0.02 0.3" rpy="0.1 0.2 0.3"/><mass value="2"/>
    <inertia ixx="0.05" ixy="0.004" ixz="-0.003" iyy="0.06" iyz="0.002" izz="0.03"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0.2 -0.05 0.1"/><mass value="1.5"/>
    <inertia ixx="0.02" ixy="-0.002" ixz="0.001" iyy="0.03" iyz="0.0015" izz="0.025"/></inertial></link>
  <link name="l3"><inertial><origin xyz="0 0.01 -0.1"/><mass value="0.5"/>
    <inertia ixx="0.004" ixy="0" ixz="0.0005" iyy="0.005" iyz="0" izz="0.002"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 1 0"/><limit lower="-2" upper="2"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0.1 0.5"/><axis xyz="0.6 0 0.8"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0.6 -0.8"/><limit lower="-0.2" upper="0.3"/></joint>
</robot>
)";

// The same arm in dynlab's XML with the rotations written out: pre = origin * Ra, post = Ra^T for
// Ra = Rx(-pi/2) (z to y), Ry(atan2(0.6, 0.8)) (z to (0.6, 0, 0.8)), Rx(atan2(-0.6, -0.8))
// (z to (0, 0.6, -0.8)). Link frames are the URDF's, so the inertial data are copied (the XML's
// Ixy is the lecture's, minus URDF's ixy; l1's rotated tensor is set by the test).
const char* axes_xml = R"(<robot name="axes_explicit">
  <link name="l1" joint="revolute">
    <pre xyz="0 0 0.4" rpy="-pi/2 0 0"/><post rpy="pi/2 0 0"/><limits lower="-2" upper="2"/>
  </link>
  <link name="l2" joint="revolute">
    <pre xyz="0.3 0.1 0.5" rpy="0 0.6435011087932844 0"/><post rpy="0 -0.6435011087932844 0"/>
    <dynamics m="1.5" r="0.2 -0.05 0.1">
      <inertia Ixx="0.02" Iyy="0.03" Izz="0.025" Ixy="0.002" Ixz="-0.001" Iyz="-0.0015"/></dynamics>
  </link>
  <link name="l3" joint="prismatic">
    <pre xyz="0.4 0 0" rpy="-2.498091544796509 0 0"/><post rpy="2.498091544796509 0 0"/>
    <limits lower="-0.2" upper="0.3"/>
    <dynamics m="0.5" r="0 0.01 -0.1">
      <inertia Ixx="0.004" Iyy="0.005" Izz="0.002" Ixy="0" Ixz="-0.0005" Iyz="0"/></dynamics>
  </link>
</robot>
)";

}  // namespace

TEST_CASE("urdf: arbitrary axes move like explicitly rotated z joints", "[urdf]") {
  const Model urdf(parse_urdf(axes_urdf, "axes.urdf").robot);
  Robot explicit_robot = parse_robot_xml(axes_xml, "axes.xml").robot;
  // l1's inertial origin turns its tensor: I_link = R I R^T, COM = xyz.
  Mat3 I1;
  I1 << 0.05, 0.004, -0.003, 0.004, 0.06, 0.002, -0.003, 0.002, 0.03;
  const Mat3 R1 = rpy_to_matrix(Vec3(0.1, 0.2, 0.3));
  explicit_robot.links[0].dyn.m = 2;
  explicit_robot.links[0].dyn.r = Vec3(0.1, 0.02, 0.3);
  explicit_robot.links[0].dyn.I = R1 * I1 * R1.transpose();
  const Model explicit_model(explicit_robot);
  NewtonEulerData a, b;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    INFO("seed " << seed);
    const VecX q = test::random_q(explicit_model, seed);
    CHECK_CLOSE(fkine(urdf, q).matrix(), fkine(explicit_model, q).matrix(), pose_tol);
    CHECK_CLOSE(jacob0(urdf, q), jacob0(explicit_model, q), pose_tol);
    const VecX qd = test::random_vector(3, 2.0, 300 + seed),
               qdd = test::random_vector(3, 3.0, 400 + seed);
    rne(urdf, q, qd, qdd, {}, a);
    rne(explicit_model, q, qd, qdd, {}, b);
    CHECK_CLOSE(a.tau, b.tau, torque_tol);
  }
  // The joints really turn about / slide along the URDF's axes (in the world, at q = 0).
  const MatX J = jacob0(urdf, VecX::Zero(3));
  CHECK_CLOSE(J.block(3, 0, 3, 1), Vec3(0, 1, 0), pose_tol);
  CHECK_CLOSE(J.block(3, 1, 3, 1), Vec3(0.6, 0, 0.8), pose_tol);
  CHECK_CLOSE(J.block(0, 2, 3, 1), Vec3(0, 0.6, -0.8), pose_tol);
}

TEST_CASE("urdf: jacob0 of imported models matches finite differences of fkine", "[urdf]") {
  // The default UR5 chain ends in the (prismatic) finger, through merged fixed joints.
  const Model ur5_gripper(load_urdf(data("ur5.urdf")).robot);
  REQUIRE(ur5_gripper.n() == 7);
  const Model axes(parse_urdf(axes_urdf, "axes.urdf").robot);
  for (const Model* m : {&ur5_gripper, &axes}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      INFO(m->robot().name << " seed " << seed);
      const VecX q = test::random_q(*m, seed);
      CHECK_CLOSE(jacob0(*m, q), test::numeric_jacobian(*m, q, 1e-5), (test::Tolerance{1e-8, 0}));
    }
  }
}
