// lesson-trajectory-torques: the toolbox session's qz -> qr with a clock, τ split by term, the
// peak named, and the duration sweep. The numbers are compared with lib's, computed here.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "lesson_figures.hpp"
#include "lesson_runs.hpp"

using dynlab::test::json_of;
using dynlab::test::run;
using dynlab::test::text_of;
using nlohmann::json;
using namespace dynlab;

namespace {

TorqueTerms lib_terms(double duration) {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const Model m(load_robot(e.robot).robot);
  return torque_terms(m, jtraj(*m.robot().configuration(e.from), *m.robot().configuration(e.to),
                               e.times(duration)));
}

}  // namespace

TEST_CASE("lesson-trajectory-torques: the terms and the peak are lib's", "[lessons][trajectory]") {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const json j = json_of("lesson-trajectory-torques");
  const TorqueTerms terms = lib_terms(e.duration);
  const PeakTorque peak = peak_torque(terms);
  REQUIRE(j["tau"].size() == static_cast<std::size_t>(e.samples));
  for (Eigen::Index k = 0; k < terms.total.rows(); k += 7)
    for (Eigen::Index i = 0; i < terms.total.cols(); ++i) {
      CHECK(j["tau"][k][i].get<double>() == Approx(terms.total(k, i)).margin(1e-9));
      CHECK(j["terms"]["gravity"][k][i].get<double>() == Approx(terms.gravity(k, i)).margin(1e-9));
    }
  CHECK(j["rne_difference"].get<double>() < 1e-9);
  CHECK(j["peak"]["joint"].get<int>() == peak.joint + 1);
  CHECK(j["peak"]["tau"].get<double>() == Approx(peak.tau).margin(1e-9));
  CHECK(j["peak"]["term"].get<std::string>() == torque_term_name(peak.term));
  const std::string text = text_of("lesson-trajectory-torques");
  CHECK_THAT(text, Catch::Contains(format_number(peak.tau)) && Catch::Contains("The peak torque") &&
                       Catch::Contains("Try this"));
}

TEST_CASE("lesson-trajectory-torques: a shorter motion moves the peak to the inertial term",
          "[lessons][trajectory]") {
  const json j = json_of("lesson-trajectory-torques", "--durations 0.25,4");
  REQUIRE(j["sweep"].size() == 2);
  const json& fast = j["sweep"][0];
  const json& slow = j["sweep"][1];
  CHECK(fast["peak"]["term"] == "inertial");
  CHECK(slow["peak"]["term"] == "gravity");
  // 16 times the duration, 1/256 of M q̈; the same G.
  CHECK(slow["max_abs"]["inertial"].get<double>() ==
        Approx(fast["max_abs"]["inertial"].get<double>() / 256).epsilon(1e-9));
  CHECK(slow["max_abs"]["gravity"].get<double>() ==
        Approx(fast["max_abs"]["gravity"].get<double>()).epsilon(1e-9));
  const json quick = json_of("lesson-trajectory-torques", "--duration 0.25");
  CHECK(quick["peak"]["tau"].get<double>() ==
        Approx(peak_torque(lib_terms(0.25)).tau).margin(1e-9));
}

TEST_CASE("lesson-trajectory-torques: --help, and bad input gives exit code 2",
          "[lessons][trajectory][errors]") {
  const auto help = run("lesson-trajectory-torques", "--help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--duration") && Catch::Contains("--durations"));
  CHECK(run("lesson-trajectory-torques", "--version").exit_code == 0);
  for (const char* bad : {"--duration 0", "--duration nan", "--durations 1,-2", "--from qx",
                          "--to 1,2", "--samples 1", "--robot nosuch"}) {
    INFO(bad);
    const auto r = run("lesson-trajectory-torques", bad);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error"));
  }
}


TEST_CASE("lesson-trajectory-torques --figures writes the motion animated, only for the lecture's motion",
          "[lessons][trajectory][figures][lesson-figures]") {
  // The one run that proves a lesson writes an animation: 51 frames at 1024 x 768, about 9 s of
  // CPU (the animation's own checks run small, in figures/generator/tests/motion_test.cpp); the
  // fixture lesson-figures makes it once per ctest run.
  const dynlab::test::FiguresRun& r = dynlab::test::lesson_default_figures("lesson-trajectory-torques");
  REQUIRE(r.exit_code == 0);
  const std::string png = dynlab::test::png_of(r, "jtraj-motion");  // exit code 0
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(png.find("acTL") != std::string::npos);  // animated: the frame count chunk and frames
  CHECK(png.find("fdAT") != std::string::npos);
  for (const char* file : {"jtraj-motion.svg", "torque-terms.png", "torque-terms.svg"})
    CHECK(std::ifstream(r.folder / file).good());
  const std::string dir = "/tmp/dynlab-lesson-trajectory-figures-" + std::to_string(::getpid());
  const auto other = run("lesson-trajectory-torques", "--duration 1 --figures " + dir);
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Catch::Contains("--figures"));
  std::system(("rm -rf " + dir).c_str());
}

TEST_CASE("setup: each lesson's figures and the generator's, made once for the suite", "[.][setup]") {
  dynlab::test::set_up_lesson_figures();
}
