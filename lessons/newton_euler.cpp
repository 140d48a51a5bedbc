// Lesson 3: the iterative Newton-Euler dynamic formulation, step by step (lecture: "Iterative
// Newton-Euler Dynamic Formulation"). Every number comes from lib's rne and its workspace.
#include <fmt/format.h>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "commentary.hpp"
#include "lesson.hpp"

using namespace dynlab;
using lesson::framed;
using lesson::sub;

namespace {

struct Args {
  std::string figures;  ///< --figures DIR
  cli::RobotOptions robot;
  std::string q, qd, qdd, gravity;
  bool json = false;
};

nlohmann::json v3(const Vec3& v) { return cli::json_vector(v); }  // refuses NaN and infinity

int run(const Args& a) {
  const Model m = cli::load_model(a.robot);
  const VecX q = cli::joint_vector(m, a.q, "--q");
  const VecX qd = a.qd.empty() ? VecX::Zero(m.n()) : cli::joint_vector(m, a.qd, "--qd");
  const VecX qdd = a.qdd.empty() ? VecX::Zero(m.n()) : cli::joint_vector(m, a.qdd, "--qdd");
  RneOptions options;
  if (!a.gravity.empty()) options.gravity = cli::fixed_vector(a.gravity, 3, "--gravity");
  NewtonEulerData d;
  rne(m, q, qd, qdd, options, d);
  const Vec3 g = options.gravity.value_or(m.robot().gravity);

  lesson::Page page(a.json);
  page.title("Lesson 3 — The iterative Newton-Euler dynamic formulation");
  page.text(fmt::format("{} ({} joints): the torques that produce a given motion q, q̇, q̈.", m.robot().name, m.n()));
  page.vector("q", q, "rad");
  page.vector("q̇", qd, "rad/s");
  page.vector("q̈", qdd, "rad/s²");
  page.vector("gravity", g, "m/s²", "fed in as the base's upward acceleration ⁰v̇₀ (the lecture's trick)");
  page.text("Frame {i} sits on joint i with z along its axis (Craig's convention, in which the lecture\n"
            "writes the recursion); vectors are in their own link's frame.");

  page.section("Outward iterations  i : 0 → " + std::to_string(m.n() - 1) + "  (velocities and accelerations)");
  page.equation("(1) ⁱ⁺¹ωᵢ₊₁ = ⁱ⁺¹ᵢR ⁱωᵢ + θ̇ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁");
  page.equation("(2) ⁱ⁺¹ω̇ᵢ₊₁ = ⁱ⁺¹ᵢR ⁱω̇ᵢ + ⁱ⁺¹ᵢR ⁱωᵢ × θ̇ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁ + θ̈ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁");
  page.equation("(3) ⁱ⁺¹v̇ᵢ₊₁ = ⁱ⁺¹ᵢR (ⁱω̇ᵢ × ⁱPᵢ₊₁ + ⁱωᵢ × (ⁱωᵢ × ⁱPᵢ₊₁) + ⁱv̇ᵢ)");
  page.equation("(4) ⁱ⁺¹v̇_Cᵢ₊₁ = ⁱ⁺¹ω̇ᵢ₊₁ × ⁱ⁺¹P_Cᵢ₊₁ + ⁱ⁺¹ωᵢ₊₁ × (ⁱ⁺¹ωᵢ₊₁ × ⁱ⁺¹P_Cᵢ₊₁) + ⁱ⁺¹v̇ᵢ₊₁");
  page.equation("(5) ⁱ⁺¹Fᵢ₊₁ = mᵢ₊₁ ⁱ⁺¹v̇_Cᵢ₊₁          (Newton)");
  page.equation("(6) ⁱ⁺¹Nᵢ₊₁ = ᶜⁱ⁺¹Iᵢ₊₁ ⁱ⁺¹ω̇ᵢ₊₁ + ⁱ⁺¹ωᵢ₊₁ × ᶜⁱ⁺¹Iᵢ₊₁ ⁱ⁺¹ωᵢ₊₁   (Euler)");
  nlohmann::json outward = nlohmann::json::array(), inward = nlohmann::json::array();
  for (int i = 0; i < m.n(); ++i) {
    const std::string k = std::to_string(i + 1);
    const Body& b = m.body(i);
    page.text(fmt::format("\n  link {}  (i = {}):  m = {} kg", k, i, format_number(b.m, NumberStyle::shortest())));
    page.vector(framed("P", std::to_string(i), k), d.P[i], "m", "origin of {" + k + "} in {" + std::to_string(i) + "}");
    page.vector(framed("P", k, "C" + k), b.P_c, "m", "centre of mass in {" + k + "}");
    page.vector(framed("ω", k, k), d.omega[i], "rad/s", "(1)");
    page.vector(framed("ω̇", k, k), d.omega_dot[i], "rad/s²", "(2)");
    page.vector(framed("v̇", k, k), d.v_dot[i], "m/s²", b.type == JointType::revolute ? "(3)" : "(3) + 2ω×ḋẐ + d̈Ẑ (prismatic)");
    page.vector(framed("v̇", k, "C" + k), d.v_dot_c[i], "m/s²", "(4)");
    page.vector(framed("F", k, k), d.F[i], "N", "(5)");
    page.vector(framed("N", k, k), d.N[i], "N·m", "(6)");
    outward.push_back({{"link", i + 1}, {"omega", v3(d.omega[i])}, {"omega_dot", v3(d.omega_dot[i])},
                       {"v_dot", v3(d.v_dot[i])}, {"v_dot_c", v3(d.v_dot_c[i])}, {"F", v3(d.F[i])},
                       {"N", v3(d.N[i])}, {"P", v3(d.P[i])}});
  }

  page.section("Inward iterations  i : " + std::to_string(m.n()) + " → 1  (forces and torques)");
  page.equation("(7) ⁱfᵢ = ⁱᵢ₊₁R ⁱ⁺¹fᵢ₊₁ + ⁱFᵢ");
  page.equation("(8) ⁱnᵢ = ⁱNᵢ + ⁱᵢ₊₁R ⁱ⁺¹nᵢ₊₁ + ⁱP_Cᵢ × ⁱFᵢ + ⁱPᵢ₊₁ × ⁱᵢ₊₁R ⁱ⁺¹fᵢ₊₁");
  page.equation("(9) τᵢ = ⁱnᵢᵀ ⁱẐᵢ          (a prismatic joint: τᵢ = ⁱfᵢᵀ ⁱẐᵢ)");
  for (int i = m.n() - 1; i >= 0; --i) {
    const std::string k = std::to_string(i + 1);
    page.text(fmt::format("\n  link {}:", k));
    page.vector(framed("f", k, k), d.f[i], "N", "(7)");
    page.vector(framed("n", k, k), d.n[i], "N·m", "(8)");
    page.text("  " + lesson::pad("τ" + sub(k), 12) + "= " + lesson::cell(d.tau_rigid(i)) + " " +
              lesson::pad(lesson::joint_unit(m, i, "N·m", "N"), 6) + "(9)");
    inward.push_back({{"link", i + 1}, {"f", v3(d.f[i])}, {"n", v3(d.n[i])}, {"tau", d.tau_rigid(i)}});
  }

  page.section("Result");
  const std::string tau_unit = lesson::joint_units(m, "N·m", "N");
  page.vector("τ (rigid)", d.tau_rigid, tau_unit, "the lecture's recursion alone");
  page.vector("τ", d.tau, tau_unit, "+ motor inertia G²Jm q̈ + friction, as the toolbox's rne");
  page.vector("base wrench", d.base_wrench, "N, N·m", "[f; n] the base exerts on link 1, frame {0}");
  // The wrench is in frame {0}: so is the gravity it is compared with.
  page.text("  " + lesson::base_load(d.base_wrench, m.base().R.transpose() * g, m.total_mass(),
                                     qd.isZero(0) && qdd.isZero(0)) + ".");
  if (m.robot().name == "puma560" && a.q.empty() && qd.isZero(0) && qdd.isZero(0))
    page.text("  The lecture's Q = p560.rne(qn, qz, qz):  -0.0000  31.6399  6.0351  0.0000  0.0283  0");
  {
    // Joint 1 spinning at 1 rad/s without gravity: its torque is friction alone (lib's rne).
    VecX e1 = VecX::Zero(m.n());
    e1(0) = 1;
    RneOptions spin;
    spin.gravity = Vec3::Zero();
    const double joint1 = rne(m, q, e1, VecX::Zero(m.n()), spin)(0);
    const std::string spin_qd = [&] {
      std::string t = "1";
      for (int i = 1; i < m.n(); ++i) t += ",0";
      return t;
    }();
    // Joint 1's own torque in that spin is its friction alone: say so only where there is some.
    const std::string spin_effect =
        std::abs(joint1) > 1e-9 ? fmt::format("joint 1's\nfriction ({} N·m here) and the centripetal forces it causes in the "
                                              "links beyond",
                                              format_number(joint1, NumberStyle::decimals(1)))
                                : "the\ncentripetal forces joint 1's spin causes in the links beyond (it has no friction)";
    page.try_this(fmt::format("--gravity 0,0,0 makes every torque vanish at rest; --qd {} shows {}.", spin_qd,
                              spin_effect));
  }

  page.doc() = {{"lesson", "newton-euler"}, {"robot", m.robot().name}, {"q", cli::json_vector(q)},
                {"qd", cli::json_vector(qd)}, {"qdd", cli::json_vector(qdd)}, {"gravity", v3(g)},
                {"outward", outward}, {"inward", inward}, {"tau_rigid", cli::json_vector(d.tau_rigid)},
                {"tau", cli::json_vector(d.tau)}, {"base_wrench", cli::json_vector(d.base_wrench)},
                {"total_mass", m.total_mass()}};
  // The pose figure draws this run's robot at its q (newton-euler-flow is its own planar sketch).
  lesson::FigureState drawn;
  drawn.robot = std::make_shared<const Model>(m);
  drawn.q = q;
  drawn.q_label = a.q.empty() || !m.robot().configuration(a.q) || a.q.size() < 2 || a.q[0] != 'q'
                      ? (a.q.empty() && m.robot().configuration("qn") ? "q<sub>n</sub>" : "q")
                      : "q<sub>" + a.q.substr(1) + "</sub>";
  lesson::write_figures(a.figures, {"newton-euler-flow", "puma-qn"}, drawn);
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  // The help's numbers are the default run's own: rne on the default robot at qn, at rest.
  const Model puma(load_robot(a.robot.robot).robot);
  const VecX qn = cli::joint_vector(puma, "", "--q"), zero = VecX::Zero(puma.n());
  const VecX tau = rne(puma, qn, zero, zero);
  const Vec3& g = puma.robot().gravity;
  CLI::App app(fmt::format("Lesson 3: the iterative Newton-Euler algorithm, every outward and inward step printed.\n"
                           "Default: {} at qn at rest, ending in τ₂ = {} and τ₃ = {} N·m.",
                           puma.robot().name, format_number(tau(1)), format_number(tau(2))),
               "lesson-newton-euler");
  cli::add_robot_options(app, a.robot);
  app.add_option("--q", a.q, "joint coordinates (numbers or a named configuration; default qn)");
  app.add_option("--qd", a.qd, "joint velocities (default zero)");
  app.add_option("--qdd", a.qdd, "joint accelerations (default zero)");
  app.add_option("--gravity", a.gravity,
                 fmt::format("X,Y,Z (default the robot's own; {}: {})", puma.robot().name,
                             format_row(g, NumberStyle::shortest(), ",")));
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-newton-euler", [&] { return run(a); });
}
