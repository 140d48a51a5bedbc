// --student ID on the lessons that print a worked example: the student's own numbers (as lib
// draws them), the development secret said in one stderr line, a course secret from a file, and
// a bad ID refused with exit code 2.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "dynlab/examples/course_secret.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "lesson_runs.hpp"

using dynlab::test::run;
using nlohmann::json;
namespace examples = dynlab::examples;

namespace {

json run_json(const std::string& lesson, const std::string& args, std::string* err = nullptr) {
  const auto r = run(lesson, args + " --json");
  INFO(lesson << " " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  if (err) *err = r.err;
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("with --student the lessons print the student's own worked examples", "[lessons][student]") {
  // The tests' environment has no DYNLAB_COURSE_SECRET: the development secret, said once.
  REQUIRE(std::getenv("DYNLAB_COURSE_SECRET") == nullptr);
  const examples::Examples own = examples::student_examples(examples::development_secret, "s1234567");
  std::string err;
  const json statics = run_json("lesson-statics", "--student s1234567", &err);
  CHECK(err == examples::development_secret_notice("lesson-statics") + "\n");
  // The example is worked at the student's own pose (lib draws it); --angles defaults to it.
  const Eigen::Vector2d tau = own.statics_arm.torques();
  REQUIRE(!own.statics_arm.theta.isZero(0));
  REQUIRE(statics["tau_example"].size() == 2);
  for (int i = 0; i < 2; ++i) {
    CHECK(std::abs(statics["tau_example"][i].get<double>() - tau(i)) <= 1e-12 + 1e-12 * std::abs(tau(i)));
    CHECK(std::abs(statics["tau_hold_example"][i].get<double>() + tau(i)) <= 1e-12 + 1e-12 * std::abs(tau(i)));
    CHECK(statics["example_theta"][i].get<double>() == own.statics_arm.theta(i));
    CHECK(statics["angles"][i].get<double>() == own.statics_arm.theta(i));
  }
  const json lecture = run_json("lesson-statics", "");
  CHECK(statics["tau_example"] != lecture["tau_example"]);  // not the lecture's
  CHECK(lecture["tau_example"] == lecture["tau_zero"]);      // the lecture's pose is θ = 0
  // The θ = 0 section stays, and says it is the lecture's case; the student's pose gets its own.
  const auto text = run("lesson-statics", "--student s1234567");
  CHECK(text.out.find("At θ₁ = θ₂ = 0, the lecture's stretched arm") != std::string::npos);
  CHECK(text.out.find("At the example's pose, θ₁ = ") != std::string::npos);
  CHECK(text.out.find("this student's own") != std::string::npos);
  CHECK(run("lesson-statics", "").out.find("At the example's pose") == std::string::npos);

  // lesson-lagrange derives the student's own two-link arm, and Newton-Euler agrees with it.
  const json lagrange = run_json("lesson-lagrange", "--student s1234567");
  const dynlab::Planar2rParameters& p = own.lagrange_arm.parameters;
  CHECK(lagrange["parameters"] == json({{"m1", p.m1}, {"m2", p.m2}, {"l1", p.l1}, {"lc1", p.lc1}, {"lc2", p.lc2},
                                        {"I1", p.I1}, {"I2", p.I2}, {"g", p.g}}));
  CHECK(lagrange["parameters"] != run_json("lesson-lagrange", "")["parameters"]);
  CHECK(lagrange["agrees"] == true);

  const json rigid = run_json("lesson-rigid-body-acceleration", "--student s1234567");
  for (int i = 0; i < 3; ++i) CHECK(rigid["point"][i].get<double>() == own.rotating_body.point.position(i));
  const json solid = run_json("lesson-inertia-tensors", "--student s1234567");
  CHECK(solid["mass"].get<double>() == own.box.mass);
}

TEST_CASE("a lesson's --course-secret file keys the student's numbers, and a bad ID exits 2", "[lessons][student]") {
  const std::string file = "/tmp/dynlab-lesson-secret-" + std::to_string(::getpid());
  std::ofstream(file) << "a lesson test's secret\n";
  std::string err;
  const json statics = run_json("lesson-statics", "--student s1234567 --course-secret " + file, &err);
  CHECK(err.empty());  // a real secret: nothing to say
  const examples::Examples own = examples::student_examples("a lesson test's secret", "s1234567");
  CHECK(statics["angles"][0].get<double>() == own.statics_arm.theta(0));
  CHECK(std::abs(statics["tau_example"][1].get<double>() - own.statics_arm.torques()(1)) <= 1e-9);
  std::remove(file.c_str());
  const auto bad = run("lesson-statics", "--student ../x");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("lesson-statics: error: student ID '../x'") == 0);
  const auto missing = run("lesson-statics", "--student s1 --course-secret /nonexistent/secret");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("lesson-statics: error: --course-secret") == 0);
}
