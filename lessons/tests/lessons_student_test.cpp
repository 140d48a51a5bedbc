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
  const Eigen::Vector2d tau = own.statics_arm.torques();
  REQUIRE(statics["tau_zero"].size() == 2);
  for (int i = 0; i < 2; ++i) CHECK(std::abs(statics["tau_zero"][i].get<double>() - tau(i)) <= 1e-12 + 1e-12 * std::abs(tau(i)));
  CHECK(statics["angles"][0].get<double>() == own.statics_arm.theta(0));
  CHECK(statics["angles"][1].get<double>() == own.statics_arm.theta(1));
  CHECK(statics["tau_zero"] != run_json("lesson-statics", "")["tau_zero"]);  // not the lecture's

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
  CHECK(std::abs(statics["tau_zero"][1].get<double>() - own.statics_arm.torques()(1)) <= 1e-9);
  std::remove(file.c_str());
  const auto bad = run("lesson-statics", "--student ../x");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("lesson-statics: error: student ID '../x'") == 0);
  const auto missing = run("lesson-statics", "--student s1 --course-secret /nonexistent/secret");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("lesson-statics: error: --course-secret") == 0);
}
