// The worked examples: the lecture's numbers where the lecture gives them, each example consistent
// with itself and with the shipped model it stands for, and every provenance said.
#include "dynlab/examples/worked_examples.hpp"

#include <cmath>

#include "test_support.hpp"

using namespace dynlab;
using dynlab::test::Tolerance;

TEST_CASE("the statics arm gives the lecture's 98 N and -98(l1 + l2), -98 l2", "[examples]") {
  const examples::StaticsArm& arm = examples::statics_arm();
  CHECK(arm.load.source == examples::Source::lecture);
  CHECK(arm.arm.source == examples::Source::ours);  // the lecture leaves l1, l2 symbolic
  CHECK(arm.load_mass == 10);
  CHECK(arm.g == 9.8);
  CHECK_CLOSE(arm.tip_force(), Eigen::Vector2d(0, -98), (Tolerance{1e-12, 1e-12}));
  CHECK_CLOSE(arm.theta, Eigen::Vector2d::Zero(), (Tolerance{0, 0}));
  CHECK_CLOSE(arm.torques(), Eigen::Vector2d(-98 * (arm.l1 + arm.l2), -98 * arm.l2),
              (Tolerance{1e-12, 1e-12}));
}

TEST_CASE("the statics arm's lengths and link masses are the twolink model's", "[examples]") {
  const examples::StaticsArm& arm = examples::statics_arm();
  const Robot& twolink = test::robot("twolink");
  REQUIRE(twolink.n() == 2);
  CHECK(twolink.links[0].dh.a == arm.l1);
  CHECK(twolink.links[1].dh.a == arm.l2);
  CHECK(twolink.links[0].dyn.m == arm.link_mass);
  CHECK(twolink.links[1].dyn.m == arm.link_mass);
}

TEST_CASE("the rotating body: R is its roll-pitch-yaw, Q is fixed in the body", "[examples]") {
  const examples::RotatingBody& e = examples::rotating_body();
  CHECK_CLOSE(e.body.R, rpy_to_matrix(e.rpy), (Tolerance{1e-15, 0}));
  CHECK(e.point.velocity.isZero(0));
  CHECK(e.point.acceleration.isZero(0));
  CHECK(e.body.omega.norm() > 0);  // a rotating body, or the example shows nothing
  CHECK(e.body.omegadot.norm() > 0);
  CHECK(e.provenance.source == examples::Source::ours);
  CHECK_FALSE(e.provenance.note.empty());
}

TEST_CASE("the box: its corner, and lib's closed form for it", "[examples]") {
  const examples::SolidBox& b = examples::box();
  CHECK_CLOSE(b.about.cwiseAbs(), b.size / 2, (Tolerance{1e-15, 0}));
  const MassProperties p = b.mass_properties();
  CHECK(p.mass == b.mass);
  const double a = b.size.x(), w = b.size.y(), c = b.size.z();
  CHECK_CLOSE(p.I_com.diagonal(), Vec3(w * w + c * c, a * a + c * c, a * a + w * w) * b.mass / 12,
              (Tolerance{1e-15, 1e-12}));
  CHECK(b.provenance.source == examples::Source::ours);
}

TEST_CASE("each source reads as a phrase", "[examples]") {
  CHECK(std::string(examples::to_string(examples::Source::lecture)) == "the lecture's");
  CHECK(std::string(examples::to_string(examples::Source::toolbox)) == "the Robotics Toolbox's");
  CHECK(std::string(examples::to_string(examples::Source::ours)) == "the courseware's choice");
}

TEST_CASE("the toolbox session names poses and a joint the Puma model has", "[examples]") {
  const examples::ToolboxSession& s = examples::toolbox_session();
  const Robot& robot = test::robot(s.robot);
  for (const std::string& name : {s.configuration, s.jtraj_from, s.jtraj_to}) {
    INFO(name);
    CHECK(robot.configuration(name) != nullptr);
  }
  CHECK(s.coriolis_joint >= 0);
  CHECK(s.coriolis_joint < robot.n());
  CHECK(s.jtraj_steps >= 2);
  CHECK(s.payload_mass == 2.5);  // the lecture's p560.payload(2.5, [0 0 0.1])
  CHECK_CLOSE(s.payload_offset, Vec3(0, 0, 0.1), (Tolerance{0, 0}));
  CHECK(s.provenance.source == examples::Source::lecture);
}
