// Lesson 5: the Lagrangian formulation (lecture: "Langangian Formulation of Manipulator Dynamics"),
// L = k − u for the planar two-link arm derived step by step, the same numbers from the general
// Lagrange code and from Newton-Euler, and energy conservation in a forward-dynamics run.
// Every number comes from lib's planar_2r, lagrange, newton_euler and forward_dynamics.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/energy_audit.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/examples/planar_rp_arm.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/util/number_format.hpp"
#include "lesson.hpp"

using namespace dynlab;
using lesson::cell;

namespace {

struct Args {
  std::string figures;  ///< --figures DIR
  std::string q, qd = "1,0.5", qdd = "0.5,-1";
  double duration = 2;
  cli::RobotOptions robot = [] {
    cli::RobotOptions r;
    r.robot = "twolink";  // the textbook's planar arm; any planar 2R model works
    return r;
  }();
  bool json = false;
  std::string mechanism = "2r";              ///< --mechanism: 2r or rp
  bool robot_given = false;                  ///< --robot was given
  std::map<std::string, double> parameters;  ///< --m1, --l1, ... as given
};

/// The parameters the options set, in the lesson's order, and which mechanism has each.
const char* const two_link_names[] = {"m1", "m2", "l1", "lc1", "lc2", "I1", "I2", "g"};
const char* const parameter_help[] = {"link 1's mass (kg)",
                                      "link 2's mass (kg)",
                                      "link 1's length (m; two-link arm only)",
                                      "joint 1 to link 1's centre of mass (m)",
                                      "joint 2 to link 2's centre of mass (m; two-link arm only)",
                                      "link 1's inertia about its centre of mass (kg·m²)",
                                      "link 2's inertia about its centre of mass (kg·m²)",
                                      "gravity (m/s², pulling along −y₀)"};
const char* const rp_names[] = {"m1", "m2", "lc1", "I1", "I2", "g"};

nlohmann::json v2(const Eigen::Vector2d& v) { return cli::json_vector(v); }  // refuses NaN and infinity

/// An error's or a tolerance's size: two significant digits are all it needs.
std::string error_size(double value) { return format_number(value, NumberStyle::significant(2)); }

/// A parameter as a person types it: 9.81, 0.4, 12.
std::string typed(double value) { return format_number(value, NumberStyle::shortest()); }

/// "= [ a  b ] unit" for a 2-vector, as Page::vector prints.
std::string pair(const Eigen::Vector2d& v) { return "[" + cell(v(0)) + cell(v(1)) + " ]"; }

double largest_difference(const MatX& a, const MatX& b) { return (a - b).cwiseAbs().maxCoeff(); }

/// text right-aligned in `width` terminal columns.
std::string right(const std::string& text, std::size_t width) {
  const std::size_t w = lesson::display_width(text);
  return w >= width ? text : std::string(width - w, ' ') + text;
}

/// A lib model builder's refusal ("planar_rp_robot: m1 must ...") as the option's ("--m1 must ...").
cli::UsageError option_error(const std::invalid_argument& e) {
  std::string why = e.what();
  const std::size_t colon = why.find(": ");
  return cli::UsageError("--" + (colon == std::string::npos ? why : why.substr(colon + 2)));
}

/// Whether a hand-derived quantity equals lib's, element by element, within
/// derivation_abs_tol + derivation_rel_tol |lib| (planar_rp.hpp).
bool agrees_with(const MatX& hand, const MatX& lib) {
  return ((hand - lib).array().abs() <= derivation_abs_tol + derivation_rel_tol * lib.array().abs()).all();
}

/// The value of --name, or `otherwise` when it was not given.
double given_or(const Args& a, const char* name, double otherwise) {
  const auto it = a.parameters.find(name);
  return it == a.parameters.end() ? otherwise : it->second;
}

/// Whether the two-link arm is the student's own (--student, and no --robot to pick another).
bool own_arm(const Args& a) { return !examples::selected_examples().student.empty() && !a.robot_given; }

/// The two-link arm of --robot (or the student's own, examples::lagrange_arm) with the parameters
/// the options change (planar_2r_robot), keeping the robot's named configurations.
Model two_link_from_options(const Args& a) {
  const Model loaded = cli::load_model(a.robot);
  Planar2rParameters p = own_arm(a) ? examples::lagrange_arm().parameters : planar_2r_parameters(loaded);
  double* const fields[] = {&p.m1, &p.m2, &p.l1, &p.lc1, &p.lc2, &p.I1, &p.I2, &p.g};
  for (std::size_t i = 0; i < std::size(two_link_names); ++i) *fields[i] = given_or(a, two_link_names[i], *fields[i]);
  try {
    Robot built = planar_2r_robot(p);
    built.configurations = loaded.robot().configurations;
    return Model(built);
  } catch (const std::invalid_argument& e) {
    throw option_error(e);
  }
}

int run_rp(const Args& a);

int run(const Args& a) {
  if (a.mechanism == "rp") return run_rp(a);
  {
    // Refuse another arm before loading it for real (whose warnings would come first): one line.
    const Robot probe = load_robot(a.robot.robot, LoadOptions{false, a.robot.base_link, a.robot.tip_link}).robot;
    if (probe.links.size() != 2)
      throw cli::UsageError(fmt::format("this lesson derives the planar two-link arm by hand, and {} has {} joints; "
                                        "lesson-equations-of-motion --robot {} shows its M, C and G",
                                        probe.name, probe.links.size(), a.robot.robot));
  }
  // A 2R arm out of the textbook's plane: planar_2r_parameters says why.
  const Model arm = a.parameters.empty() && !own_arm(a) ? cli::load_model(a.robot) : two_link_from_options(a);
  const VecX q = cli::joint_vector(arm, a.q, "--q");
  const VecX qd = cli::joint_vector(arm, a.qd, "--qd");
  const VecX qdd = cli::joint_vector(arm, a.qdd, "--qdd");
  constexpr double longest_run = 60;  // s: a longer free swing only takes longer to print
  if (!(a.duration > 0) || !(a.duration <= longest_run))
    throw cli::UsageError(fmt::format("--duration must be between 0 and {} s", typed(longest_run)));
  const Planar2rParameters p = planar_2r_parameters(arm);
  const Planar2rTerms t = planar_2r_dynamics(p, q, qd, qdd);

  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  doc = {{"lesson", "lagrange"}, {"mechanism", "2r"}, {"robot", arm.robot().name}, {"q", cli::json_vector(q)}, {"qd", cli::json_vector(qd)},
         {"qdd", cli::json_vector(qdd)}};
  page.title("Lesson 5 — The Lagrangian formulation: L = k − u");
  page.text("Newton-Euler balances forces link by link; Lagrange starts from energy alone. Write the\n"
            "Lagrangian, the kinetic minus the potential energy, and the Euler-Lagrange equation gives τ:");
  page.equation("L(Θ, Θ̇) = k(Θ, Θ̇) − u(Θ)");
  page.equation("d/dt ∂L/∂Θ̇ − ∂L/∂Θ = τ");

  page.section(fmt::format("The planar two-link arm ({})", arm.robot().name));
  page.text(fmt::format("  m₁ = {} kg, m₂ = {} kg   l₁ = {} m   lc₁ = {} m, lc₂ = {} m (joint to centre of mass)\n"
                        "  I₁ = {}, I₂ = {} kg·m² (about the centre of mass)   g = {} m/s², pulling along −y₀",
                        typed(p.m1), typed(p.m2), typed(p.l1), typed(p.lc1), typed(p.lc2), typed(p.I1), typed(p.I2),
                        typed(p.g)));
  if (own_arm(a))
    page.text(fmt::format("  ({}: {})", examples::to_string(examples::lagrange_arm().provenance.source),
                          examples::lagrange_arm().provenance.note));
  page.text("  θ₁ from the x₀ axis, θ₂ from link 1; s₁ = sin θ₁, c₁₂ = cos(θ₁ + θ₂), and so on.");
  page.vector("θ", q, "rad", a.q.empty() ? std::string("--q, default ") + (arm.robot().configuration("qn")   ? "qn"
                                                   : arm.robot().configuration("qz") ? "qz"
                                                                                     : "zeros")
                        : std::string("--q"));
  page.vector("θ̇", qd, "rad/s", "--qd");
  page.vector("θ̈", qdd, "rad/s²", "--qdd");
  doc["parameters"] = {{"m1", p.m1}, {"m2", p.m2}, {"l1", p.l1}, {"lc1", p.lc1}, {"lc2", p.lc2},
                       {"I1", p.I1}, {"I2", p.I2}, {"g", p.g}};

  page.section("Step 1: the energies");
  page.text("  Link 1's centre moves on a circle of radius lc₁; link 2's adds l₁θ̇₁ and lc₂(θ̇₁ + θ̇₂)\n"
            "  at the angle θ₂ between them (the law of cosines gives the c₂ term):");
  page.equation("k₁ = ½ m₁ lc₁² θ̇₁² + ½ I₁ θ̇₁²");
  page.equation("k₂ = ½ m₂ (l₁² θ̇₁² + lc₂² (θ̇₁ + θ̇₂)² + 2 l₁ lc₂ c₂ θ̇₁ (θ̇₁ + θ̇₂)) + ½ I₂ (θ̇₁ + θ̇₂)²");
  page.equation("u₁ = m₁ g lc₁ s₁,   u₂ = m₂ g (l₁ s₁ + lc₂ s₁₂)       (zero at joint 1's height)");
  page.text(fmt::format("  k₁ = {} J   k₂ = {} J   u₁ = {} J   u₂ = {} J", format_number(t.k1), format_number(t.k2),
                        format_number(t.u1), format_number(t.u2)));
  page.text(fmt::format("  k = {} J   u = {} J   L = k − u = {} J", format_number(t.k), format_number(t.u),
                        format_number(t.L)));
  const LagrangeEnergies e = lagrange_energies(arm, q, qd);
  page.text("  The general code, link by link from each centre of mass's v_C and p_C, ω and I_C:");
  page.vector("k per link", e.k_link, "J", "½ m v_Cᵀ v_C + ½ ωᵀ I ω");
  page.vector("u per link", e.u_link, "J", "m gᵀ p_C");
  doc["energies"] = {{"k1", t.k1}, {"k2", t.k2}, {"u1", t.u1}, {"u2", t.u2}, {"k", t.k}, {"u", t.u}, {"L", t.L}};
  doc["general_energies"] = {{"k_link", cli::json_vector(e.k_link)}, {"u_link", cli::json_vector(e.u_link)},
                             {"kinetic", e.kinetic}, {"potential", e.potential}, {"lagrangian", e.lagrangian}};

  const EulerLagrangeTerms el = euler_lagrange_terms(arm, q, qd, qdd);
  const auto step = [&](const std::string& label, const Eigen::Vector2d& by_hand, const VecX& general,
                        const std::string& unit) {
    page.text("  " + lesson::pad(label, 12) + "= " + pair(by_hand) + " " + unit + "   general code (autodiff): " +
              error_size(largest_difference(general, by_hand)) + " apart");
  };

  page.section("Step 2: ∂L/∂θ̇ (u does not depend on θ̇)");
  page.equation("∂L/∂θ̇₁ = (m₁lc₁² + I₁) θ̇₁ + m₂ (l₁² θ̇₁ + lc₂² (θ̇₁ + θ̇₂) + l₁lc₂ c₂ (2θ̇₁ + θ̇₂)) + I₂ (θ̇₁ + θ̇₂)");
  page.equation("∂L/∂θ̇₂ = m₂ (lc₂² (θ̇₁ + θ̇₂) + l₁lc₂ c₂ θ̇₁) + I₂ (θ̇₁ + θ̇₂)");
  step("∂L/∂θ̇", t.dL_dthetad, el.dL_dqd, "kg·m²/s");

  page.section("Step 3: d/dt ∂L/∂θ̇ (c₂ changes too: d c₂/dt = −s₂ θ̇₂)");
  page.equation("d/dt ∂L/∂θ̇₁ = (m₁lc₁² + I₁) θ̈₁ + I₂ (θ̈₁ + θ̈₂)");
  page.equation("             + m₂ (l₁² θ̈₁ + lc₂² (θ̈₁ + θ̈₂) + l₁lc₂ (c₂ (2θ̈₁ + θ̈₂) − s₂ θ̇₂ (2θ̇₁ + θ̇₂)))");
  page.equation("d/dt ∂L/∂θ̇₂ = m₂ (lc₂² (θ̈₁ + θ̈₂) + l₁lc₂ (c₂ θ̈₁ − s₂ θ̇₁ θ̇₂)) + I₂ (θ̈₁ + θ̈₂)");
  step("d/dt ∂L/∂θ̇", t.ddt_dL_dthetad, el.ddt_dL_dqd, "N·m");

  page.section("Step 4: ∂L/∂θ = ∂k/∂θ − ∂u/∂θ (k depends on θ₂ only, through c₂)");
  page.equation("∂L/∂θ₁ = −g (m₁ lc₁ c₁ + m₂ (l₁ c₁ + lc₂ c₁₂))");
  page.equation("∂L/∂θ₂ = −m₂ l₁ lc₂ s₂ θ̇₁ (θ̇₁ + θ̇₂) − m₂ g lc₂ c₁₂");
  step("∂L/∂θ", t.dL_dtheta, el.dL_dq, "N·m");

  page.section("Step 5: τ = d/dt ∂L/∂θ̇ − ∂L/∂θ, collected as τ = M(θ) θ̈ + C(θ, θ̇) θ̇ + G(θ)");
  step("τ", t.tau, el.tau, "N·m");
  const auto g = typed;
  page.text("  With the link parameters substituted:");
  page.equation("M₁₁ = m₁lc₁² + m₂ (l₁² + lc₂² + 2 l₁lc₂ c₂) + I₁ + I₂");
  page.equation("    = " + g(p.m1) + "·" + g(p.lc1) + "² + " + g(p.m2) +
                " (" + g(p.l1) + "² + " + g(p.lc2) + "² + 2·" + g(p.l1) + "·" + g(p.lc2) + " c₂) + " + g(p.I1) + " + " +
                g(p.I2));
  page.equation("M₁₂ = M₂₁ = m₂ (lc₂² + l₁lc₂ c₂) + I₂ = " + g(p.m2) + " (" + g(p.lc2) + "² + " + g(p.l1) + "·" +
                g(p.lc2) + " c₂) + " + g(p.I2));
  page.equation("M₂₂ = m₂ lc₂² + I₂ = " + g(p.m2) + "·" + g(p.lc2) + "² + " + g(p.I2));
  page.equation("h = −m₂ l₁ lc₂ s₂ = −" + g(p.m2) + "·" + g(p.l1) + "·" + g(p.lc2) + " s₂,    C = [ h θ̇₂   h (θ̇₁ + θ̇₂) ;  −h θ̇₁   0 ]");
  page.equation("G₁ = (m₁lc₁ + m₂l₁) g c₁ + m₂lc₂ g c₁₂ = (" + g(p.m1) + "·" + g(p.lc1) + " + " + g(p.m2) + "·" +
                g(p.l1) + ") " + g(p.g) + " c₁ + " + g(p.m2) + "·" + g(p.lc2) + "·" + g(p.g) + " c₁₂");
  page.equation("G₂ = m₂ lc₂ g c₁₂ = " + g(p.m2) + "·" + g(p.lc2) + "·" + g(p.g) + " c₁₂");
  page.matrix("M(θ)", t.M, "kg·m²");
  page.text(fmt::format("  h = {} kg·m²", format_number(t.h)));
  page.matrix("C(θ, θ̇)", t.C, "N·m·s");
  page.vector("G(θ)", t.G, "N·m");
  page.text("  M θ̈ + C θ̇ + G = " + pair(t.M * qdd + t.C * qd + t.G) + " N·m, the τ of step 5");
  doc["closed_form"] = {{"dL_dqd", v2(t.dL_dthetad)}, {"ddt_dL_dqd", v2(t.ddt_dL_dthetad)},
                        {"dL_dq", v2(t.dL_dtheta)}, {"tau", v2(t.tau)}, {"M", cli::json_rows(t.M)},
                        {"h", t.h}, {"C", cli::json_rows(t.C)}, {"G", v2(t.G)}};
  doc["euler_lagrange_general"] = {{"dL_dqd", cli::json_vector(el.dL_dqd)}, {"ddt_dL_dqd", cli::json_vector(el.ddt_dL_dqd)},
                                   {"dL_dq", cli::json_vector(el.dL_dq)}, {"tau", cli::json_vector(el.tau)}};

  page.section("Three derivations, one answer");
  page.text("  by hand: the formulas above (planar_2r). Lagrange: the general code, any serial arm, M from\n"
            "  the link Jacobians, C from the Christoffel symbols, G = ∂u/∂q, all by exact autodiff.\n"
            "  Newton-Euler: rne for τ, the composite-rigid-body M, coriolis and gravload.");
  const LagrangeTerms lt = lagrange_terms(arm, q, qd);
  const VecX tau_lagrange = lagrange_inverse_dynamics(arm, q, qd, qdd);
  RneOptions rigid;
  rigid.friction = false;
  const VecX tau_ne = rne(arm, q, qd, qdd, rigid);
  const MatX M_ne = inertia(arm, q), C_ne = coriolis(arm, q, qd);
  const VecX G_ne = gravload(arm, q);
  page.text("  " + std::string(10, ' ') + right("by hand", 10) + right("Lagrange", 10) + right("Newton-Euler", 14) +
            right("Lagrange − NE", 17) + right("by hand − Lagrange", 21));
  nlohmann::json rows = nlohmann::json::array();
  double worst_lagrange_ne = 0, worst_hand_lagrange = 0;
  const auto row = [&](const std::string& name, double hand, double lag, double ne, const char* unit) {
    const double d_ln = std::abs(lag - ne), d_hl = std::abs(hand - lag);
    worst_lagrange_ne = std::max(worst_lagrange_ne, d_ln);
    worst_hand_lagrange = std::max(worst_hand_lagrange, d_hl);
    page.text("  " + lesson::pad(name, 10) + cell(hand) + cell(lag) + right(cell(ne), 14) + right(error_size(d_ln), 17) +
              right(error_size(d_hl), 21) + "   " + unit);
    rows.push_back({{"name", name}, {"by_hand", hand}, {"lagrange", lag}, {"newton_euler", ne}});
  };
  for (int i = 0; i < 2; ++i) row("τ" + lesson::sub(std::to_string(i + 1)), t.tau(i), tau_lagrange(i), tau_ne(i), "N·m");
  for (int i = 0; i < 2; ++i)
    for (int k = i; k < 2; ++k)
      row("M" + lesson::sub(std::to_string(i + 1) + std::to_string(k + 1)), t.M(i, k), lt.M(i, k), M_ne(i, k), "kg·m²");
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k)
      row("C" + lesson::sub(std::to_string(i + 1) + std::to_string(k + 1)), t.C(i, k), lt.C(i, k), C_ne(i, k), "N·m·s");
  for (int i = 0; i < 2; ++i) row("G" + lesson::sub(std::to_string(i + 1)), t.G(i), lt.G(i), G_ne(i), "N·m");
  page.text(fmt::format("  Largest difference: {} between Lagrange and Newton-Euler, {} between the hand\n"
                        "  derivation and the general code: rounding, the last digits of a double.",
                        error_size(worst_lagrange_ne), error_size(worst_hand_lagrange)));
  const bool agrees = agrees_with(t.tau, tau_ne) && agrees_with(t.M, M_ne) && agrees_with(t.C, C_ne) &&
                      agrees_with(t.G, G_ne);
  doc["agrees"] = agrees;
  if (!agrees) throw std::runtime_error("the hand derivation and Newton-Euler disagree beyond rounding");
  doc["comparison"] = rows;
  doc["tau"] = {{"by_hand", v2(t.tau)}, {"lagrange", cli::json_vector(tau_lagrange)},
                {"newton_euler", cli::json_vector(tau_ne)}};
  doc["lagrange_terms"] = {{"M", cli::json_rows(lt.M)}, {"C", cli::json_rows(lt.C)}, {"G", cli::json_vector(lt.G)}};
  doc["newton_euler_terms"] = {{"M", cli::json_rows(M_ne)}, {"C", cli::json_rows(C_ne)}, {"G", cli::json_vector(G_ne)}};
  doc["largest_difference"] = {{"lagrange_vs_newton_euler", worst_lagrange_ne}, {"by_hand_vs_lagrange", worst_hand_lagrange}};

  page.section(fmt::format("Energy is conserved: fdyn with τ = 0 from (θ, θ̇) for {} s", typed(a.duration)));
  FdynOptions free_swing;
  free_swing.dynamics.friction = false;
  free_swing.abs_tol = free_swing.rel_tol = 1e-10;
  free_swing.samples = 201;
  page.text(fmt::format("  With no torque and no friction the arm swings freely, trading k for u; k + u stays put up to\n"
                        "  the integrator's error (Dormand-Prince 5(4), tolerances {} absolute, {} relative).",
                        error_size(free_swing.abs_tol), error_size(free_swing.rel_tol)));
  const FdynResult swing = fdyn(arm, a.duration, q, qd, nullptr, free_swing);
  page.text("  " + right("t (s)", 7) + " " + right("θ₁", 10) + right("θ₂", 10) + right("k", 10) + right("u", 10) +
            right("k + u", 10) + right("k + u − E₀", 14));
  const EnergyAudit audit = energy_audit(arm, swing);  // the same audit as lib's fdyn test
  nlohmann::json times = nlohmann::json::array(), ks = nlohmann::json::array(), us = nlohmann::json::array();
  for (Eigen::Index s = 0; s < swing.t.size(); ++s) {
    const double k = audit.kinetic(s), u = audit.potential(s), E = k + u;
    times.push_back(swing.t(s));
    ks.push_back(k);
    us.push_back(u);
    if (s % 25 == 0)
      page.text(fmt::format("  {:>7} {}{}{}{}{}{}  J", format_number(swing.t(s), NumberStyle::decimals(3)),
                            cell(swing.q(s, 0)), cell(swing.q(s, 1)),
                            cell(k), cell(u), cell(E), right(error_size(E - audit.E0), 14)));
  }
  page.text(fmt::format("  Largest drift |k + u − E₀| = {} J over {} samples, while {} J is traded between k\n"
                        "  and u. The stated bound, {} of the energy traded plus rounding ({} |E₀|), is {} J:\n"
                        "  {}.",
                        error_size(audit.drift), swing.t.size(), format_number(audit.scale), error_size(energy_drift_allowed),
                        error_size(energy_rounding_allowed), error_size(audit.bound),
                        audit.conserved() ? "it holds; a wrong term in M, C or G would break it at the first digit"
                                          : "it is BROKEN: check M, C and G"));
  doc["energy"] = {{"t", times}, {"k", ks},           {"u", us},
                   {"drift", audit.drift}, {"scale", audit.scale}, {"bound", audit.bound}};

  page.try_this("--qd 0,0 --qdd 0,0 leaves only gravity: τ = G(θ). --q 1.5708,0 holds the arm straight\n"
                "up, where G vanishes; --qd 3,0 swings it harder: the drift stays at the integrator's level.");
  // The figure compares Newton-Euler and Lagrange along this run's free swing of the arm.
  lesson::FigureState drawn;
  drawn.robot = std::make_shared<const Model>(arm);
  lesson::FigureState::Motion motion{swing.t, swing.q, swing.qd,
                                     MatX(swing.q.rows(), swing.q.cols()),
                                     fmt::format("this lesson's free swing ({} s)", typed(a.duration))};
  for (Eigen::Index s = 0; s < swing.t.size(); ++s)
    motion.qdd.row(s) = accel(arm, swing.q.row(s).transpose(), swing.qd.row(s).transpose(),
                              VecX::Zero(arm.n()), free_swing.dynamics)
                            .transpose();
  drawn.motion = std::move(motion);
  lesson::write_figures(a.figures, {"ne-vs-lagrange"}, drawn);
  return page.finish();
}

/// The RP arm's parameters: the example's, with the options' changes.
PlanarRpParameters rp_parameters(const Args& a) {
  PlanarRpParameters p = examples::planar_rp_arm().parameters;
  double* const fields[] = {&p.m1, &p.m2, &p.lc1, &p.I1, &p.I2, &p.g};
  for (std::size_t i = 0; i < std::size(rp_names); ++i) *fields[i] = given_or(a, rp_names[i], *fields[i]);
  return p;
}

/// The RP arm's derivation (planar_rp.hpp) step by step, then against Newton-Euler and the
/// general Lagrange code on the same arm's model (planar_rp_robot).
int run_rp(const Args& a) {
  if (a.robot_given) throw cli::UsageError("--robot picks a two-link arm; --mechanism rp builds its own arm from --m1 ... --g");
  for (const char* name : {"l1", "lc2"})
    if (a.parameters.count(name))
      throw cli::UsageError(fmt::format("--{} is a two-link parameter; the RP arm has --m1 --m2 --lc1 --I1 --I2 --g", name));
  const examples::PlanarRpArm& e = examples::planar_rp_arm();
  const PlanarRpParameters p = rp_parameters(a);
  const Model arm = [&] {
    try {
      return Model(planar_rp_robot(p));
    } catch (const std::invalid_argument& x) {
      throw option_error(x);
    }
  }();
  const VecX q = a.q.empty() ? VecX(e.q) : cli::joint_vector(arm, a.q, "--q");
  const VecX qd = cli::joint_vector(arm, a.qd, "--qd"), qdd = cli::joint_vector(arm, a.qdd, "--qdd");
  const PlanarRpTerms t = planar_rp_dynamics(p, q, qd, qdd);
  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  doc = {{"lesson", "lagrange"}, {"mechanism", "rp"}, {"q", cli::json_vector(q)}, {"qd", cli::json_vector(qd)},
         {"qdd", cli::json_vector(qdd)}};
  doc["parameters"] = {{"m1", p.m1}, {"m2", p.m2}, {"lc1", p.lc1}, {"I1", p.I1}, {"I2", p.I2}, {"g", p.g}};
  page.title("Lesson 5 — The Lagrangian formulation: L = k − u, the RP arm");
  page.text("A revolute joint θ at the base and a prismatic joint that slides link 2 along the arm: q = (θ, d),\n"
            "d from joint 1's axis to link 2's centre of mass. The same recipe as for the two-link arm:");
  page.equation("d/dt ∂L/∂q̇ − ∂L/∂q = τ");
  page.section("The planar RP arm");
  page.text(fmt::format("  m₁ = {} kg, m₂ = {} kg   lc₁ = {} m   I₁ = {}, I₂ = {} kg·m²   g = {} m/s², along −y₀",
                        typed(p.m1), typed(p.m2), typed(p.lc1), typed(p.I1), typed(p.I2), typed(p.g)));
  page.vector("q = (θ, d)", q, "rad, m", a.q.empty() ? "--q, default the courseware's example" : "--q");
  page.vector("q̇", qd, "rad/s, m/s", "--qd");
  page.vector("q̈", qdd, "rad/s², m/s²", "--qdd");
  page.section("Step 1: the energies");
  page.text("  Link 2's centre moves at d θ̇ across the arm and ḋ along it; both links turn at θ̇:");
  page.equation("k = ½ (m₁ lc₁² + I₁ + I₂ + m₂ d²) θ̇² + ½ m₂ ḋ²");
  page.equation("u = (m₁ lc₁ + m₂ d) g sin θ       (zero at joint 1's height)");
  page.text(fmt::format("  k = {} J   u = {} J   L = k − u = {} J", format_number(t.k), format_number(t.u), format_number(t.L)));
  const EulerLagrangeTerms el = euler_lagrange_terms(arm, q, qd, qdd);
  const auto step = [&](const std::string& label, const Eigen::Vector2d& by_hand, const VecX& general, const std::string& unit) {
    page.text("  " + lesson::pad(label, 12) + "= " + pair(by_hand) + " " + unit + "   general code (autodiff): " +
              error_size(largest_difference(general, by_hand)) + " apart");
  };
  page.section("Step 2: ∂L/∂q̇, its time derivative and ∂L/∂q (u does not depend on q̇)");
  page.equation("∂L/∂θ̇ = (m₁ lc₁² + I₁ + I₂ + m₂ d²) θ̇,   ∂L/∂ḋ = m₂ ḋ");
  step("∂L/∂q̇", t.dL_dqd, el.dL_dqd, "");
  page.equation("d/dt ∂L/∂θ̇ = (m₁ lc₁² + I₁ + I₂ + m₂ d²) θ̈ + 2 m₂ d ḋ θ̇,   d/dt ∂L/∂ḋ = m₂ d̈");
  step("d/dt ∂L/∂q̇", t.ddt_dL_dqd, el.ddt_dL_dqd, "");
  page.equation("∂L/∂θ = −(m₁ lc₁ + m₂ d) g cos θ,   ∂L/∂d = m₂ d θ̇² − m₂ g sin θ");
  step("∂L/∂q", t.dL_dq, el.dL_dq, "");
  page.section("Step 3: τ = M(q) q̈ + C(q, q̇) q̇ + G(q), C from the Christoffel symbols");
  page.text("  Only M₁₁ depends on q, through d: ∂M₁₁/∂d = 2 m₂ d, and the Christoffel sums give C.");
  page.equation("M = [ m₁lc₁² + I₁ + I₂ + m₂d²   0 ;  0   m₂ ],   C = [ m₂dḋ   m₂dθ̇ ;  −m₂dθ̇   0 ]");
  page.equation("G = [ (m₁lc₁ + m₂d) g cos θ ;  m₂ g sin θ ],   τ₂ = m₂d̈ − m₂dθ̇² + m₂g sin θ");
  page.matrix("M(q)", t.M, "");
  page.matrix("C(q, q̇)", t.C, "");
  page.vector("G(q)", t.G, "N·m, N");
  page.vector("τ", t.tau, "N·m, N");
  doc["closed_form"] = {{"k", t.k}, {"u", t.u}, {"L", t.L}, {"dL_dqd", v2(t.dL_dqd)}, {"ddt_dL_dqd", v2(t.ddt_dL_dqd)},
                        {"dL_dq", v2(t.dL_dq)}, {"M", cli::json_rows(t.M)}, {"C", cli::json_rows(t.C)}, {"G", v2(t.G)},
                        {"tau", v2(t.tau)}};
  RneOptions rigid;
  rigid.friction = false;
  const VecX tau_ne = rne(arm, q, qd, qdd, rigid);
  const MatX M_ne = inertia(arm, q), C_ne = coriolis(arm, q, qd);
  const VecX G_ne = gravload(arm, q);
  const LagrangeTerms lt = lagrange_terms(arm, q, qd);
  page.section("Three derivations, one answer");
  const double worst = std::max({largest_difference(t.tau, tau_ne), largest_difference(t.M, M_ne),
                                 largest_difference(t.C, C_ne), largest_difference(t.G, G_ne)});
  const double worst_general = std::max({largest_difference(t.tau, lagrange_inverse_dynamics(arm, q, qd, qdd)),
                                         largest_difference(t.M, lt.M), largest_difference(t.C, lt.C),
                                         largest_difference(t.G, lt.G)});
  const bool agrees = agrees_with(t.tau, tau_ne) && agrees_with(t.M, M_ne) && agrees_with(t.C, C_ne) && agrees_with(t.G, G_ne);
  page.vector("τ by rne", tau_ne, "N·m, N", "Newton-Euler on the same arm's model");
  page.text(fmt::format("  Largest difference in τ, M, C and G: {} from Newton-Euler (rne, the CRBA, coriolis,\n"
                        "  gravload), {} from the general Lagrange code. The bound is {} + {} |value|: {}.",
                        error_size(worst), error_size(worst_general), error_size(derivation_abs_tol),
                        error_size(derivation_rel_tol), agrees ? "they agree" : "BROKEN"));
  doc["newton_euler"] = {{"tau", cli::json_vector(tau_ne)}, {"M", cli::json_rows(M_ne)}, {"C", cli::json_rows(C_ne)},
                         {"G", cli::json_vector(G_ne)}};
  doc["lagrange_general"] = {{"M", cli::json_rows(lt.M)}, {"C", cli::json_rows(lt.C)}, {"G", cli::json_vector(lt.G)}};
  doc["largest_difference"] = {{"by_hand_vs_newton_euler", worst}, {"by_hand_vs_lagrange", worst_general}};
  doc["agrees"] = agrees;
  if (!agrees) throw std::runtime_error("the hand derivation and Newton-Euler disagree beyond rounding");
  page.try_this("--m2 5 --q 0,1 makes the slide heavy and long: watch M₁₁ and the centrifugal −m₂dθ̇² in τ₂.\n"
                "--g 0 leaves only M and C.");
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "lesson-lagrange"); code >= 0) return code;
  Args a;
  const Model arm(
      load_robot("twolink").robot);  // the defaults' numbers, as the lesson will use them
  const Planar2rParameters p = examples::lagrange_arm().parameters;  // twolink's, or the student's own
  const VecX qn = cli::joint_vector(arm, "", "--q");
  CLI::App app(
      fmt::format(
          "Lesson 5: the Lagrangian L = k − u of the planar two-link arm derived step by step, "
          "the\n"
          "same M, C, G and τ from the general Lagrange code and from Newton-Euler, and k + u "
          "along fdyn.\n"
          "Default: {} ({} kg, {} m links) at qn = [{}], θ̇ = [{}], θ̈ = [{}]. --mechanism rp derives\n"
          "the planar RP arm instead; --m1 ... --g change either arm, checked against Newton-Euler.",
          examples::selected_examples().student.empty() ? "twolink" : "your own two-link arm", typed(p.m1), typed(p.l1),
          format_row(qn), a.qd, a.qdd),
      "lesson-lagrange");
  app.add_option("--q", a.q, "θ₁,θ₂ (rad) or a named configuration (default qn)");
  app.add_option("--qd", a.qd, "θ̇1,θ̇2 (rad/s)")->capture_default_str();
  app.add_option("--qdd", a.qdd, "θ̈1,θ̈2 (rad/s²)")->capture_default_str();
  app.add_option("--duration", a.duration, "length of the fdyn run (s)")->capture_default_str();
  cli::add_robot_options(app, a.robot);
  app.add_option("--mechanism", a.mechanism, "2r: the planar two-link arm; rp: a revolute joint and a slide along the arm")
      ->check(CLI::IsMember({"2r", "rp"}))
      ->capture_default_str();
  std::map<std::string, double> values;
  for (std::size_t i = 0; i < std::size(two_link_names); ++i)
    app.add_option(std::string("--") + two_link_names[i], values[two_link_names[i]],
                   std::string(parameter_help[i]) + "; default the robot's, or the RP example's");
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  a.robot_given = app.count("--robot") > 0;
  for (const char* name : two_link_names)
    if (app.count(std::string("--") + name)) a.parameters[name] = values[name];
  return cli::guarded("lesson-lagrange", [&] { return run(a); });
}
