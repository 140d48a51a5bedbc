// The lessons and the worked examples: each lesson's default state is its example's one
// definition (dynlab/examples), its --figures draws the state it computed (options included),
// and with no options it draws exactly what the figure generator draws for the example.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "dynlab/examples/worked_examples.hpp"
#include "lesson_figures.hpp"
#include "lesson_runs.hpp"

using dynlab::test::json_of;
using dynlab::test::run;
using nlohmann::json;
namespace examples = dynlab::examples;

namespace {

/// |a − e| ≤ abs + rel |e| for each element of a JSON array (or nested rows) against values.
void check_values(const json& actual, const std::vector<double>& expected, double abs, double rel) {
  std::vector<double> flat;
  for (const json& x : actual) {
    if (x.is_array())
      for (const json& y : x) flat.push_back(y.get<double>());
    else
      flat.push_back(x.get<double>());
  }
  REQUIRE(flat.size() == expected.size());
  for (std::size_t i = 0; i < flat.size(); ++i) {
    INFO("element " << i << ": " << flat[i] << " vs " << expected[i]);
    CHECK(std::abs(flat[i] - expected[i]) <= abs + rel * std::abs(expected[i]));
  }
}

std::vector<double> values(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
std::vector<double> values(const Eigen::Matrix3d& m) {
  std::vector<double> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.push_back(m(i, j));
  return out;
}

/// The bytes of <dir>/<figure>.png written by `lesson args --figures dir --figure <figure>`,
/// options given (empty if missing): the one diagram read, not the lesson's others (a 3D one costs
/// about a second). Without options: the fixture's run of all of them (lesson_default_figures).
std::string lesson_png(const std::string& lesson, const std::string& args,
                       const std::string& figure) {
  if (args.empty()) return dynlab::test::png_of(dynlab::test::lesson_default_figures(lesson), figure);
  const std::string dir =
      "/tmp/dynlab-lesson-examples-" + std::to_string(std::hash<std::string>{}(lesson + args));
  const auto r = run(lesson, args + " --figures " + dir + " --figure " + figure);
  INFO(lesson << " " << args << "\nstderr: " << r.err);
  CHECK(r.exit_code == 0);
  std::ifstream in(dir + "/" + figure + ".png", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::system(("rm -rf " + dir).c_str());
  return bytes;
}

/// The same figure from the generator (build/bin/figures), which draws the example as defined.
std::string generator_png(const std::string& figure) {
  return dynlab::test::png_of(dynlab::test::generator_figure(figure), figure);
}

}  // namespace

TEST_CASE("each lesson's default state is its worked example", "[lessons][examples]") {
  const examples::StaticsArm& arm = examples::statics_arm();
  const json statics = json_of("lesson-statics");
  check_values(statics["tau_zero"], {arm.torques()(0), arm.torques()(1)}, 1e-12, 1e-12);
  check_values(statics["tau_zero"], {-196, -98}, 1e-9, 0);  // the lecture's, g = 9.8 (not 9.81)
  check_values(statics["angles"], {arm.theta(0), arm.theta(1)}, 0, 0);

  const examples::RotatingBody& body = examples::rotating_body();
  const json rigid = json_of("lesson-rigid-body-acceleration");
  check_values(rigid["R"], values(body.body.R), 0, 0);
  check_values(rigid["omega"], values(body.body.omega), 0, 0);
  check_values(rigid["omega_dot"], values(body.body.omegadot), 0, 0);
  check_values(rigid["origin_acceleration"], values(body.body.vdot), 0, 0);
  check_values(rigid["point"], values(body.point.position), 0, 0);
  check_values(rigid["angular"]["c_omega"], values(body.wheel_omega), 0, 0);
  check_values(rigid["angular"]["c_omega_dot"], values(body.wheel_omegadot), 0, 0);

  const examples::SolidBox& box = examples::box();
  const json solid = json_of("lesson-inertia-tensors");
  CHECK(solid["solid"] == "box");
  CHECK(solid["mass"].get<double>() == box.mass);
  check_values(solid["I_com"], values(Eigen::Matrix3d(box.mass_properties().I_com)), 1e-15, 1e-12);
  check_values(solid["about"], values(box.about), 0, 0);
  check_values(solid["rpy"], values(box.rpy), 0, 0);
}

TEST_CASE(
    "a lesson's --figures draws the example as the generator does, and the state its options set",
    "[lessons][examples][figures][lesson-figures]") {
  struct Lesson {
    const char* name;
    const char* figure;
    const char* changed;       ///< options that change what the figure must show
    bool as_generator = true;  ///< without options, the generator's file (the example as defined)
  };
  for (const Lesson& l :
       {Lesson{"lesson-statics", "two-link-statics", "--angles 0.5,0.5"},
        Lesson{"lesson-statics", "two-link-statics", "--l1 0.5 --mass 4"},
        Lesson{"lesson-rigid-body-acceleration", "rigid-body", "--omega 0,0,3"},
        Lesson{"lesson-rigid-body-acceleration", "rigid-body", "--point 0.3,0.2,0"},
        Lesson{"lesson-inertia-tensors", "box-inertia", "--mass 8 --size 0.4,0.3,0.2"},
        Lesson{"lesson-equations-of-motion", "inertia-qn", "--q qr"},
        Lesson{"lesson-equations-of-motion", "inertia-qn", "--robot twolink"},
        Lesson{"lesson-equations-of-motion", "coriolis-qn", "--qd 1,0,0,0,0,0"},
        Lesson{"lesson-equations-of-motion", "payload-effect", "--payload-effect 5,0,0,0.2"},
        Lesson{"lesson-equations-of-motion", "gravity-torques", "--steps 5"},
        Lesson{"lesson-newton-euler", "puma-qn", "--q qz"},
        // The generator audits a random Puma motion; the lesson its own twolink swing.
        Lesson{"lesson-lagrange", "ne-vs-lagrange", "--qd 3,0", false}}) {
    INFO(l.name << " " << l.changed);
    const std::string as_defined = lesson_png(l.name, "", l.figure);
    REQUIRE(as_defined.size() > 1000);
    if (l.as_generator)
      CHECK(as_defined == generator_png(l.figure));  // one definition: lesson and figure agree
    else
      CHECK(as_defined != generator_png(l.figure));  // the lesson's own motion
    const std::string changed = lesson_png(l.name, l.changed, l.figure);
    REQUIRE(changed.size() > 1000);
    CHECK(changed != as_defined);  // the lesson's own state, not the example's
  }
  // A solid the figure cannot draw is refused, not drawn as the box.
  const auto r =
      run("lesson-inertia-tensors", "--solid sphere --figures /tmp/dynlab-lesson-examples-sphere");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--solid box"));
}
