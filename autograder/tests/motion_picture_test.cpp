// The report's pictures of issues 18 and 20: a trajectory case's motion as an animated PNG whose
// frames and delays are the case's times, every 3D picture rendered once per content (students
// sharing a path or a pose share the render, also across the batch's forked graders), and the
// side view with the sentence why where the 3D renderer is off.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/motion_picture.hpp"
#include "dynlab/grader/render_cache.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/grader/robot_picture.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/util/eigen_json.hpp"
#if DYNLAB_TESTS_HAVE_RENDER3D
#include "dynlab/render3d/apng.hpp"
#endif

using namespace dynlab;
using namespace dynlab::grader;

namespace {

/// The visible trajectory-torques cases as a grading's results: every case passed.
GradeResult trajectory_grading() {
  const CaseSet set = read_cases(toolchain().cases_dir + "/trajectory-torques/visible.xml");
  GradeResult g;
  g.title = "Torques along a trajectory";
  g.assignment = set.assignment;
  for (const Case& k : set.cases) {
    CaseResult c;
    c.id = k.id;
    c.function = k.function;
    c.set = set.set;
    c.inputs = k.inputs;
    c.passed = true;
    c.score = c.max_score = k.weight;
    g.cases.push_back(c);
  }
  return g;
}

/// The case of the grading with that function and id.
CaseResult the_case(const GradeResult& g, const std::string& function, const std::string& id) {
  for (const CaseResult& c : g.cases)
    if (c.function == function && c.id == id) return c;
  FAIL("no case " << function << ": " << id);
  return {};
}

/// The bytes of the first PNG data URI in html (empty when there is none).
std::vector<unsigned char> first_png(const std::string& html) {
  const std::string start = "data:image/png;base64,";
  const auto at = html.find(start);
  if (at == std::string::npos) return {};
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int count = 0;
  for (std::size_t k = at + start.size(); k < html.size() && digits.find(html[k]) != std::string::npos; ++k) {
    bits = (bits << 6) | static_cast<unsigned>(digits.find(html[k]));
    if ((count += 6) >= 8) out.push_back(static_cast<unsigned char>((bits >> (count -= 8)) & 0xFF));
  }
  return out;
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

/// DYNLAB_RENDER3D=off while it lives, the previous setting back after.
struct RendererOff {
  RendererOff() {
    if (const char* v = std::getenv("DYNLAB_RENDER3D")) before = v, had = true;
    ::setenv("DYNLAB_RENDER3D", "off", 1);
  }
  ~RendererOff() {
    if (had)
      ::setenv("DYNLAB_RENDER3D", before.c_str(), 1);
    else
      ::unsetenv("DYNLAB_RENDER3D");
  }
  std::string before;
  bool had = false;
};

}  // namespace

TEST_CASE("the motion's frames: every sample when few, else a stride and always the last", "[report][motion]") {
  CHECK(motion_samples(11, 26) == std::vector<Eigen::Index>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const std::vector<Eigen::Index> of_51 = motion_samples(51, 26);
  CHECK(of_51.size() == 26);
  CHECK(of_51[1] == 2);
  CHECK(of_51.back() == 50);
  const std::vector<Eigen::Index> of_52 = motion_samples(52, 26);  // stride 3: 0, 3, ..., 48, then 51
  CHECK(of_52.size() == 18);
  CHECK(of_52[of_52.size() - 2] == 48);
  CHECK(of_52.back() == 51);
  CHECK(motion_samples(1, 26) == std::vector<Eigen::Index>{0});
}

#if DYNLAB_TESTS_HAVE_RENDER3D
TEST_CASE("the trajectory-torques report holds the motion as an APNG timed by the case's t", "[report][motion]") {
  if (!render3d_available()) return;  // the side view: tested below
  const GradeResult g = trajectory_grading();
  const std::string html = html_report(g);
  // The two visible motions with a robot (the peak cases over 0.5 s and 2 s); jtraj_seconds has none.
  CHECK(occurrences(html, "(animated)") == 2);
  const CaseResult c = the_case(g, "peak_torque", "puma560-qz-qr-0.5s");
  const std::string picture = motion_picture(c);
  REQUIRE_THAT(html, Catch::Contains(picture));
  const render3d::Apng apng = render3d::read_apng(first_png(picture));
  const VecX t = vector_from_json<VecX>(c.inputs["t"], "t");
  const std::vector<Eigen::Index> rows = motion_samples(t.size());
  REQUIRE(t.size() == 51);
  CHECK(apng.width == motion_width);
  CHECK(apng.height == motion_height);
  CHECK(apng.plays == 0);
  CHECK(apng.default_image_is_first);
  REQUIRE(apng.frames.size() == rows.size());
  REQUIRE(apng.frames.size() == 26);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double shown = k + 1 < rows.size() ? t(rows[k + 1]) - t(rows[k]) : motion_hold_s;
    const render3d::FrameDelay d = apng.frames[k].delay;
    INFO("frame " << k << ": " << d.num << "/" << d.den << " s, the case's step " << shown << " s");
    CHECK(std::abs(d.seconds() - shown) <= 0.5 / d.den + 1e-12);
  }
  CHECK(apng.frames.front().image.rgba() != apng.frames.back().image.rgba());  // the arm moved
}

TEST_CASE("students on the same path share one render of it, another path is rendered anew", "[report][motion]") {
  if (!render3d_available()) return;
  GradeResult g = trajectory_grading();
  for (CaseResult& c : g.cases)  // a path no other test draws, so the counts start from nothing
    if (c.inputs.contains("q1")) c.inputs["q1"][0] = 0.25;
  const long before = render_counts().renders;
  html_report(g);  // the first student
  CHECK(render_counts().renders - before == 2);  // the two motions
  html_report(g);  // the second, on the same path
  CHECK(render_counts().renders - before == 2);
  for (CaseResult& c : g.cases)  // an own variant: another q1
    if (c.inputs.contains("q1")) c.inputs["q1"][0] = -0.25;
  html_report(g);
  CHECK(render_counts().renders - before == 4);
}

TEST_CASE("a failed case's pose is rendered once for every student with the same picture", "[report][picture]") {
  if (!render3d_available()) return;
  CaseResult c;
  c.id = "puma560-cache";
  c.function = "rne";
  c.inputs = {{"robot", "puma560"}, {"q", {0.125, 0.7853981633974483, 3.141592653589793, 0, 0.7853981633974483, 0}}};
  c.expected = {{"tau", {1, 2, 3, 4, 5, 6}}};
  c.actual = {{"tau", {1, 2, 3, 4, 5, 7}}};
  const long before = render_counts().renders;
  const std::string first = robot_picture(c);
  CHECK(render_counts().renders - before == 1);
  CHECK(robot_picture(c) == first);
  CHECK(render_counts().renders - before == 1);
  c.inputs["q"][0] = -0.125;  // another pose
  robot_picture(c);
  CHECK(render_counts().renders - before == 2);
}
#endif

TEST_CASE("the batch's forked graders share a picture through the folder, by its key", "[report][picture]") {
  const ScratchDir folder("dynlab-test-pictures");
  set_shared_render_folder(folder.path);
  const std::string key = "test|" + std::to_string(::getpid());
  const long inherited = render_counts().renders;  // the child starts from this process's counts
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // a grading process: renders the picture once (no OSMesa here: bytes will do)
    const std::vector<unsigned char> bytes = cached_render(key, [] { return std::vector<unsigned char>{1, 2, 3}; });
    ::_exit(bytes == std::vector<unsigned char>{1, 2, 3} && render_counts().renders == inherited + 1 ? 0 : 1);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  const RenderCounts before = render_counts();
  bool rendered = false;
  const auto again = [&] {
    rendered = true;
    return std::vector<unsigned char>{9};
  };
  CHECK(cached_render(key, again) == std::vector<unsigned char>{1, 2, 3});  // the child's
  CHECK_FALSE(rendered);
  CHECK(render_counts().renders == before.renders);
  CHECK(render_counts().reused == before.reused + 1);
  CHECK(cached_render(key + "|other", again) == std::vector<unsigned char>{9});  // another key renders
  CHECK(rendered);
  set_shared_render_folder("");
}

TEST_CASE("without the 3D renderer the motion is a side view, with the sentence why", "[report][motion]") {
  const RendererOff off;
  const GradeResult g = trajectory_grading();
  const std::string picture = motion_picture(the_case(g, "peak_torque", "puma560-qz-qr-2s"));
  CHECK_THAT(picture, Catch::Contains("A 2D side view (x–z plane) of the motion"));
  CHECK_THAT(picture, Catch::Contains("the 3D renderer (OSMesa) is not available where this was graded"));
  const std::vector<unsigned char> png = first_png(picture);
  REQUIRE(png.size() > 1000);
  CHECK(std::string(png.begin() + 1, png.begin() + 4) == "PNG");
  CHECK_THAT(html_report(g), Catch::Contains(picture));
  CHECK(motion_picture(the_case(g, "jtraj_seconds", "puma560-qz-qr-2s")).empty());  // no robot: no motion
}
