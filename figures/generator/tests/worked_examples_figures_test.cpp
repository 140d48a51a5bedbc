// The worked examples' figures draw the one definition of each example (dynlab/examples) by
// default, and whatever state a lesson puts into the context instead: read back from the text of
// the figure written as PDF.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "dynlab/dynamics/force_ellipsoid.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/course_secret.hpp"
#include "dynlab/examples/force_ellipse.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/angle_format.hpp"
#include "dynlab/plot2d/ticks.hpp"
#include "own_folder.hpp"
#include "shell_output.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

namespace {

/// The test's own folder for what it writes, removed when the test exits.
fs::path folder() {
  static const test::OwnFolder dir("dynlab-figures-examples");
  return dir.path;
}

/// The figure's text (pdftotext of its PDF), every space and line break removed.
std::string figure_text(figures::Context& ctx, const std::string& name) {
  const fs::path pdf = figures::generate(ctx, name, folder(), plot2d::Format::pdf);
  const std::string out = dynlab::test::shell_output("pdftotext " + pdf.string() + " -");
  std::string squeezed;
  for (char c : out)
    if (c != ' ' && c != '\n' && c != '\f') squeezed += c;
  return squeezed;
}

std::string num(double value, const char* format) {
  return plot2d::format_number(value, format);
}

figures::Context& fresh_context() {
  static figures::Context* ctx = nullptr;
  delete ctx;
  ctx = new figures::Context(0.3);
  return *ctx;
}

}  // namespace

TEST_CASE("a new context draws the worked examples as defined", "[figures][examples]") {
  figures::Context& ctx = fresh_context();
  const figures::FigureState& s = ctx.state();
  CHECK(s.statics.l1 == examples::statics_arm().l1);
  CHECK(s.statics.l2 == examples::statics_arm().l2);
  CHECK(s.statics.load_mass == examples::statics_arm().load_mass);
  CHECK(s.statics.g == examples::statics_arm().g);
  CHECK(s.statics.theta == examples::statics_arm().theta);
  CHECK(s.box.mass == examples::box().mass);
  CHECK(s.box.size == examples::box().size);
  CHECK(s.rotating_body.body.omega == examples::rotating_body().body.omega);
  CHECK(s.rotating_body.body.omegadot == examples::rotating_body().body.omegadot);
  CHECK(s.rotating_body.point.position == examples::rotating_body().point.position);

  // What the figures print is the example's: the lecture's 98 N and its torques, with g = 9.8.
  const examples::StaticsArm& arm = examples::statics_arm();
  const std::string statics = figure_text(ctx, "two-link-statics");
  INFO(statics);
  CHECK(statics.find("F=" + num(-arm.tip_force()(1), "%.1f") + "N") != std::string::npos);
  CHECK(statics.find("98.0N") != std::string::npos);  // the lecture's tip force, not 98.1
  CHECK(statics.find("=" + num(arm.torques()(0), "%.1f") + "N·m") != std::string::npos);
  CHECK(statics.find("−196.0N·m") != std::string::npos);
  CHECK(statics.find("g=9.8m/s²") != std::string::npos);

  const examples::RotatingBody& body = examples::rotating_body();
  const std::string rigid = figure_text(ctx, "rigid-body");
  INFO(rigid);
  CHECK(rigid.find("ω=" + num(body.body.omega.z(), "%g") + "rad/s") != std::string::npos);
  CHECK(rigid.find("ω̇=" + num(body.body.omegadot.z(), "%g") + "rad/s²") != std::string::npos);
  const PointAccelerationTerms t = point_acceleration(body.body, body.point);
  CHECK(rigid.find("=" + num(t.total.norm(), "%.2f") + "m/s²") != std::string::npos);

  const examples::SolidBox& box = examples::box();
  const std::string solid = figure_text(ctx, "box-inertia");
  INFO(solid);
  CHECK(solid.find("Solidbox" + num(box.mass, "%g") + "kg," + num(box.size.x(), "%g") + "×" +
                   num(box.size.y(), "%g") + "×" + num(box.size.z(), "%g") + "m") !=
        std::string::npos);
  CHECK(solid.find("=" + num(box.mass_properties().I_com(0, 0), "%.4f") + ",") !=
        std::string::npos);
}

TEST_CASE("a figure draws the state put into its context", "[figures][examples]") {
  figures::Context& ctx = fresh_context();
  ctx.state().statics.theta = Eigen::Vector2d(0.5, 0.5);
  ctx.state().statics.load_mass = 4;
  const Eigen::Vector2d tau = planar_2r_statics(1, 1, 0.5, 0.5, Eigen::Vector2d(0, -4 * 9.8));
  const std::string statics = figure_text(ctx, "two-link-statics");
  INFO(statics);
  CHECK(statics.find("holding4kgatθ1=28.6°,θ2=28.6°") != std::string::npos);  // 0.5 rad, in degrees as the workbook's text
  CHECK(statics.find("τ1=" + num(tau(0), "%.1f") + "N·m") != std::string::npos);
  CHECK(statics.find("τ2=" + num(tau(1), "%.1f") + "N·m") != std::string::npos);
  CHECK(statics.find("−196.0") == std::string::npos);

  ctx.state().rotating_body.body.omega = Vec3(0, 0, 3);
  const std::string rigid = figure_text(ctx, "rigid-body");
  INFO(rigid);
  CHECK(rigid.find("ω=3rad/s") != std::string::npos);

  ctx.state().box.mass = 8;
  const std::string solid = figure_text(ctx, "box-inertia");
  INFO(solid);
  CHECK(solid.find("Solidbox8kg") != std::string::npos);
}

TEST_CASE("the toolbox session's figures draw the session's robot, pose and payload",
          "[figures][examples]") {
  figures::Context& ctx = fresh_context();
  const examples::ToolboxSession& session = examples::toolbox_session();
  // As defined: the lecture's session on the Puma at qn.
  CHECK(figure_text(ctx, "inertia-qn").find("M(qn),Puma560") != std::string::npos);
  const std::string payload = figure_text(ctx, "payload-effect");
  CHECK(payload.find("payload(" + num(session.payload_mass, "%g") + ",[0" + "0" +
                     num(session.payload_offset.z(), "%g") + "])") != std::string::npos);
  CHECK(figure_text(ctx, "coriolis-qn").find("q̇=[001000]rad/s") != std::string::npos);
  CHECK(figure_text(ctx, "jtraj").find("jtraj(qz,qr,10)") != std::string::npos);

  // A lesson's state: the twolink arm at its qz, another payload, five steps.
  ctx.state().robot = std::make_shared<const Model>(load_robot("twolink").robot);
  ctx.state().q = Eigen::Vector2d(0, 0);
  ctx.state().q_label = "q<sub>z</sub>";
  ctx.state().session.payload_mass = 5;
  CHECK(figure_text(ctx, "inertia-qn").find("M(qz),twolink") != std::string::npos);
  CHECK(figure_text(ctx, "payload-effect").find("payload(5,") != std::string::npos);
  CHECK(figure_text(ctx, "coriolis-qn").find("q̇=[01]rad/s") != std::string::npos);
}

TEST_CASE("ne-vs-lagrange draws the motion put into its context", "[figures][examples]") {
  figures::Context& ctx = fresh_context();
  CHECK(figure_text(ctx, "ne-vs-lagrange").find("alongarandomjtraj(2s),Puma560") !=
        std::string::npos);
  const Model twolink(load_robot("twolink").robot);
  ctx.state().robot = std::make_shared<const Model>(twolink);
  figures::FigureState::Motion m;
  m.t = Eigen::Vector3d(0, 0.5, 1);
  m.q = MatX::Zero(3, 2);
  m.qd = MatX::Ones(3, 2);
  m.qdd = MatX::Ones(3, 2);
  m.label = "a test motion";
  ctx.state().motion = m;
  const std::string text = figure_text(ctx, "ne-vs-lagrange");
  INFO(text);
  CHECK(text.find("alongatestmotion,twolink") != std::string::npos);
  CHECK(text.find("joint1") != std::string::npos);
  CHECK(text.find("joint3") == std::string::npos);  // a two-joint arm
}

TEST_CASE("ne-vs-lagrange draws a student's own two-link arm when the examples are the student's",
          "[figures][examples][student]") {
  const examples::Examples own = examples::student_examples(examples::development_secret, "s1234567");
  examples::select_examples(own);
  const std::string text = figure_text(fresh_context(), "ne-vs-lagrange");
  examples::select_examples(examples::lecture_examples());
  INFO(text);
  CHECK(text.find("alongarandomjtraj(2s),yourowntwo-linkarm") != std::string::npos);
  CHECK(text.find("Puma") == std::string::npos);
  CHECK(text.find("joint2") != std::string::npos);
  CHECK(text.find("joint3") == std::string::npos);  // two joints
  // The lecture's examples: the generator's audit on the Puma, as before.
  CHECK(figure_text(fresh_context(), "ne-vs-lagrange").find("alongarandomjtraj(2s),Puma560") != std::string::npos);
}

// The figures of the timed trajectory and of the force ellipse name what lib computes for them.
TEST_CASE("torque-terms names lib's peak, its joint and its term", "[figures][torque-terms]") {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const Model puma(load_robot(e.robot).robot);
  const PeakTorque peak = peak_torque(
      torque_terms(puma, jtraj(*puma.robot().configuration(e.from),
                               *puma.robot().configuration(e.to), e.times(e.duration))));
  const std::string text = figure_text(fresh_context(), "torque-terms");
  INFO(text);
  CHECK(text.find("joint" + std::to_string(peak.joint + 1) + ":thepeak," +
                  plot2d::format_number(peak.tau, "%.2f")) != std::string::npos);
  REQUIRE(peak.term == TorqueTerm::gravity);  // the default motion's (lib's torque_terms_test)
  CHECK(text.find("mostlyG(q)") != std::string::npos);
  CHECK(text.find(plot2d::format_number(e.duration, "%g") + "s") != std::string::npos);
  CHECK(text.find("peak") != std::string::npos);
}

TEST_CASE("force-ellipse names lib's semi-axes at the example's pose", "[figures][force-ellipse]") {
  const examples::ForceEllipseArm& arm = examples::force_ellipse_arm();
  const ForceEllipse2 e = planar_2r_force_ellipse(arm.l1, arm.l2, arm.theta);
  const std::string text = figure_text(fresh_context(), "force-ellipse");
  INFO(text);
  CHECK(text.find("strongest:" + plot2d::format_number(e.semi_axes(0), "%.2f") + "N") !=
        std::string::npos);
  CHECK(text.find("weakest:" + plot2d::format_number(e.semi_axes(1), "%.2f") + "N") !=
        std::string::npos);
}

TEST_CASE("the 3D pose captions print the model's named configurations, multiples of π as π/2",
          "[figures][captions]") {
  figures::Context& ctx = fresh_context();
  const Robot puma = load_robot(examples::toolbox_session().robot).robot;
  REQUIRE(puma.configurations.size() >= 4);
  for (const NamedConfiguration& c : puma.configurations) {
    INFO(c.name);
    const fs::path pdf = figures::generate(ctx, "puma-" + c.name, folder(), plot2d::Format::pdf);
    std::string text;
    FILE* p = popen(("pdftotext -raw " + pdf.string() + " -").c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    pclose(p);
    CHECK(text.find(puma.display_name() + " at") != std::string::npos);
    // The pose in words is the model file's title of that configuration.
    REQUIRE_FALSE(c.title.empty());
    CHECK(text.find("(" + c.title + ")") != std::string::npos);
    // The bracket after "=": each entry parses back to the model file's angle.
    const std::size_t open = text.find("= ["), close = text.find(']', open);
    REQUIRE(open != std::string::npos);
    REQUIRE(close != std::string::npos);
    std::vector<std::string> entries;
    std::string entry;
    for (char ch : text.substr(open + 3, close - open - 3) + " ") {
      if (ch == ' ') {
        if (!entry.empty()) entries.push_back(entry);
        entry.clear();
      } else {
        entry += ch;
      }
    }
    REQUIRE(entries.size() == static_cast<std::size_t>(c.q.size()));
    for (std::size_t k = 0; k < entries.size(); ++k) {
      INFO(entries[k]);
      const auto angle = plot2d::parse_angle(entries[k]);
      REQUIRE(angle);
      CHECK(std::abs(*angle - c.q(static_cast<Eigen::Index>(k))) <= 1e-12);
      CHECK(entries[k].find("1.5708") == std::string::npos);
    }
  }
}

TEST_CASE("no room types a pose's words: the captions print the model file's configuration titles",
          "[figures][captions]") {
  std::vector<std::string> words;
  for (const std::string& name : shipped_models())
    for (const NamedConfiguration& c : load_robot(name).robot.configurations)
      if (!c.title.empty()) words.push_back(c.title);
  REQUIRE(words.size() >= 4);
  const fs::path root(DYNLAB_SOURCE_DIR);
  std::string report;
  int files = 0;
  for (const char* dir : {"figures/generator/src", "workbook/src", "workbook/src/chapters", "lessons"})
    for (const auto& entry : fs::directory_iterator(root / dir)) {
      if (entry.path().extension() != ".cpp" && entry.path().extension() != ".hpp") continue;
      ++files;
      std::ifstream in(entry.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (const std::string& w : words)
        if (text.find("\"" + w + "\"") != std::string::npos)
          report += entry.path().lexically_relative(root).string() + ": \"" + w + "\"\n";
    }
  REQUIRE(files >= 30);
  INFO("a pose's words typed into a room (read the model's NamedConfiguration::title):\n" << report);
  CHECK(report.empty());
}

TEST_CASE("captions write the poses as q_n (set as qₙ, as the figures do) and the robot by its title",
          "[figures][captions]") {
  const std::regex bare_pose(R"((^|[^A-Za-z_])q[zrns]([^A-Za-z_]|$))");
  const std::string title = load_robot(examples::toolbox_session().robot).robot.display_name();
  for (const figures::FigureSpec& spec : figures::registry()) {
    INFO(spec.name << ": " << spec.caption);
    CHECK_FALSE(std::regex_search(spec.caption, bare_pose));
    if (spec.name.rfind("puma-", 0) == 0) CHECK(spec.caption.find(title) != std::string::npos);
  }
  CHECK(figures::find("puma-qn").caption == "The " + title + " at q_n");
  CHECK(std::regex_search(std::string("The Puma 560 at qn"), bare_pose));
}
