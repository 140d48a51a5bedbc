// The animated figures (motion.hpp): each APNG parses back with one frame per sample of its clip,
// the clip's size and delays equal to its time steps; its frames move, and the first and last are
// the renders of the poses the motion starts and ends at (a round trip through the encoder); the
// figures tool writes the animation as PNG and the still as PDF, and refuses bad options with 2.
// Small renders (scale 0.2): about 3 s for everything. The animations the first two tests decode
// are drawn once per ctest run by the fixture figures-animations (cmake/DynlabTestFixtures.cmake)
// and read from its folder by the tests tagged with its name; run alone, a test draws its own.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "dynlab/examples/falling_arm.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/figures/motion.hpp"
#include "dynlab/render3d/apng.hpp"
#include "fixture_folder.hpp"
#include "own_folder.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

namespace {

figures::Context& context() {
  static figures::Context* ctx = new figures::Context(0.2);
  return *ctx;
}

const char* const animations_fixture = "figures-animations";

/// The APNG figures::animate writes for `name` on context(): the fixture's file, or drawn here.
std::vector<unsigned char> animation(const std::string& name) {
  const fs::path shared = test::fixture_folder(animations_fixture);
  if (shared.empty()) return figures::animate(context(), name);
  const std::string bytes = test::file_bytes(shared / (name + ".png"));
  INFO(shared.string() << ": the fixture's setup writes " << name << ".png here");
  REQUIRE(!bytes.empty());
  return {bytes.begin(), bytes.end()};
}

const render3d::Apng& decoded(const std::string& name) {
  static std::map<std::string, render3d::Apng> cache;
  if (!cache.count(name)) cache[name] = render3d::read_apng(animation(name));
  return cache.at(name);
}

/// The test's own folder for what it writes, removed when the test exits.
fs::path out_dir() {
  static const test::OwnFolder dir("dynlab-motion-test");
  return dir.path;
}

}  // namespace

TEST_CASE("an animation parses back: a frame per sample, its size, delays of its time steps",
          "[figures][motion][figures-animations]") {
  for (const std::string& name : figures::animated_figures()) {
    INFO(name);
    const figures::MotionClip clip = figures::motion_clip(context(), name);
    const render3d::RenderOptions view = figures::motion_view(context(), clip);
    const render3d::Apng& apng = decoded(name);
    CHECK(apng.width == view.width);
    CHECK(apng.height == view.height);
    CHECK(apng.plays == 0);
    CHECK(apng.default_image_is_first);  // a viewer without APNG shows the start
    REQUIRE(apng.frames.size() == static_cast<std::size_t>(clip.t.size()));
    REQUIRE(clip.t.size() > 10);
    for (std::size_t i = 0; i < apng.frames.size(); ++i) {
      INFO("frame " << i);
      const render3d::FrameDelay d = apng.frames[i].delay;
      const double want = i + 1 < apng.frames.size()
                              ? clip.t(static_cast<Eigen::Index>(i + 1)) - clip.t(static_cast<Eigen::Index>(i))
                              : figures::motion_hold_s;
      CHECK(std::abs(d.seconds() - want) <= 0.5 / d.den);  // frame_delay's rounding
    }
  }
}

TEST_CASE("the frames move, and the first and last are the poses the motion starts and ends at",
          "[figures][motion][figures-animations]") {
  for (const std::string& name : figures::animated_figures()) {
    INFO(name);
    const figures::MotionClip clip = figures::motion_clip(context(), name);
    const render3d::RenderOptions view = figures::motion_view(context(), clip);
    const render3d::Apng& apng = decoded(name);
    // The start and end by name: jtraj-motion's qz and qr, fdyn-fall's qz and fdyn's last row.
    const Robot& robot = clip.robot->robot();
    const bool jtraj = name == "jtraj-motion";
    const VecX first = *robot.configuration(jtraj ? examples::timed_trajectory().from
                                                  : examples::falling_arm().from);
    const VecX last = jtraj ? *robot.configuration(examples::timed_trajectory().to)
                            : VecX(clip.q.row(clip.q.rows() - 1).transpose());
    CHECK(apng.frames.front().image.rgba() ==
          figures::render_motion_pose(context(), clip, view, first).rgba());
    CHECK(apng.frames.back().image.rgba() ==
          figures::render_motion_pose(context(), clip, view, last).rgba());
    // Consecutive frames differ, but for the slowest steps (jtraj starts and stops with zero
    // velocity and acceleration: its first step moves the tool about 0.1 mm, under a pixel here).
    std::size_t moved = 0;
    for (std::size_t i = 1; i < apng.frames.size(); ++i)
      moved += apng.frames[i].image.rgba() != apng.frames[i - 1].image.rgba();
    INFO(moved << " of " << apng.frames.size() - 1 << " steps change the picture");
    CHECK(moved >= 3 * (apng.frames.size() - 1) / 4);
    const std::size_t mid = apng.frames.size() / 2;
    CHECK(apng.frames[mid].image.rgba() != apng.frames.front().image.rgba());
    CHECK(apng.frames[mid].image.rgba() != apng.frames.back().image.rgba());
  }
}

TEST_CASE("motion_clip refuses a figure that does not move", "[figures][motion]") {
  CHECK_THROWS_AS(figures::motion_clip(context(), "puma-qn"), figures::FigureError);
  CHECK(figures::is_animated("fdyn-fall"));
  CHECK_FALSE(figures::is_animated("jtraj"));
}

TEST_CASE("figures writes an animation as an APNG and its still as PDF, bad options exit 2",
          "[figures][motion]") {
  const fs::path exe = fs::path(DYNLAB_BINARY_DIR) / "bin" / "figures";
  REQUIRE(fs::exists(exe));
  auto run = [&](const std::string& args) {
    const std::string cmd = exe.string() + " --out " + out_dir().string() + " " + args + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  REQUIRE(run("--only fdyn-fall --width 200") == 0);
  std::ifstream in(out_dir() / "fdyn-fall.png", std::ios::binary);
  const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), {}};
  const render3d::Apng apng = render3d::read_apng(bytes);
  CHECK(apng.width == 200);
  CHECK(apng.frames.size() == static_cast<std::size_t>(figures::motion_clip(context(), "fdyn-fall").t.size()));
  REQUIRE(run("--only jtraj-motion --format pdf --width 200") == 0);
  std::ifstream pdf(out_dir() / "jtraj-motion.pdf", std::ios::binary);
  std::string head(5, '\0');
  pdf.read(head.data(), 5);
  CHECK(head == "%PDF-");
  CHECK(run("--only jtraj-motion --format gif") == 2);
  CHECK(run("--only jtraj-motion --width 0") == 2);
  CHECK(run("--only jtraj-motion --dpi 1e9") == 2);
  CHECK(run("--only jtraj-motions") == 2);
}

TEST_CASE("fdyn-fall keeps full friction and ends on or above the floor it draws",
          "[figures][motion]") {
  // The clip is examples::fall on the session robot (Coulomb friction kept), and its ground is
  // the example's floor: no pose of the animation is below what the viewer sees as the floor.
  const examples::FallingArm& e = examples::falling_arm();
  const figures::MotionClip clip = figures::motion_clip(context(), "fdyn-fall");
  REQUIRE(clip.ground_z);
  CHECK(*clip.ground_z == examples::floor_z(*clip.robot, e));
  CHECK(*clip.ground_z < clip.robot->robot().base.p.z());
  CHECK(clip.robot->body(1).Tc_pos_link > 0);  // not nofriction()
  for (Eigen::Index s = 0; s < clip.q.rows(); ++s) {
    INFO("sample " << s << " at t = " << clip.t(s) << " s");
    CHECK(examples::height_above_floor(*clip.robot, clip.q.row(s).transpose()) > -1e-6);
  }
  CHECK(clip.t(clip.t.size() - 1) <= e.duration);
  CHECK(clip.title.find("Coulomb") != std::string::npos);
  CHECK(clip.title.find("floor") != std::string::npos);
}

// The suite's fixture (registered in figures/generator/CMakeLists.txt): hidden, ctest runs it
// before the tests tagged [figures-animations].
TEST_CASE("setup: each animation at the tests' scale, drawn once for the suite", "[.][setup]") {
  const fs::path dir = test::fresh_fixture_folder(animations_fixture);
  for (const std::string& name : figures::animated_figures()) {
    const std::vector<unsigned char> bytes = figures::animate(context(), name);
    test::write_file_atomically(dir / (name + ".png"), std::string(bytes.begin(), bytes.end()));
  }
}
