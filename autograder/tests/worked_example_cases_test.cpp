// The grader's worked-example cases, as stored, carry the examples' one definition
// (lib/include/dynlab/examples): the same parameters as the lessons, figures and workbook.
#include <catch2/catch.hpp>

#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/util/eigen_json.hpp"

using namespace dynlab;
using namespace dynlab::grader;

namespace {

const Case& stored_case(const std::string& assignment, const std::string& id, const std::string& function) {
  static std::vector<CaseSet> kept;
  kept.push_back(read_cases(toolchain().cases_dir + "/" + assignment + "/visible.xml"));
  for (const Case& c : kept.back().cases)
    if (c.id == id && c.function == function) return c;
  FAIL("no case " << id << " of " << function << " in " << assignment << "'s visible cases");
  throw std::logic_error("unreachable");
}

/// Stored numbers are written in their shortest exact form: they read back bit for bit.
void check_same(const json& stored, const VecX& example, const std::string& what) {
  INFO(what << ": stored " << stored.dump());
  const VecX read = vector_from_json<VecX>(stored, what);
  CHECK((read.size() == example.size() && read == example));
}

}  // namespace

TEST_CASE("the grader's worked-example cases are the examples' one definition", "[autograder]") {
  const examples::RotatingBody& body = examples::rotating_body();
  const Case& point = stored_case("rigid-body-acceleration", "worked-example", "point_acceleration");
  check_same(point.inputs["A_vdot_BORG"], VecX(body.body.vdot), "A_vdot_BORG");
  check_same(point.inputs["A_omega_B"], VecX(body.body.omega), "A_omega_B");
  check_same(point.inputs["A_omegadot_B"], VecX(body.body.omegadot), "A_omegadot_B");
  check_same(point.inputs["B_Q"], VecX(body.point.position), "B_Q");
  const Case& wheel = stored_case("rigid-body-acceleration", "worked-example", "angular_acceleration");
  check_same(wheel.inputs["B_omega_C"], VecX(body.wheel_omega), "B_omega_C");
  check_same(wheel.inputs["B_omegadot_C"], VecX(body.wheel_omegadot), "B_omegadot_C");

  const examples::SolidBox& box = examples::box();
  const Case& solid = stored_case("inertia-tensors", "worked-example-box", "box_inertia");
  CHECK(solid.inputs["m"].get<double>() == box.mass);
  CHECK(Vec3(solid.inputs["a"].get<double>(), solid.inputs["b"].get<double>(), solid.inputs["c"].get<double>()) ==
        box.size);

  const examples::StaticsArm& arm = examples::statics_arm();
  const Case& statics = stored_case("statics", "lecture-10kg-at-zero", "two_link_tip_torques");
  CHECK(statics.inputs["l1"].get<double>() == arm.l1);
  CHECK(statics.inputs["l2"].get<double>() == arm.l2);
  check_same(statics.inputs["theta"], VecX(arm.theta), "theta");
  check_same(statics.inputs["F_tip"], VecX(arm.tip_force()), "F_tip");
}
