// The URDF importer: real files load (tree cut to a chain, fixed joints merged, everything dynamics
// does not use skipped), axes of any direction become z-axis joints with the same motion, inertial
// data land in the right frame, and every kind of bad input gets file:line:column and a name.
// (Cross-checks through kinematics and dynamics: tests/dynamics/urdf_dynamics_test.cpp.)
#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>

#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/files.hpp"
#include "test_support.hpp"
#include "test_paths.hpp"

using namespace dynlab;

namespace {

std::string data(const std::string& name) {
  return std::string(DYNLAB_SOURCE_DIR) + "/lib/tests/data/" + name;
}

LoadOptions chain(const std::string& base, const std::string& tip, bool strict = false) {
  return LoadOptions{strict, base, tip};
}

/// The line (1-based) on which `needle` first appears in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string error_of(const std::string& text, const LoadOptions& options = {}) {
  try {
    parse_urdf(text, "t.urdf", options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A URDF from lines of body; the first body line is line 2.
std::string urdf(const std::string& body) {
  return "<robot name=\"t\">\n" + body + "</robot>\n";
}

/// One moving joint between links "base" and "l", with the given origin, axis and joint type.
std::string one_joint(const std::string& type, const std::string& axis,
                      const std::string& extra = "") {
  return urdf("  <link name=\"base\"/>\n  <link name=\"l\"/>\n  <joint name=\"j\" type=\"" + type +
              "\">\n    <parent link=\"base\"/>\n    <child link=\"l\"/>\n" +
              "    <origin xyz=\"0.1 -0.2 0.3\" rpy=\"0.3 -0.2 0.1\"/>\n" +
              (axis.empty() ? "" : "    <axis xyz=\"" + axis + "\"/>\n") + extra + "  </joint>\n");
}

double total_mass(const Robot& r) {
  double m = 0;
  for (const Link& l : r.links) m += l.dyn.m;
  return m;
}

std::vector<std::string> names(const Robot& r) {
  std::vector<std::string> n;
  for (const Link& l : r.links) n.push_back(l.name);
  return n;
}

/// Inertia about point O of a body (mass m, COM c, tensor Ic about the COM, all in O's axes).
Mat3 about_origin(double m, const Vec3& c, const Mat3& Ic) {
  return Ic + m * (c.dot(c) * Mat3::Identity() - c * c.transpose());
}

const test::Tolerance exact{1e-15, 1e-15};

}  // namespace

// ---- the UR5 file: chain cut, base, tool, merging -----------------------------------------------

TEST_CASE("urdf: a vendor-style UR5 URDF loads, the default tip ends the longest path", "[urdf]") {
  const LoadedRobot loaded = load_urdf(data("ur5.urdf"));
  const Robot& r = loaded.robot;
  CHECK(r.name == "ur5");
  CHECK(r.gravity == Vec3(0, 0, 9.81));
  CHECK(loaded.warnings.empty());
  // world -> base_link -> 6 arm joints -> tool0 -> gripper_base -> finger_left -> its tip: the
  // two fingers tie, the first in document order wins.
  CHECK(names(r) == std::vector<std::string>{"shoulder_link", "upper_arm_link", "forearm_link",
                                             "wrist_1_link", "wrist_2_link", "wrist_3_link",
                                             "finger_left"});
  CHECK(r.links[6].type == JointType::prismatic);
  REQUIRE(r.links[6].qlim);
  CHECK(r.links[6].qlim->lower == 0.0);
  CHECK(r.links[6].qlim->upper == 0.04);
  CHECK(r.links[2].qlim->lower == -3.141592653589793);
  for (const Link& l : r.links) CHECK(l.convention == Convention::general);
  CHECK_THAT(r.comment, Catch::Contains("world .. finger_left_tip"));
  // The fixed world_joint is the base; base_link's 4 kg stand on the ground.
  CHECK_CLOSE(r.base.p, Vec3(0.3, -0.2, 0.75), exact);
  CHECK_CLOSE(r.base.R, rot_z(M_PI).R, exact);
  CHECK(total_mass(r) == Approx(17.4039).epsilon(1e-14));
  CHECK(Model(r).total_mass() == Approx(17.4039).epsilon(1e-14));
  // The fingertip (fixed) is merged into the finger and is the tool.
  CHECK(r.links[6].dyn.m == Approx(0.06).epsilon(1e-15));
  CHECK_CLOSE(r.links[6].dyn.r, Vec3(0, 0.05 * 0.005 / 0.06, (0.05 * 0.02 + 0.01 * 0.045) / 0.06),
              exact);
  CHECK_CLOSE(r.tool.matrix(), translation(Vec3(0, 0, 0.04)).matrix(), exact);
}

TEST_CASE("urdf: each URDF link keeps its joint's place in the file", "[urdf]") {
  const std::string text = read_file(data("ur5.urdf"));
  const Robot r = load_urdf(data("ur5.urdf")).robot;
  const char* joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint",
                          "finger_left_joint"};
  for (std::size_t i = 0; i < r.links.size(); ++i) {
    INFO(joints[i]);
    CHECK(r.links[i].where.file == data("ur5.urdf"));
    CHECK(r.links[i].where.line == line_of(text, std::string("<joint name=\"") + joints[i] + "\""));
    CHECK(r.links[i].where.column > 0);
  }
}

TEST_CASE("urdf: an explicit tip cuts the chain there, the fixed path to it is the tool",
          "[urdf]") {
  const Robot r = load_urdf(data("ur5.urdf"), chain("", "tool0")).robot;
  REQUIRE(r.n() == 6);
  CHECK(r.links.back().name == "wrist_3_link");
  CHECK(total_mass(r) == Approx(16.9939).epsilon(1e-14));
  CHECK(r.links.back().dyn.m == 0.1879);  // tool0 is massless: nothing merged
  CHECK_CLOSE(r.tool.matrix(), (translation(Vec3(0, 0.0823, 0)) * rot_x(-M_PI / 2)).matrix(),
              exact);
  // Joint limits as written (rad).
  CHECK(r.links[0].qlim->lower == -6.283185307179586);
  CHECK(r.links[0].qlim->upper == 6.283185307179586);
}

TEST_CASE("urdf: an explicit tip on the mimic finger: an independent joint, with a warning",
          "[urdf]") {
  const LoadedRobot loaded = load_urdf(data("ur5.urdf"), chain("", "finger_right"));
  REQUIRE(loaded.robot.n() == 7);
  CHECK(loaded.robot.links[6].name == "finger_right");
  CHECK(loaded.robot.links[6].dyn.m == 0.05);  // its tip is below the chosen tip: left out
  REQUIRE(loaded.warnings.size() == 1);
  CHECK(loaded.warnings[0].severity == Severity::warning);
  CHECK(loaded.warnings[0].link == "finger_right");
  CHECK_THAT(loaded.warnings[0].message, Catch::Contains("joint 'finger_right_joint' mimics "
                                                         "joint 'finger_left_joint'"));
  CHECK(loaded.warnings[0].where.line ==
        line_of(read_file(data("ur5.urdf")), "<joint name=\"finger_right_joint\""));
}

TEST_CASE("urdf: an explicit base starts the chain at that link", "[urdf]") {
  const Robot r = load_urdf(data("ur5.urdf"), chain("upper_arm_link", "tool0")).robot;
  CHECK(names(r) ==
        std::vector<std::string>{"forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"});
  CHECK_CLOSE(r.base.matrix(), Mat4::Identity(), exact);  // no fixed joint before elbow_joint
  CHECK_CLOSE(r.links[0].pre.p, Vec3(-0.425, 0.1197, 0), exact);
}

TEST_CASE("urdf: fixed links merge into their moving parent: mass, COM and tensor compose",
          "[urdf]") {
  const Robot r = load_urdf(data("ur5.urdf"), chain("", "gripper_base")).robot;
  REQUIRE(r.n() == 6);
  CHECK(total_mass(r) == Approx(16.9939 + 0.35).epsilon(1e-14));
  const LinkDynamics& d = r.links[5].dyn;
  // wrist_3_link (0.1879 kg) + massless tool0 + gripper_base (0.35 kg), in wrist_3_link's frame.
  const Transform wrist3_from_gripper =
      translation(Vec3(0, 0.0823, 0)) * rot_x(-M_PI / 2) * translation(Vec3(0, 0, 0.005));
  CHECK_CLOSE(r.tool.matrix(), wrist3_from_gripper.matrix(), exact);
  const Vec3 c_gripper = wrist3_from_gripper * Vec3(0, 0.002, 0.03);
  CHECK_CLOSE(c_gripper, Vec3(0, 0.1173, -0.002), exact);
  CHECK(d.m == Approx(0.5379).epsilon(1e-15));
  CHECK_CLOSE(d.r, Vec3(0, (0.1879 * 0.0623 + 0.35 * 0.1173) / 0.5379, -0.35 * 0.002 / 0.5379),
              exact);
  // By hand, another way round: both bodies about wrist_3_link's origin, summed, then moved to the
  // combined COM.
  Mat3 I_w3 = Mat3::Zero(), I_g;
  I_w3.diagonal() << 0.00013, 0.00018, 0.00013;
  I_g << 3.0e-4, 1.0e-5, 0, 1.0e-5, 2.5e-4, 0, 0, 0, 2.0e-4;
  const Mat3 R_g =
      wrist3_from_gripper.R * rot_z(0.3).R;  // the gripper's inertial origin has yaw 0.3
  const Mat3 I_O = about_origin(0.1879, Vec3(0, 0.0623, 0), I_w3) +
                   about_origin(0.35, c_gripper, R_g * I_g * R_g.transpose());
  const Mat3 I_C = I_O - (about_origin(d.m, d.r, Mat3::Zero()));
  CHECK_CLOSE(d.I, I_C, (test::Tolerance{1e-17, 1e-12}));
  CHECK(d.I == d.I.transpose());
}

TEST_CASE("urdf: the default tip counts moving joints, then all joints, ties go to document order",
          "[urdf]") {
  const Robot r = load_urdf(data("tree.urdf")).robot;  // a floating joint off the chain is fine
  CHECK(names(r) == std::vector<std::string>{"a", "zeta_1", "zeta_2"});
  CHECK(r.links[0].type == JointType::revolute);
  CHECK_FALSE(r.links[0].qlim);  // continuous
  CHECK(r.links[1].qlim->lower == -1);
  // sensor_1 (fixed, off the chosen chain) is left out, as KDL's getChain does.
  CHECK(r.links[0].dyn.m == 1);
}

TEST_CASE(
    "urdf: several fixed joints after the last moving one: merged, and composed into the tool",
    "[urdf]") {
  const Robot r = load_urdf(data("tree.urdf"), chain("root", "sensor_4")).robot;
  REQUIRE(r.n() == 1);
  CHECK(r.links[0].dyn.m == 1.5);
  CHECK_CLOSE(r.links[0].dyn.r, Vec3(0, 0, 0.1 * 0.5 / 1.5), exact);
  // sensor_1 sits 0.1 above a, turned by 90 deg about z; sensor_2 0.2 along its x (= a's y);
  // sensor_3 turns about x, so its z is a's x; sensor_4 is 0.05 along it.
  CHECK_CLOSE(r.tool.p, Vec3(0.05, 0.2, 0.1), exact);
  CHECK_CLOSE(r.tool.R, rpy_to_matrix(Vec3(M_PI / 2, 0, M_PI / 2)), exact);
  CHECK_CLOSE(r.base.matrix(), Mat4::Identity(), exact);
  CHECK_CLOSE(r.links[0].pre.p, Vec3(0, 0, 0.5), exact);
}

// ---- joints: axes, types, limits --------------------------------------------------------------

TEST_CASE("urdf: an axis of any direction becomes a z joint with exactly the URDF's motion",
          "[urdf]") {
  const Transform origin{rpy_to_matrix(Vec3(0.3, -0.2, 0.1)), Vec3(0.1, -0.2, 0.3)};
  for (const char* axis :
       {"0 0 1", "0 0 -1", "1 0 0", "-1 0 0", "0 1 0", "0 -1 0", "0.6 0 0.8", "0.6 0 -0.8",
        "-0.6 0 0.8", "1 1 1", "0 3 4", "1e-9 0 -1", "1 -1e-17 0", "-0.3 0.2 -0.5"}) {
    INFO(axis);
    std::istringstream in(axis);
    Vec3 a;
    in >> a.x() >> a.y() >> a.z();
    a.normalize();
    for (const char* type : {"revolute", "prismatic"}) {
      INFO(type);
      const Robot r =
          parse_urdf(one_joint(type, axis, "    <limit lower=\"-1\" upper=\"1\"/>\n"), "t.urdf")
              .robot;
      REQUIRE(r.n() == 1);
      const Link& l = r.links[0];
      // post = Ra^T turns the axis onto z; pre = origin * Ra.
      CHECK_CLOSE(l.post.R * a, Vec3::UnitZ(), (test::Tolerance{1e-15, 0}));
      CHECK(l.post.p == Vec3::Zero());
      CHECK_CLOSE((l.pre * l.post).matrix(), origin.matrix(), (test::Tolerance{1e-15, 0}));
      CHECK_CLOSE(l.post.R * l.post.R.transpose(), Mat3::Identity(), (test::Tolerance{1e-15, 0}));
      CHECK(l.post.R.determinant() == Approx(1).epsilon(1e-15));
      for (double q : {-2.0, 0.0, 0.3, 1.7}) {
        const bool revolute = std::string(type) == "revolute";
        const Transform motion =
            revolute ? Transform{Eigen::AngleAxisd(q, a).toRotationMatrix(), Vec3::Zero()}
                     : translation(q * a);
        CHECK_CLOSE(link_transform(l, q).matrix(), (origin * motion).matrix(),
                    (test::Tolerance{1e-15, 0}));
      }
    }
  }
}

TEST_CASE("urdf: axis-aligned axes give exact rotations, z needs none", "[urdf]") {
  const Link z = parse_urdf(one_joint("revolute", "0 0 1"), "t.urdf").robot.links[0];
  CHECK(z.post.R == Mat3::Identity());
  CHECK(z.pre.R == rpy_to_matrix(Vec3(0.3, -0.2, 0.1)));
  Mat3 x_to_z;  // Ry(-pi/2): x -> z
  x_to_z << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  CHECK(parse_urdf(one_joint("revolute", "1 0 0"), "t.urdf").robot.links[0].post.R == x_to_z);
  Mat3 flip = Mat3::Zero();
  flip.diagonal() << 1, -1, -1;
  CHECK(parse_urdf(one_joint("revolute", "0 0 -1"), "t.urdf").robot.links[0].post.R == flip);
  // No <axis>: URDF's default is x; a non-unit axis is normalised.
  CHECK(parse_urdf(one_joint("revolute", ""), "t.urdf").robot.links[0].post.R == x_to_z);
  CHECK(parse_urdf(one_joint("revolute", "2.5 0 0"), "t.urdf").robot.links[0].post.R == x_to_z);
}

TEST_CASE("urdf: joint types and limits as the URDF spec defines them", "[urdf]") {
  const auto link = [](const std::string& type, const std::string& extra) {
    return parse_urdf(one_joint(type, "0 0 1", extra), "t.urdf").robot.links[0];
  };
  const Link rev =
      link("revolute", "    <limit lower=\"-1.5\" upper=\"2\" effort=\"1\" velocity=\"1\"/>\n");
  CHECK(rev.type == JointType::revolute);
  CHECK(rev.qlim->lower == -1.5);
  CHECK(rev.qlim->upper == 2);
  CHECK(rev.offset == 0);
  const Link cont =
      link("continuous", "    <limit lower=\"-1.5\" upper=\"2\" effort=\"1\" velocity=\"1\"/>\n");
  CHECK(cont.type == JointType::revolute);
  CHECK_FALSE(cont.qlim);  // continuous: no limits, whatever is written
  const Link pri = link("prismatic", "    <limit upper=\"0.3\" effort=\"1\" velocity=\"1\"/>\n");
  CHECK(pri.type == JointType::prismatic);
  CHECK(pri.qlim->lower == 0);  // the spec's default for a missing lower
  CHECK(pri.qlim->upper == 0.3);
  CHECK_FALSE(link("revolute", "    <limit effort=\"1\" velocity=\"1\"/>\n").qlim);
  CHECK_FALSE(link("revolute", "").qlim);
}

TEST_CASE("urdf: a fixed joint's axis and limit are ignored", "[urdf]") {
  const Robot r =
      parse_urdf(
          urdf("  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
               "  <joint name=\"f\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\n"
               "    <axis xyz=\"0 0 0\"/><limit lower=\"1\" upper=\"-1\"/></joint>\n"
               "  <joint name=\"j\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/>\n"
               "    <axis xyz=\"0 0 1\"/></joint>\n"),
          "t.urdf")
          .robot;
  REQUIRE(r.n() == 1);
  CHECK(r.links[0].name == "c");
}

// ---- inertial data ----------------------------------------------------------------------------

TEST_CASE("urdf: URDF's inertia matrix is the tensor, its origin rotates it into the link frame",
          "[urdf]") {
  const auto link_dyn = [](const std::string& inertial) {
    const std::string text =
        urdf("  <link name=\"base\"/>\n  <link name=\"l\">\n" + inertial +
             "  </link>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/>"
             "<child link=\"l\"/><axis xyz=\"0 1 0\"/></joint>\n");
    return parse_urdf(text, "t.urdf").robot.links[0].dyn;
  };
  // Products of inertia: URDF's ixy is the tensor's entry, i.e. the lecture's -Ixy.
  const LinkDynamics plain = link_dyn(
      "<inertial><origin xyz=\"0.1 0.2 0.3\"/><mass value=\"2\"/>"
      "<inertia ixx=\"2\" ixy=\"0.1\" ixz=\"0.3\" iyy=\"2\" iyz=\"0.2\" izz=\"2\"/></inertial>\n");
  CHECK(plain.m == 2);
  CHECK(plain.r == Vec3(0.1, 0.2, 0.3));
  Mat3 expected;
  expected << 2, 0.1, 0.3, 0.1, 2, 0.2, 0.3, 0.2, 2;
  CHECK(plain.I == expected);
  // A body long along its principal y' (small Iy'y'), turned by 45 deg about z: its mass lies
  // along x = -y, so integral(x y) < 0, the lecture's Ixy < 0 and the tensor's (0,1) entry > 0.
  const LinkDynamics turned = link_dyn(
      "<inertial><origin xyz=\"0 0 0\" rpy=\"0 0 0.7853981633974483\"/><mass value=\"1\"/>"
      "<inertia ixx=\"2\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"2.5\"/></inertial>\n");
  expected << 1.5, 0.5, 0, 0.5, 1.5, 0, 0, 0, 2.5;
  CHECK_CLOSE(turned.I, expected, (test::Tolerance{1e-15, 0}));
  // rpy = 90 deg of pitch: principal z' along the link's x.
  const LinkDynamics pitched = link_dyn(
      "<inertial><origin xyz=\"1 2 3\" rpy=\"0 1.5707963267948966 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"0.3\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.1\"/></inertial>\n");
  CHECK_CLOSE(pitched.I.diagonal(), Vec3(0.1, 0.2, 0.3), (test::Tolerance{1e-15, 0}));
  CHECK(pitched.r == Vec3(1, 2, 3));  // the COM is the origin's xyz, not rotated
  // The UR5's upper arm: a cylinder along its x.
  const Robot ur5 = load_urdf(data("ur5.urdf")).robot;
  CHECK_CLOSE(ur5.links[1].dyn.I.diagonal(), Vec3(0.0151, 0.2250, 0.2270),
              (test::Tolerance{1e-15, 0}));
  CHECK_CLOSE(ur5.links[1].dyn.r, Vec3(-0.2125, 0.06, 0), exact);
}

TEST_CASE("urdf: massless links: none without <inertial>, zero mass keeps its inertia", "[urdf]") {
  const std::string text = one_joint("revolute", "0 0 1");
  CHECK(parse_urdf(text, "t.urdf").robot.links[0].dyn.m == 0);
  CHECK(parse_urdf(text, "t.urdf").robot.links[0].dyn.I == Mat3::Zero());
  const std::string rotor = urdf(
      "  <link name=\"base\"/>\n  <link name=\"rotor\"><inertial><mass value=\"0\"/>"
      "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" "
      "izz=\"0.35\"/></inertial></link>\n"
      "  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child "
      "link=\"rotor\"/></joint>\n");
  const LoadedRobot loaded = parse_urdf(rotor, "t.urdf");
  CHECK(loaded.robot.links[0].dyn.m == 0);
  CHECK(loaded.robot.links[0].dyn.I(2, 2) == 0.35);
  REQUIRE(loaded.warnings.size() == 1);
  CHECK_THAT(loaded.warnings[0].str(), Catch::StartsWith("t.urdf:4:") &&
                                           Catch::Contains("link 'rotor'") &&
                                           Catch::Contains("zero mass"));
  CHECK_THROWS_WITH(parse_urdf(rotor, "t.urdf", chain("", "", true)),
                    Catch::Contains("zero mass") && Catch::Contains("--strict"));
}

TEST_CASE("urdf: every valid number format is read", "[urdf]") {
  const std::string text = urdf(
      "  <link name=\"base\"/>\n"
      "  <link name=\"l\"><inertial><origin xyz=\"  .2 \t-18.5e-3\n 1E-1 \"/><mass value=\"+1.5\"/>"
      "<inertia ixx=\"1e-2\" ixy=\"-0\" ixz=\".0\" iyy=\"0.010\" iyz=\"0\" "
      "izz=\"10E-3\"/></inertial></link>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l\"/>\n"
      "    <origin xyz=\"1    2  3\"/><axis xyz=\" 0   0 1 \"/><limit lower=\"-.5\" "
      "upper=\"5e-1\"/></joint>\n");
  const Robot r = parse_urdf(text, "t.urdf").robot;
  CHECK(r.links[0].dyn.r == Vec3(0.2, -18.5e-3, 0.1));
  CHECK(r.links[0].dyn.m == 1.5);
  CHECK(r.links[0].dyn.I == 0.01 * Mat3::Identity());
  CHECK(r.links[0].pre.p == Vec3(1, 2, 3));
  CHECK(r.links[0].qlim->lower == -0.5);
  CHECK(r.links[0].qlim->upper == 0.5);
}

TEST_CASE("urdf: what dynamics does not use is skipped without failing", "[urdf]") {
  const std::string text = urdf(
      "  <material name=\"grey\"><color rgba=\"0.5 0.5 0.5 1\"/></material>\n"
      "  <link name=\"base\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>\n"
      "  <link name=\"l\">\n"
      "    <visual><origin xyz=\"not numbers\"/><geometry><mesh "
      "filename=\"package://x/l.dae\"/></geometry>"
      "<material name=\"grey\"/></visual>\n"
      "    <collision><geometry><cylinder radius=\"0.1\" length=\"0.5\"/></geometry></collision>\n"
      "    <inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" "
      "iyz=\"0\" izz=\"0.1\"/></inertial>\n"
      "    <sensor name=\"cam\" update_rate=\"30\"/>\n"
      "  </link>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l\"/>\n"
      "    <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>\n"
      "    <dynamics damping=\"0.7\" friction=\"0.1\"/><calibration rising=\"0.1\"/>\n"
      "    <safety_controller k_velocity=\"10\"/></joint>\n"
      "  <transmission name=\"t\"><joint name=\"j\"/><actuator name=\"m\"/></transmission>\n"
      "  <gazebo reference=\"l\"><material>Gazebo/Grey</material></gazebo>\n"
      "  <ros2_control name=\"hw\" type=\"system\"><joint name=\"j\"><command_interface "
      "name=\"effort\"/></joint></ros2_control>\n"
      "  <ext:thing xmlns:ext=\"http://example.com/ext\" ext:value=\"x\"><link "
      "name=\"not_a_link\"/></ext:thing>\n");
  const LoadedRobot loaded = parse_urdf(text, "t.urdf");
  REQUIRE(loaded.robot.n() == 1);
  CHECK(loaded.robot.links[0].dyn.m == 1);
  CHECK(loaded.robot.links[0].dyn.B == 0);  // <dynamics damping> is not the motor-side B
  CHECK(loaded.warnings.empty());
}

TEST_CASE("urdf: load_robot reads a .urdf path with its options", "[urdf]") {
  const LoadedRobot loaded = load_robot(data("ur5.urdf"), chain("", "tool0"));
  CHECK(loaded.robot.n() == 6);
  CHECK(loaded.robot.name == "ur5");
  CHECK_NOTHROW(Model(loaded.robot));
}

TEST_CASE("urdf: a URDF without a robot name is named after its file", "[urdf]") {
  const std::string text = "<robot>\n" + one_joint("revolute", "0 0 1").substr(17);
  CHECK(parse_urdf(text, "/some/where/my_arm.urdf").robot.name == "my_arm");
}

// ---- errors ----------------------------------------------------------------------------------

TEST_CASE("urdf: malformed XML and a missing <robot> name file:line:column", "[urdf][errors]") {
  CHECK_THROWS_WITH(
      load_urdf(data("broken.urdf")),
      Catch::StartsWith(data("broken.urdf") + ":5:") && Catch::Contains("malformed XML"));
  CHECK_THAT(error_of(""), Catch::StartsWith("t.urdf:1:1: error: malformed XML"));
  CHECK_THAT(error_of("<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><model name=\"m\"/></sdf>\n"),
             Catch::StartsWith("t.urdf:2:") && Catch::Contains("root element must be <robot>"));
  CHECK_THAT(error_of("<robot name=\"t\"/>"), Catch::Contains("no <link>"));
  CHECK_THROWS_WITH(
      load_urdf("/nonexistent/arm.urdf"),
      Catch::StartsWith("/nonexistent/arm.urdf: error:") && Catch::Contains("cannot read"));
}

TEST_CASE("urdf: a joint naming a link that does not exist", "[urdf][errors]") {
  const std::string parent = urdf(
      "  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
      "  <joint name=\"j\" type=\"revolute\">\n"
      "    <parent link=\"nowhere\"/>\n"
      "    <child link=\"b\"/>\n"
      "  </joint>\n");
  CHECK_THAT(error_of(parent), Catch::StartsWith("t.urdf:5:6: error: joint 'j': its parent link "
                                                 "'nowhere' does not exist"));
  const std::string child = urdf(
      "  <link name=\"a\"/>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>\n"
      "    <child link=\"b\"/></joint>\n");
  CHECK_THAT(error_of(child), Catch::StartsWith("t.urdf:4:") &&
                                  Catch::Contains("joint 'j': its child link 'b' does not exist"));
  CHECK_THAT(error_of(urdf("  <link name=\"a\"/>\n  <joint name=\"j\" type=\"fixed\"><parent "
                           "link=\"a\"/></joint>\n")),
             Catch::StartsWith("t.urdf:3:") && Catch::Contains("joint 'j' needs a <child"));
}

TEST_CASE("urdf: a URDF that is not a tree", "[urdf][errors]") {
  const std::string cycle = urdf(
      "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
      "  <joint name=\"ab\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "  <joint name=\"bc\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/></joint>\n"
      "  <joint name=\"ca\" type=\"revolute\"><parent link=\"c\"/><child link=\"a\"/></joint>\n");
  CHECK_THAT(error_of(cycle),
             Catch::StartsWith("t.urdf:5:") &&
                 Catch::Contains("joint 'ca' closes a cycle of links (a -> b -> c -> a)"));
  // A loop beside a proper root is found as well.
  const std::string side_loop = urdf(
      "  <link name=\"root\"/><link name=\"a\"/><link name=\"b\"/>\n"
      "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n");
  CHECK_THAT(error_of(side_loop), Catch::Contains("closes a cycle of links"));
  CHECK_THAT(error_of(urdf("  <link name=\"a\"/>\n"
                           "  <joint name=\"self\" type=\"fixed\"><parent link=\"a\"/><child "
                           "link=\"a\"/></joint>\n")),
             Catch::StartsWith("t.urdf:3:") && Catch::Contains("(a -> a)"));
  const std::string two_parents = urdf(
      "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
      "  <joint name=\"ac\" type=\"revolute\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
      "  <joint name=\"bc\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/></joint>\n");
  CHECK_THAT(error_of(two_parents), Catch::StartsWith("t.urdf:4:") &&
                                        Catch::Contains("joint 'bc': link 'c' is already the child "
                                                        "of joint 'ac'"));
  const std::string two_roots = urdf(
      "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
      "  <joint name=\"ab\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>\n");
  CHECK_THAT(error_of(two_roots),
             Catch::StartsWith("t.urdf:1:") && Catch::Contains("2 root links ('a', 'c')"));
  CHECK(parse_urdf(two_roots, "t.urdf", chain("a", "")).robot.n() == 1);  // a base resolves it
  CHECK_THAT(error_of(urdf("  <link name=\"a\"/>\n  <link name=\"a\"/>\n")),
             Catch::StartsWith("t.urdf:3:") && Catch::Contains("a second link named 'a'"));
  CHECK_THAT(
      error_of(urdf(
          "  <link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
          "  <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
          "  <joint name=\"j\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n")),
      Catch::StartsWith("t.urdf:4:") && Catch::Contains("a second joint named 'j'"));
}

TEST_CASE("urdf: unknown base or tip links, and chains that are no chains", "[urdf][errors]") {
  const std::string ur5 = data("ur5.urdf");
  const int robot_line = line_of(read_file(ur5), "<robot name=\"ur5\"");
  CHECK_THROWS_WITH(load_urdf(ur5, chain("shoulder", "")),
                    Catch::StartsWith(ur5 + ":" + std::to_string(robot_line) + ":") &&
                        Catch::Contains("unknown base link 'shoulder'") &&
                        Catch::Contains("'shoulder_link'"));
  CHECK_THROWS_WITH(
      load_urdf(ur5, chain("", "gripper")),
      Catch::Contains("unknown tip link 'gripper'") && Catch::Contains("'gripper_base'"));
  const int tool0_line = line_of(read_file(ur5), "<link name=\"tool0\"");
  CHECK_THROWS_WITH(
      load_urdf(ur5, chain("tool0", "shoulder_link")),
      Catch::StartsWith(ur5 + ":" +
                        std::to_string(line_of(read_file(ur5), "<link name=\"shoulder_link\"")) +
                        ":") &&
          Catch::Contains("tip link 'shoulder_link' is not below base link 'tool0'"));
  CHECK_THROWS_WITH(load_urdf(ur5, chain("wrist_3_link", "tool0")),
                    Catch::StartsWith(ur5 + ":" + std::to_string(tool0_line) + ":") &&
                        Catch::Contains("no moving joint between base link 'wrist_3_link' and tip "
                                        "link 'tool0'"));
  CHECK_THROWS_WITH(load_urdf(ur5, chain("world", "base_link")),
                    Catch::Contains("no moving joint"));
  CHECK_THROWS_WITH(load_urdf(ur5, chain("tool0", "tool0")), Catch::Contains("no moving joint"));
  // A base with nothing below it: the default tip is the base itself.
  CHECK_THROWS_WITH(
      load_urdf(data("tree.urdf"), chain("platform", "")),
      Catch::Contains("no moving joint between base link 'platform' and tip link 'platform'"));
}

TEST_CASE("urdf: a planar or floating joint on the chain is an error naming it", "[urdf][errors]") {
  for (const char* type : {"floating", "planar"}) {
    INFO(type);
    const std::string text = urdf(
        "  <link name=\"world\"/><link name=\"platform\"/><link name=\"arm\"/>\n"
        "  <joint name=\"mount\" type=\"" +
        std::string(type) +
        "\">\n"
        "    <parent link=\"world\"/><child link=\"platform\"/>\n  </joint>\n"
        "  <joint name=\"j1\" type=\"revolute\"><parent link=\"platform\"/><child "
        "link=\"arm\"/></joint>\n");
    CHECK_THAT(error_of(text),
               Catch::StartsWith("t.urdf:3:4: error: joint 'mount' is " + std::string(type)));
    // Starting below it is fine.
    CHECK(parse_urdf(text, "t.urdf", chain("platform", "")).robot.n() == 1);
  }
}

TEST_CASE("urdf: bad joint data: type, axis, numbers", "[urdf][errors]") {
  CHECK_THAT(
      error_of(one_joint("hinge", "0 0 1")),
      Catch::StartsWith("t.urdf:4:") && Catch::Contains("joint 'j' has the unknown type 'hinge'"));
  CHECK_THAT(error_of(one_joint("", "0 0 1")), Catch::Contains("joint 'j' needs a type"));
  CHECK_THAT(error_of(one_joint("revolute", "0 0 0")),
             Catch::StartsWith("t.urdf:8:") &&
                 Catch::Contains("joint 'j': its axis \"0 0 0\" has no direction"));
  CHECK_THAT(
      error_of(one_joint("prismatic", "0 1")),
      Catch::StartsWith("t.urdf:8:") && Catch::Contains("'xyz' of <axis> needs 3 numbers, got 2"));
  for (const char* bad : {"nan", "inf", "1e999", "0x10", "1.0.0", "two", "1,5"}) {
    INFO(bad);
    CHECK_THAT(error_of(one_joint("revolute", "0 0 1",
                                  std::string("    <limit lower=\"") + bad + "\" upper=\"1\"/>\n")),
               Catch::StartsWith("t.urdf:9:") &&
                   Catch::Contains("joint 'j': 'lower' of <limit> is not a list "
                                   "of finite numbers"));
  }
  CHECK_THAT(error_of(urdf("  <link name=\"a\"><inertial><mass/></inertial></link>\n")),
             Catch::StartsWith("t.urdf:2:") &&
                 Catch::Contains("link 'a': <mass> needs the attribute 'value'"));
  CHECK_THAT(error_of(urdf(
                 "  <link name=\"a\">\n    <inertial><origin rpy=\"0 0\"/></inertial></link>\n")),
             Catch::StartsWith("t.urdf:3:") &&
                 Catch::Contains("link 'a': 'rpy' of <origin> needs 3 numbers"));
  CHECK_THAT(error_of(urdf("  <link/>\n")), Catch::Contains("<link> needs a name"));
}

TEST_CASE("urdf: non-physical data names the link and the law, at its joint", "[urdf][errors]") {
  const auto with_inertial = [](const std::string& inertial) {
    return urdf("  <link name=\"base\"/>\n  <link name=\"l\">" + inertial +
                "</link>\n"
                "  <joint name=\"j\" type=\"revolute\">\n"
                "    <parent link=\"base\"/><child link=\"l\"/><limit lower=\"-1\" "
                "upper=\"1\"/></joint>\n");
  };
  CHECK_THAT(error_of(with_inertial("<inertial><mass value=\"-2\"/></inertial>")),
             Catch::StartsWith("t.urdf:4:4: error: link 'l': negative mass"));
  CHECK_THAT(
      error_of(with_inertial(
          "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"-1\"/></inertial>")),
      Catch::StartsWith("t.urdf:4:") && Catch::Contains("not positive semi-definite"));
  CHECK_THAT(
      error_of(
          with_inertial(
              "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"3\"/></inertial>"),
          chain("", "", true)),
      Catch::Contains("link 'l'") && Catch::Contains("triangle inequality"));
  CHECK_THAT(error_of(one_joint("revolute", "0 0 1", "    <limit lower=\"1\" upper=\"-1\"/>\n")),
             Catch::StartsWith("t.urdf:4:") && Catch::Contains("lower 1 > upper -1"));
  // A merged fixed link cannot hide its own bad data: it is named, at its <inertial>.
  const std::string hidden = urdf(
      "  <link name=\"base\"/><link name=\"l\"><inertial><mass value=\"2\"/></inertial></link>\n"
      "  <link name=\"flange\">\n    <inertial><mass value=\"-2\"/></inertial></link>\n"
      "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"l\"/></joint>\n"
      "  <joint name=\"f\" type=\"fixed\"><parent link=\"l\"/><child link=\"flange\"/></joint>\n");
  CHECK_THAT(error_of(hidden),
             Catch::StartsWith("t.urdf:4:6: error: link 'flange': negative mass"));
  // Too many joints for dynlab.
  std::string long_chain = "  <link name=\"l0\"/>\n";
  for (int i = 1; i <= 17; ++i)
    long_chain += "  <link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" +
                  std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" +
                  std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
                  "\"/></joint>\n";
  CHECK_THAT(error_of(urdf(long_chain)), Catch::Contains("17 links: dynlab handles at most 16"));
}

TEST_CASE("urdf: a finite mass beyond a manipulator's range is refused at its joint", "[urdf][errors]") {
  const std::string heavy = urdf(
      "  <link name=\"base\"/>\n  <link name=\"l\"><inertial><mass value=\"1e300\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n"
      "  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"l\"/></joint>\n");
  CHECK_THAT(error_of(heavy), Catch::StartsWith("t.urdf:4:") && Catch::Contains("link 'l'") &&
                                  Catch::Contains("mass m = 1e+300") && Catch::Contains("physical range"));
}
