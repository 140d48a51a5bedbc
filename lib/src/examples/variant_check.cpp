// Whether a set of worked examples is physically valid (see student_variant.hpp): lib's model
// validation, and the condition number of M at the poses the examples use.
#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/model/diagnostics.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::examples {

namespace {

double condition(const Robot& robot, const VecX& q) {
  const MatX M = inertia(Model(robot), q, InertiaOptions{false});
  const Eigen::JacobiSVD<MatX> svd(M);
  return svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
}

/// lib's errors, and its warnings too when `warnings` (the Puma's shipped data has one).
void validated(const std::string& what, const Robot& robot, std::vector<std::string>& problems, bool warnings = true) {
  for (const Diagnostic& d : validate(robot))
    if (warnings || d.severity == Severity::error) problems.push_back(what + ": " + d.message);
}

/// The box as one body, so that lib's validation checks its tensor (symmetry, definiteness, the
/// triangle inequality).
Robot box_body(const SolidBox& box) {
  Robot one;
  one.name = "box";
  Link link;
  link.name = "box";
  const MassProperties p = box.mass_properties();
  link.dyn.m = p.mass;
  link.dyn.I = p.I_com;
  one.links.push_back(link);
  return one;
}

}  // namespace

double statics_arm_condition(const StaticsArm& arm) { return condition(arm.robot(), VecX(arm.theta)); }

double newton_euler_arm_condition(const NewtonEulerArm& arm) { return condition(arm.robot(), VecX(arm.q)); }

double lagrange_arm_condition(const LagrangeArm& arm) {
  // The lagrange assignment's fixed cases are at θ = (0, 0) and qn = (π/6, −π/6).
  return std::max(condition(planar_2r_robot(arm.parameters), VecX(Eigen::Vector2d::Zero())),
                  condition(planar_2r_robot(arm.parameters), VecX(Eigen::Vector2d(M_PI / 6, -M_PI / 6))));
}

std::vector<std::string> variant_problems(const Examples& e, const VariantRanges& ranges) {
  std::vector<std::string> problems;
  validated("the statics arm", e.statics_arm.robot(), problems);
  validated("the Newton-Euler arm", e.newton_euler_arm.robot(), problems);
  validated("the box", box_body(e.box), problems);
  try {
    validated("the Lagrange arm", planar_2r_robot(e.lagrange_arm.parameters), problems);
  } catch (const std::invalid_argument& refused) {  // lc1 beyond l1, a mass that is not positive
    problems.push_back(std::string("the Lagrange arm: ") + refused.what());
  }
  static const Robot toolbox_robot = load_robot(lecture_examples().toolbox_session.robot).robot;
  validated("the toolbox robot with its payload",
            with_payload(toolbox_robot, e.toolbox_session.payload_mass, e.toolbox_session.payload_offset), problems,
            false);
  if (!problems.empty()) return problems;  // M of an invalid arm means nothing
  const auto bounded = [&](const char* what, double cond, const char* check) {
    const double max = ranges.checks.at(check);
    if (!(cond <= max)) problems.push_back(fmt::format("{}: cond(M) = {:.4g} exceeds {} = {:.4g}", what, cond, check, max));
  };
  bounded("the statics arm at theta", statics_arm_condition(e.statics_arm), "max_condition_statics_arm");
  bounded("the Newton-Euler arm at q", newton_euler_arm_condition(e.newton_euler_arm), "max_condition_newton_euler_arm");
  bounded("the Lagrange arm at its cases' poses", lagrange_arm_condition(e.lagrange_arm), "max_condition_lagrange_arm");
  return problems;
}

}  // namespace dynlab::examples
