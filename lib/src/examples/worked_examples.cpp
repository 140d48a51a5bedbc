// The worked examples' one definition (see the header for who reads them).
#include "dynlab/examples/worked_examples.hpp"

#include <cmath>

#include "dynlab/dynamics/statics.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::examples {

const char* to_string(Source source) {
  switch (source) {
    case Source::lecture:
      return "the lecture's";
    case Source::toolbox:
      return "the Robotics Toolbox's";
    case Source::ours:
      return "the courseware's choice";
    case Source::student:
      return "this student's own";
  }
  return "the courseware's choice";
}

static RotatingBody lecture_rotating_body() {
  return [] {
    RotatingBody e;
    e.rpy = Vec3(0, 0, M_PI / 6);  // the arm 30° round from {A}'s x axis
    e.body.R = rpy_to_matrix(e.rpy);
    e.body.omega = Vec3(0, 0, 2);
    e.body.omegadot = Vec3(0, 0, 1);
    e.body.vdot = Vec3(0.3, 0, 0);  // the cart
    e.point.position = Vec3(0.5, 0, 0);
    e.wheel_omega = Vec3(3, 0, 0);
    e.wheel_omegadot = Vec3(0.5, 0, 0);
    e.provenance = {Source::ours, "the lecture gives the formulas without numbers"};
    return e;
  }();
}

MassProperties SolidBox::mass_properties() const {
  return solid_box(mass, size.x(), size.y(), size.z());
}

static SolidBox lecture_box() {
  return [] {
    SolidBox e;
    e.mass = 12;
    e.size = Vec3(0.4, 0.2, 0.1);
    e.about = -e.size / 2;  // a corner: Craig's box-about-its-corner formulas apply
    e.rpy = Vec3(0, 0, M_PI / 6);
    e.provenance = {Source::ours, "the lecture defines the integrals without a numeric body"};
    return e;
  }();
}

Eigen::Vector2d StaticsArm::tip_force() const {
  return Eigen::Vector2d(0, -load_mass * g);
}

Eigen::Vector2d StaticsArm::torques() const {
  return planar_2r_statics(l1, l2, theta(0), theta(1), tip_force());
}

static StaticsArm lecture_statics_arm() {
  return [] {
    StaticsArm e;
    e.l1 = 1;
    e.l2 = 1;
    e.link_mass = 1;
    e.arm = {Source::ours,
             "the lecture leaves the lengths symbolic; the Robotics Toolbox's mdl_twolink"};
    e.load_mass = 10;
    e.g = 9.8;  // 10 kg × 9.8 m/s² = the lecture's 98 N
    e.theta = Eigen::Vector2d::Zero();
    e.load = {Source::lecture,
              "the weight at the tip of the stretched arm; g makes m g the lecture's tip force"};
    return e;
  }();
}

static ToolboxSession lecture_toolbox_session() {
  return [] {
    ToolboxSession e;
    e.robot = "puma560";
    e.configuration = "qn";
    e.jtraj_from = "qz";
    e.jtraj_to = "qr";
    e.jtraj_steps = 10;
    e.coriolis_joint = 2;  // qd = [0 0 1 0 0 0]
    e.payload_mass = 2.5;
    e.payload_offset = Vec3(0, 0, 0.1);
    e.provenance = {Source::lecture, "the lecture's Robotics Toolbox session on mdl_puma560"};
    return e;
  }();
}

Robot StaticsArm::robot() const {
  Robot arm;
  arm.name = "statics-arm";
  for (const double length : {l1, l2}) {
    Link link;
    link.name = "link" + std::to_string(arm.links.size() + 1);
    link.dh.a = length;
    link.dyn.m = link_mass;
    link.dyn.r = Vec3(-length / 2, 0, 0);  // mdl_twolink: a point mass at the link's middle
    arm.links.push_back(link);
  }
  arm.gravity = Vec3(0, g, 0);  // the base's upward acceleration: −y pulls
  return arm;
}

Robot NewtonEulerArm::robot() const {
  Robot arm;
  arm.name = "planar3";
  for (int i = 0; i < 3; ++i) {
    Link link;
    link.name = "link" + std::to_string(i + 1);
    link.dh.a = lengths(i);
    link.dyn.m = masses(i);
    link.dyn.r = Vec3(-lengths(i) / 2, 0, 0);  // the rod's middle, in its distal DH frame
    link.dyn.I = thin_rod(masses(i), lengths(i), Axis::x).I_com;
    arm.links.push_back(link);
  }
  arm.gravity = Vec3(0, g, 0);  // the base's upward acceleration: −y pulls
  return arm;
}

static NewtonEulerArm lecture_newton_euler_arm() {
  return [] {
    NewtonEulerArm e;
    e.lengths = Vec3(0.5, 0.4, 0.3);
    e.masses = Vec3(4, 3, 2);
    e.g = 9.81;
    e.q = Vec3(0.3, 0.6, -0.4);
    e.qd = Vec3(1.0, 0.5, -0.5);
    e.qdd = Vec3(0.5, 1.0, 0.0);
    e.provenance = {Source::ours, "the lecture draws the recursion without numbers; a small arm that moves every joint"};
    return e;
  }();
}

static LagrangeArm lecture_lagrange_arm() {
  LagrangeArm e;
  e.parameters = planar_2r_parameters(Model(load_robot("twolink").robot));
  e.provenance = {Source::toolbox, "the Robotics Toolbox's mdl_twolink, read by lib's planar_2r_parameters"};
  return e;
}

namespace {

Examples& selection() {
  static Examples selected = lecture_examples();
  return selected;
}

}  // namespace

const Examples& lecture_examples() {
  static const Examples lecture{lecture_rotating_body(), lecture_box(), lecture_statics_arm(),
                                lecture_toolbox_session(), lecture_newton_euler_arm(), lecture_lagrange_arm(), ""};
  return lecture;
}

const Examples& selected_examples() { return selection(); }

void select_examples(const Examples& examples) { selection() = examples; }

const RotatingBody& rotating_body() { return selection().rotating_body; }
const SolidBox& box() { return selection().box; }
const StaticsArm& statics_arm() { return selection().statics_arm; }
const ToolboxSession& toolbox_session() { return selection().toolbox_session; }
const NewtonEulerArm& newton_euler_arm() { return selection().newton_euler_arm; }
const LagrangeArm& lagrange_arm() { return selection().lagrange_arm; }

}  // namespace dynlab::examples
