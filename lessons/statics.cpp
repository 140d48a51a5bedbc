// Lesson 6: static forces, τ = J(q)ᵀ F_tip (lecture: "Static Forces", the two-link arm holding
// 10 kg at its tip).
#include "dynlab/dynamics/statics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "dynlab/cli/input_policy.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/examples/statics_sign.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/util/number_format.hpp"
#include "commentary.hpp"
#include "lesson.hpp"

using namespace dynlab;

namespace {

/// The worked example (dynlab/examples): the lecture's load and pose, the courseware's arm.
const examples::StaticsArm& example() {
  return examples::statics_arm();
}

struct Args {
  std::string figures;  ///< --figures DIR
  double l1 = example().l1, l2 = example().l2, mass = example().load_mass, g = example().g;
  std::string angles = fmt::format("{},{}", example().theta(0), example().theta(1));
  double payload = examples::toolbox_session().payload_mass;  ///< the toolbox session's payload (kg)
  cli::RobotOptions robot;  ///< the general arm of the last section
  bool json = false;
};

/// A parameter as a person types it: 10, 9.8, 0.5.
std::string typed(double value) { return format_number(value, NumberStyle::shortest()); }

/// An angle of a pose as "0.7854 rad (45°)".
std::string pose_text(double radians) {
  return fmt::format("{} rad ({}°)", format_number(radians), format_number(radians * 180 / M_PI, NumberStyle::toolbox(1)));
}

/// text as lines of at most `width` columns, each starting with `indent`.
std::string wrapped(const std::string& text, std::size_t width, const std::string& indent) {
  std::string out, line = indent, word;
  std::istringstream words(text);
  while (words >> word) {
    const bool first = line.size() == indent.size();
    if (!first && lesson::display_width(line + " " + word) > width) {
      out += line + "\n";
      line = indent + word;
    } else {
      line += (first ? "" : " ") + word;
    }
  }
  return out + line;
}

/// "a rotation of 90° about x" of twolink's base, from the model itself.
std::string base_rotation_note(const Robot& r) {
  const Eigen::AngleAxisd turn(r.base.R);
  return fmt::format("a turn of {}° about ({})", format_number(turn.angle() * 180 / M_PI, NumberStyle::shortest()),
                     format_row(turn.axis(), NumberStyle::shortest(), ", "));
}

int run(const Args& a) {
  const VecX theta = cli::fixed_vector(a.angles, 2, "--angles");
  if (!(a.l1 > 0 && a.l2 > 0)) throw cli::UsageError("--l1 and --l2 must be positive lengths");
  if (a.mass < 0) throw cli::UsageError("--mass must not be negative");
  // The plain numbers too, so that an overflow they cause is refused naming them.
  for (const auto& [what, value] : {std::pair{"--l1", a.l1}, {"--l2", a.l2}, {"--mass", a.mass}})
    cli::note_input(what, MatX::Constant(1, 1, value));
  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  page.title("Lesson 6 — Static forces: τ = J(q)ᵀ F_tip");
  page.text(fmt::format("What joint torques hold a {} kg weight at the tip of the two-link arm?",
                        typed(a.mass)));

  page.section("Dimensions");
  page.text("  τ is n×1, J is 6×n, F is 6×1: Jᵀ (n×6) times F (6×1) gives n torques.\n"
            "  With forces only (Fx, Fy, Fz), use the upper half of J, J_p (3×n); in the arm's\n"
            "  plane, only (Fx, Fy) and J's first two rows: τ (2×1) = Jᵀ (2×2) F (2×1).");

  page.section("The planar arm");
  page.equation("J = [ −l₁s₁ − l₂s₁₂   −l₂s₁₂ ;  l₁c₁ + l₂c₁₂   l₂c₁₂ ]");
  page.equation("Jᵀ = [ −l₁s₁ − l₂s₁₂   l₁c₁ + l₂c₁₂ ;  −l₂s₁₂   l₂c₁₂ ]");
  const double weight = a.mass * a.g;
  page.text(fmt::format("  F_tip = [0, −m g] = [0, −{}] N   (m = {} kg, g = {} m/s²)", typed(weight), typed(a.mass),
                        typed(a.g)));
  const examples::StaticsArm& e = example();
  page.text(fmt::format(
      "  Where the example's numbers come from:\n"
      "    m = {} kg, θ₁ = {}, θ₂ = {}, g = {} m/s² (m g = {} N): {}\n      ({})\n"
      "    l₁ = {} m, l₂ = {} m, links of {} kg: {}\n      ({})",
      typed(e.load_mass), typed(e.theta(0)), typed(e.theta(1)), typed(e.g), typed(-e.tip_force()(1)),
      examples::to_string(e.load.source), e.load.note, typed(e.l1), typed(e.l2), typed(e.link_mass),
      examples::to_string(e.arm.source), e.arm.note));

  page.section("At θ₁ = θ₂ = 0, the lecture's stretched arm");
  page.equation(fmt::format(
      "τ = [ 0  l₁ + l₂ ; 0  l₂ ] [0 ; −{0}] = [ −{0} (l₁ + l₂) ; −{0} l₂ ]", typed(weight)));
  const Eigen::Vector2d F(0, -weight);
  const Eigen::Vector2d tau0 = planar_2r_statics(a.l1, a.l2, 0, 0, F);
  page.text(fmt::format("  with l₁ = {} m, l₂ = {} m:  τ = [ {} ] N·m", typed(a.l1), typed(a.l2),
                        format_row(tau0, NumberStyle::toolbox(), ", ")));
  doc["tau_zero"] = {tau0(0), tau0(1)};
  examples::StaticsArm held = example();  // this run's arm, at the example's pose
  held.l1 = a.l1;
  held.l2 = a.l2;
  held.load_mass = a.mass;
  held.g = a.g;
  const bool own_pose = !held.theta.isZero(0);
  const std::string at_example = own_pose ? fmt::format("at the example's pose θ₁ = {}, θ₂ = {}", pose_text(held.theta(0)),
                                                        pose_text(held.theta(1)))
                                          : std::string("at θ₁ = θ₂ = 0");
  if (own_pose) {  // a student's own pose: the same product with the cosines left in
    page.section(fmt::format("At the example's pose, θ₁ = {}, θ₂ = {} ({})", pose_text(held.theta(0)),
                             pose_text(held.theta(1)), examples::to_string(held.load.source)));
    page.equation(fmt::format("τ = Jᵀ [0 ; −{0}] = [ −{0} (l₁c₁ + l₂c₁₂) ; −{0} l₂c₁₂ ]", typed(weight)));
    page.text(fmt::format("  c₁ = {}, c₁₂ = {}:  τ = [ {} ] N·m   (at θ = 0 both cosines are 1: the case above)",
                          format_number(std::cos(held.theta(0))), format_number(std::cos(held.theta.sum())),
                          format_row(held.torques(), NumberStyle::toolbox(), ", ")));
  }
  doc["tau_example"] = {held.torques()(0), held.torques()(1)};
  doc["example_theta"] = {held.theta(0), held.theta(1)};
  page.section("Sign convention");
  page.text(wrapped(examples::statics_sign_convention("F_tip", "Jᵀ", "τ_hold"), 96, "  "));
  const Eigen::Vector2d hold = examples::holding_torques(held);
  page.text(wrapped(fmt::format("Here: τ_hold = −τ = [ {} ] N·m, the torques the motors supply {}.",
                                format_row(hold, NumberStyle::toolbox(), ", "), at_example),
                    96, "  "));
  held.theta = Eigen::Vector2d::Zero();
  const Eigen::Vector2d hold0 = examples::holding_torques(held);
  doc["tau_hold_zero"] = {hold0(0), hold0(1)};
  doc["tau_hold_example"] = {hold(0), hold(1)};

  page.section(fmt::format("At θ₁ = {}, θ₂ = {} rad (--angles; by default the example's pose)", typed(theta(0)),
                           typed(theta(1))));
  const Eigen::Vector2d tau = planar_2r_statics(a.l1, a.l2, theta(0), theta(1), F);
  page.text(fmt::format("  τ = Jᵀ F = [ {} ] N·m", format_row(tau, NumberStyle::toolbox(), ", ")));
  page.text("  Only the horizontal lever arms count: raising the arm towards vertical unloads the joints.\n"
            "  τ is the weight's moment; the motors supply τ_hold = −τ (see Sign convention).");
  doc["angles"] = {theta(0), theta(1)};
  doc["tau"] = {tau(0), tau(1)};

  page.section("The same through the general model: twolink, τ = J_pᵀ F with the 6×n Jacobian");
  const LoadedRobot twolink = load_robot("twolink");
  Robot r = twolink.robot;
  r.links[0].dh.a = a.l1;
  r.links[1].dh.a = a.l2;
  const Model arm(r);
  const Vec3 down(0, 0, -weight);  // twolink's plane is the world x-z plane
  const VecX tau_model = statics_force(arm, theta, down);
  const MatX J_world = jacob0(arm, theta);
  page.matrix("J (jacob0)", J_world, "m, rad");
  Robot planar = r;
  planar.base = Transform::identity();
  const MatX J_planar = jacob0(Model(planar), theta);
  page.matrix("J (jacob0, base removed)", J_planar, "m, rad");
  doc["jacob0"] = cli::json_rows(J_world);
  doc["jacob0_base_removed"] = cli::json_rows(J_planar);
  page.text(wrapped(fmt::format("Why they differ: the lecture's slide writes J in the arm's own frame, where the arm "
                                "moves in the x-y plane about two z axes, so its rows are vx, vy and ωz. "
                                "twolink's base, trotx(π/2) ({}), puts that plane in the world's x-z plane: "
                                "the slide's vy row becomes jacob0's vz row, and its ωz row becomes −ωy. "
                                "With the base removed, jacob0 is the slide's J.",
                                base_rotation_note(r)),
                    96, "  "));
  page.vector("τ = J_pᵀ F", tau_model, "N·m", "equals the planar formula");
  doc["tau_model"] = cli::json_vector(tau_model);

  const Model robot = cli::load_model(a.robot);
  const std::string pose = robot.robot().configuration("qn") ? "qn" : robot.robot().configuration("qz") ? "qz" : "q = 0";
  const VecX q_robot = cli::joint_vector(robot, "", "--robot");  // qn, else qz, else zeros
  const Vec3& g_world = robot.robot().gravity;  // the base's upward acceleration: "up" is along it
  const Vec3 weight_puma = g_world.norm() > 0 ? Vec3(-a.payload * g_world) : Vec3::Zero();
  page.section(fmt::format("The {} at {} holding {} kg: F_tip is its weight, [{}] N, as above",
                           robot.robot().name, pose, typed(a.payload),
                           format_row(weight_puma, NumberStyle::shortest())));
  const VecX moment_puma = statics_force(robot, q_robot, weight_puma);
  const VecX tau_puma = -moment_puma;
  const std::string tau_unit = lesson::joint_units(robot, "N·m", "N");
  page.vector("τ = J_pᵀ F", moment_puma, tau_unit, "the payload's moment about each joint");
  page.vector("τ_hold = −τ", tau_puma, tau_unit, "what the motors add to hold the load");
  page.vector("G(" + pose + ")", gravload(robot, q_robot), tau_unit, "the arm's own weight, for scale");
  doc["puma_payload_tau"] = cli::json_vector(tau_puma);  // τ_hold
  doc["puma_payload_moment"] = cli::json_vector(moment_puma);
  doc["robot"] = robot.robot().name;
  {
    const Eigen::Vector2d elbow_up(0, M_PI / 2);
    const Eigen::Vector2d tau_up = planar_2r_statics(a.l1, a.l2, elbow_up(0), elbow_up(1), F);
    // Link 2 vertical puts the load on joint 2's axis: its lever arm, and τ₂, vanish (to rounding).
    const bool vanishes = std::abs(tau_up(1)) <= 1e-12 * (std::abs(weight) * a.l2 + 1);
    const std::string effect = vanishes ? "τ₂ drops to zero" : fmt::format("τ₂ = {} N·m", format_number(tau_up(1)));
    page.try_this(fmt::format("--angles {},{} bends the elbow up: {}. Which pose needs least torque?",
                              typed(elbow_up(0)), format_number(elbow_up(1)), effect));
  }
  doc["lesson"] = "statics";
  lesson::FigureState drawn;  // the figure draws this run's arm, load and pose
  drawn.statics = e;
  drawn.statics->l1 = a.l1;
  drawn.statics->l2 = a.l2;
  drawn.statics->load_mass = a.mass;
  drawn.statics->g = a.g;
  drawn.statics->theta = Eigen::Vector2d(theta(0), theta(1));
  lesson::write_figures(a.figures, {"two-link-statics"}, drawn);
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "lesson-statics"); code >= 0) return code;
  const examples::StaticsArm& e = example();
  CLI::App app(
      fmt::format(
          "Lesson 6: static forces τ = JᵀF — the two-link arm holding {0} kg at its tip.\n"
          "Default: {7} {0} kg at θ₁ = {3}, θ₂ = {4} rad, F_tip = [0 {5}] N (g = {6} m/s²),\n"
          "on {8} arm, l₁ = {1} m, l₂ = {2} m (the lecture leaves them symbolic).",
          typed(e.load_mass), typed(e.l1), typed(e.l2), typed(e.theta(0)), typed(e.theta(1)),
          typed(e.tip_force()(1)), typed(e.g), examples::to_string(e.load.source),
          e.arm.source == examples::Source::student ? "this student's own" : "the courseware's"),
      "lesson-statics");
  Args a;
  app.add_option("--l1", a.l1, "length of link 1 (m)")->capture_default_str();
  app.add_option("--l2", a.l2, "length of link 2 (m)")->capture_default_str();
  app.add_option("--mass", a.mass, "mass held at the tip (kg)")->capture_default_str();
  app.add_option("--angles", a.angles, "θ₁,θ₂ (rad) for the general case")->capture_default_str();
  app.add_option("--puma-payload", a.payload, "kg held by the general arm (--robot, default the Puma) at qn")
      ->capture_default_str();
  cli::add_robot_options(app, a.robot);
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-statics", [&] { return run(a); });
}
