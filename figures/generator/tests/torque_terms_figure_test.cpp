// The torque-terms figure draws lib's torque_terms along the timed jtraj and names lib's peak:
// read back from the text of the figure written as PDF.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "dynlab/dynamics/force_ellipsoid.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/force_ellipse.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/ticks.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

namespace {

/// The figure's text (pdftotext of its PDF), every space and line break removed.
std::string figure_text(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dynlab-figures-torque-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  figures::Context ctx(0.3);
  const fs::path pdf = figures::generate(ctx, name, dir, plot2d::Format::pdf);
  std::string out;
  FILE* p = popen(("pdftotext " + pdf.string() + " -").c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  fs::remove_all(dir);
  std::string squeezed;
  for (char c : out)
    if (c != ' ' && c != '\n' && c != '\f') squeezed += c;
  return squeezed;
}

}  // namespace

TEST_CASE("torque-terms names lib's peak, its joint and its term", "[figures][torque-terms]") {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const Model puma(load_robot(e.robot).robot);
  const PeakTorque peak = peak_torque(
      torque_terms(puma, jtraj(*puma.robot().configuration(e.from),
                               *puma.robot().configuration(e.to), e.times(e.duration))));
  const std::string text = figure_text("torque-terms");
  INFO(text);
  CHECK(text.find("joint" + std::to_string(peak.joint + 1) + ":thepeak," +
                  plot2d::format_number(peak.tau, "%.1f")) != std::string::npos);
  REQUIRE(peak.term == TorqueTerm::gravity);  // the default motion's (lib's torque_terms_test)
  CHECK(text.find("mostlyG(q)") != std::string::npos);
  CHECK(text.find(plot2d::format_number(e.duration, "%g") + "s") != std::string::npos);
  CHECK(text.find("peak") != std::string::npos);
}

TEST_CASE("force-ellipse names lib's semi-axes at the example's pose", "[figures][force-ellipse]") {
  const examples::ForceEllipseArm& arm = examples::force_ellipse_arm();
  const ForceEllipse2 e = planar_2r_force_ellipse(arm.l1, arm.l2, arm.theta);
  const std::string text = figure_text("force-ellipse");
  INFO(text);
  CHECK(text.find("strongest:" + plot2d::format_number(e.semi_axes(0), "%.2f") + "N") !=
        std::string::npos);
  CHECK(text.find("weakest:" + plot2d::format_number(e.semi_axes(1), "%.2f") + "N") !=
        std::string::npos);
}
