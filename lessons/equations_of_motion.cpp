// Lesson 4: the equations of motion Q = M(q)q̈ + C(q,q̇)q̇ + F(q̇) + G(q) + J(q)ᵀW, term by term,
// as the lecture's toolbox session shows them (lecture: "Rigid-Body Equations of Motions").
#include <fmt/format.h>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "commentary.hpp"
#include "lesson.hpp"

using namespace dynlab;

namespace {

/// The lecture's toolbox session (dynlab/examples): the defaults of this lesson.
const examples::ToolboxSession& session() {
  return examples::toolbox_session();
}

struct Args {
  std::string figures;  ///< --figures DIR
  cli::RobotOptions robot;
  std::string q, qd_coriolis,
      payload = fmt::format("{},{},{},{}", session().payload_mass, session().payload_offset.x(),
                            session().payload_offset.y(), session().payload_offset.z());
  int steps = session().jtraj_steps;
  bool json = false;
};

/// How the figures name the pose: a configuration's own name ("q<sub>n</sub>"), or plain q.
std::string pose_label(const Model& m, const std::string& text) {
  const std::string name = text.empty() ? (m.robot().configuration("qn")   ? "qn"
                                           : m.robot().configuration("qz") ? "qz"
                                                                           : "")
                                        : text;
  if (name.size() > 1 && name[0] == 'q' && m.robot().configuration(name))
    return "q<sub>" + name.substr(1) + "</sub>";
  return "q";
}

int run(const Args& a) {
  const Model m = cli::load_model(a.robot);
  const VecX q = cli::joint_vector(m, a.q, "--q");
  const VecX zero = VecX::Zero(m.n());
  VecX e1 = zero, e3 = zero;
  e1(0) = 1;
  e3(std::min(session().coriolis_joint, m.n() - 1)) = 1;  // the lecture's q̇ = e₃
  const VecX qd_c = a.qd_coriolis.empty() ? e3 : cli::joint_vector(m, a.qd_coriolis, "--qd");
  RneOptions no_gravity;
  no_gravity.gravity = Vec3::Zero();

  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  doc = {{"lesson", "equations-of-motion"}, {"robot", m.robot().name}, {"q", cli::json_vector(q)}};
  page.title("Lesson 4 — The equations of motion, the toolbox session replayed");
  page.equation("Q = M(q) q̈ + C(q, q̇) q̇ + F(q̇) + G(q) + J(q)ᵀ W");
  const std::string default_pose = m.robot().configuration("qn")   ? "qn"
                                   : m.robot().configuration("qz") ? "qz, it has no qn"
                                                                   : "zeros, it names no pose";
  page.text(fmt::format("{} at q = [{} ] ({}).", m.robot().name, [&] {
    std::string s;
    for (Eigen::Index i = 0; i < q.size(); ++i) s += lesson::cell(q(i));
    return s;
  }(), a.q.empty() ? "default " + default_pose : "--q " + a.q));

  page.section("rne(q, qz, qz): at rest only gravity needs torque — the G(q) term");
  const VecX tau_rest = rne(m, q, zero, zero);
  const std::string tau_unit = lesson::joint_units(m, "N·m", "N");
  page.vector("Q", tau_rest, tau_unit);
  page.vector("Q, g = 0", rne(m, q, zero, zero, no_gravity), tau_unit, "'gravity', [0 0 0]: nothing to hold up");
  doc["rne_rest"] = cli::json_vector(tau_rest);
  doc["rne_rest_no_gravity"] = cli::json_vector(rne(m, q, zero, zero, no_gravity));

  const VecX* qz = m.robot().configuration("qz");
  const VecX* qr = m.robot().configuration("qr");
  if (qz && qr) {
    page.section(fmt::format("jtraj(qz, qr, {}) and the gravity torques along it: rne(q, 0*q, 0*q)", a.steps));
    const Trajectory tr = jtraj(*qz, *qr, a.steps);
    const MatX Z = MatX::Zero(tr.q.rows(), m.n());
    const MatX Q = rne_trajectory(m, tr.q, Z, Z);
    page.matrix("q", tr.q, lesson::joint_units(m, "rad", "m"));
    page.matrix("Q", Q, tau_unit);
    page.text("  " + lesson::heaviest_joint(Q) + ".");
    doc["jtraj_q"] = cli::json_rows(tr.q);
    doc["jtraj_rne"] = cli::json_rows(Q);
  }

  page.section(fmt::format(
      "rne(q, [1 0 … 0], qz, 'gravity', [0 0 0]): joint 1 turning at {} rad/s",
      format_number(e1(0), NumberStyle::shortest())));
  const VecX tau_spin = rne(m, q, e1, zero, no_gravity);
  page.vector("Q", tau_spin, tau_unit, lesson::spin_breakdown(tau_spin, friction(m, e1), 0));
  doc["rne_spin"] = cli::json_vector(tau_spin);

  page.section("gravload(q): the gravity term G(q)");
  const VecX G = gravload(m, q);
  page.vector("G", G, tau_unit);
  page.vector("gravity", m.robot().gravity, "m/s²", "the base's upward acceleration");
  doc["gravload"] = cli::json_vector(G);

  page.section("inertia(q): the inertia matrix M(q), motor inertia G²Jm on the diagonal");
  const MatX M = inertia(m, q);
  page.matrix("M", M, "kg·m²");
  doc["inertia"] = cli::json_rows(M);

  page.section("coriolis(q, q̇): the Coriolis and centripetal matrix C(q, q̇)");
  const MatX C = coriolis(m, q, qd_c);
  page.vector("q̇", qd_c, lesson::joint_units(m, "rad/s", "m/s"));
  page.matrix("C", C, lesson::joint_units(m, "N·m·s", "N·s"));
  doc["coriolis_qd"] = cli::json_vector(qd_c);
  doc["coriolis"] = cli::json_rows(C);

  page.section("friction: the link dyn display of joint 1, and F(q̇)");
  const LinkDynamics& dyn = m.robot().links[0].dyn;
  // As p560.links(1).dyn prints them: 4 significant digits (G = −62.61 of the model's −62.6111).
  const auto as_displayed = [](double value) { return format_number(value, NumberStyle::significant(4)); };
  page.text(fmt::format("  Jm = {}   Bm = {}   Tc = {} (+) {} (-)   G = {}", as_displayed(dyn.Jm),
                        as_displayed(dyn.B), as_displayed(dyn.Tc_pos), as_displayed(dyn.Tc_neg),
                        as_displayed(dyn.G)));
  page.equation("τ_f = −|G| (B |G| q̇ + Tc)      Tc = Tc⁺ for q̇ > 0, Tc⁻ for q̇ < 0");
  page.equation("F(q̇) = −τ_f      (rne adds −τ_f: the torque that overcomes friction)");
  const VecX F1 = friction(m, e1);
  page.vector("τ_f(q̇ = e₁)", F1, "N·m", fmt::format("= −({} + {})", format_number(m.body(0).B_link),
                                                        format_number(m.body(0).Tc_pos_link)));
  doc["friction_e1"] = cli::json_vector(F1);
  doc["link1_dyn"] = {{"Jm", dyn.Jm}, {"B", dyn.B}, {"Tc", {dyn.Tc_pos, dyn.Tc_neg}}, {"G", dyn.G}};

  page.section("payload(" + a.payload + "): the last link's mass and COM are replaced");
  const VecX p = cli::fixed_vector(a.payload, 4, "--payload-effect");
  const Model loaded(with_payload(m.robot(), p(0), Vec3(p(1), p(2), p(3))));
  const MatX M_loaded = inertia(loaded, q);
  page.matrix("M_loaded", M_loaded, "kg·m²");
  page.matrix("M_loaded − M", M_loaded - M, "kg·m²");
  doc["inertia_loaded"] = cli::json_rows(M_loaded);

  page.section("[Q, Wb] = rne(q, qz, qz) with the payload: the base wrench");
  NewtonEulerData d;
  rne(loaded, q, zero, zero, {}, d);
  page.vector("Wb", d.base_wrench, "N, N·m", "what the base exerts on link 1, frame {0}");
  // Wb is in frame {0}: so is the gravity its weight component is found along.
  page.text("  " + lesson::base_load(d.base_wrench, loaded.gravity_base(), loaded.total_mass(), true) + ".");
  doc["base_wrench"] = cli::json_vector(d.base_wrench);
  doc["total_mass_loaded"] = loaded.total_mass();

  {
    // Suggest twice this run's payload, and qr only where gravity there really needs little torque.
    std::string hint = fmt::format("--payload-effect {} doubles both the payload's mass and its offset: watch M₁₁\n"
                                   "and the base moment grow",
                                   format_row(2 * p, NumberStyle::shortest(), ","));
    if (qr && gravload(m, *qr).norm() < 0.1 * G.norm())
      hint += fmt::format(";\n--q qr points the arm straight up, where gravity needs {} N·m at most",
                          format_number(gravload(m, *qr).cwiseAbs().maxCoeff(), NumberStyle::decimals(1)));
    page.try_this(hint + ".");
  }
  // The figures draw this run: its robot, pose, Coriolis velocity, payload and trajectory.
  lesson::FigureState drawn;
  drawn.session = session();
  drawn.session->robot = m.robot().name;
  drawn.session->jtraj_steps = a.steps;
  drawn.session->payload_mass = p(0);
  drawn.session->payload_offset = Vec3(p(1), p(2), p(3));
  drawn.robot = std::make_shared<const Model>(m);
  drawn.q = q;
  drawn.qd = qd_c;
  drawn.q_label = pose_label(m, a.q);
  std::vector<std::string> names{"inertia-qn", "payload-effect", "coriolis-qn", "friction-joint1",
                                 "base-wrench"};
  if (qz && qr)
    names.insert(names.begin(), {"jtraj", "gravity-torques"});  // a trajectory from qz to qr
  lesson::write_figures(a.figures, names, drawn);
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "lesson-equations-of-motion"); code >= 0) return code;
  CLI::App app(fmt::format("Lesson 4: the lecture's toolbox session, each term of Q = Mq̈ + Cq̇ + F "
                           "+ G + JᵀW in turn.\n"
                           "Default: the {} at {}, exactly the lecture's commands.",
                           load_robot(session().robot).robot.display_name(),
                           session().configuration),
               "lesson-equations-of-motion");
  Args a;
  cli::add_robot_options(app, a.robot);
  app.add_option("--q", a.q, "joint coordinates (default qn)");
  app.add_option("--qd", a.qd_coriolis,
                 fmt::format("q̇ for the Coriolis matrix (default the lecture's: joint {} at 1 rad/s, the others 0)",
                             session().coriolis_joint + 1));
  app.add_option("--payload-effect", a.payload,
                 "M,X,Y,Z of the payload section (default: the lecture's)")
      ->capture_default_str();
  app.add_option("--steps", a.steps, "jtraj steps")->capture_default_str()->check(CLI::Range(2, 1000));
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-equations-of-motion", [&] { return run(a); });
}
