#include "dynlab/grader/case_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/torque_terms.hpp"
#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/joint_range.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::grader {

namespace {

/// g of the random planar arms' cases: lib's default gravity (Robot::gravity), not a copy of its value.
double standard_g() { return Robot().gravity.norm(); }

/// Whose worked example a case note names: the lecture's, or the selected student's variant of it
/// (select_examples), so that a student's cases do not call their numbers the lecture's.
std::string whose_example() {
  const std::string& id = examples::selected_examples().student;
  return id.empty() ? "the lecture's" : "student " + id + "'s";
}

/// A portable random stream: the same numbers with every standard library.
class Random {
 public:
  explicit Random(unsigned seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  double uniform(double lo, double hi) {  // splitmix64
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  VecX vector(int n, double scale) {
    VecX v(n);
    for (int i = 0; i < n; ++i) v(i) = uniform(-scale, scale);
    return v;
  }
  Mat3 rotation() {
    const Vec3 rpy(uniform(-M_PI, M_PI), uniform(-M_PI / 2, M_PI / 2), uniform(-M_PI, M_PI));
    return rpy_to_matrix(rpy);
  }

 private:
  std::uint64_t state_;
};

// A case's vectors and matrices through dynlab's one Eigen<->JSON codec (non-finite refused).
json j(const VecX& v) { return to_json_vector(v); }
json j(const MatX& m) { return to_json_rows(m); }

const Model& model(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& slot = cache[name];
  if (!slot) slot = std::make_unique<Model>(load_robot(name).robot);
  return *slot;
}

VecX config(const std::string& robot, const std::string& name) { return *model(robot).robot().configuration(name); }

VecX random_q(Random& r, const Model& m) {
  VecX q(m.n());
  for (int i = 0; i < m.n(); ++i) {
    const JointLimits range = joint_range(m.robot().links[static_cast<std::size_t>(i)]);
    q(i) = r.uniform(range.lower, range.upper);
  }
  return q;
}

struct Builder {
  std::vector<CaseSet> sets{2};
  void add(bool hidden, const std::string& id, const std::string& function, json inputs, const std::string& note = "",
           double weight = 1) {
    sets[hidden ? 1 : 0].cases.push_back({id, function, weight, note, std::move(inputs), json::object()});
  }
};

void rigid_body(Builder& b, Random& r) {
  const examples::RotatingBody& e = examples::rotating_body();
  b.add(false, "worked-example", "point_acceleration",
        {{"A_vdot_BORG", j(VecX(e.body.vdot))}, {"A_omega_B", j(VecX(e.body.omega))},
         {"A_omegadot_B", j(VecX(e.body.omegadot))}, {"A_R_B", j(MatX(e.body.R))}, {"B_Q", j(VecX(e.point.position))}},
        "the worked example (dynlab/examples): Q on an arm that turns and speeds up on a moving cart");
  b.add(false, "worked-example", "angular_acceleration",
        {{"A_omega_B", j(VecX(e.body.omega))}, {"A_omegadot_B", j(VecX(e.body.omegadot))}, {"A_R_B", j(MatX(e.body.R))},
         {"B_omega_C", j(VecX(e.wheel_omega))}, {"B_omegadot_C", j(VecX(e.wheel_omegadot))}},
        "the worked example (dynlab/examples): the wheel {C} spinning on the arm {B}");
  const Mat3 I = Mat3::Identity();
  b.add(false, "disc-centripetal", "point_acceleration",
        {{"A_vdot_BORG", j(VecX(Vec3::Zero()))}, {"A_omega_B", j(VecX(Vec3(0, 0, 2)))}, {"A_omegadot_B", j(VecX(Vec3::Zero()))},
         {"A_R_B", j(MatX(I))}, {"B_Q", j(VecX(Vec3(1, 0, 0)))}},
        "a disc spinning at 2 rad/s: only the centripetal term");
  b.add(false, "disc-speeding-up", "point_acceleration",
        {{"A_vdot_BORG", j(VecX(Vec3(0.5, 0, 0)))}, {"A_omega_B", j(VecX(Vec3(0, 0, 2)))},
         {"A_omegadot_B", j(VecX(Vec3(0, 0, 1)))}, {"A_R_B", j(MatX(rot_z(0.3).R))}, {"B_Q", j(VecX(Vec3(0.5, 0, 0)))}},
        "origin, tangential and centripetal terms together");
  for (int k = 0; k < 4; ++k)
    b.add(k >= 1, fmt::format("random-{}", k + 1), "point_acceleration",
          {{"A_vdot_BORG", j(r.vector(3, 2))}, {"A_omega_B", j(r.vector(3, 3))}, {"A_omegadot_B", j(r.vector(3, 3))},
           {"A_R_B", j(MatX(r.rotation()))}, {"B_Q", j(r.vector(3, 1))}});
  b.add(false, "spinning-wheel-on-turntable", "angular_acceleration",
        {{"A_omega_B", j(VecX(Vec3(0, 0, 1)))}, {"A_omegadot_B", j(VecX(Vec3::Zero()))}, {"A_R_B", j(MatX(I))},
         {"B_omega_C", j(VecX(Vec3(0, 2, 0)))}, {"B_omegadot_C", j(VecX(Vec3::Zero()))}},
        "the cross term alone: z × 2y = -2x");
  for (int k = 0; k < 4; ++k)
    b.add(k >= 1, fmt::format("random-{}", k + 1), "angular_acceleration",
          {{"A_omega_B", j(r.vector(3, 3))}, {"A_omegadot_B", j(r.vector(3, 3))}, {"A_R_B", j(MatX(r.rotation()))},
           {"B_omega_C", j(r.vector(3, 3))}, {"B_omegadot_C", j(r.vector(3, 3))}});
}

void inertia_tensors(Builder& b, Random& r) {
  const examples::SolidBox& box = examples::box();
  b.add(false, "worked-example-box", "box_inertia",
        {{"m", box.mass}, {"a", box.size.x()}, {"b", box.size.y()}, {"c", box.size.z()}},
        "the worked example's box (dynlab/examples)");
  b.add(false, "worked-example-box-corner", "parallel_axis",
        {{"I_C", j(MatX(box.mass_properties().I_com))}, {"m", box.mass}, {"P_C", j(VecX(-box.about))}},
        "the worked example's box about its corner: P_C is the centre seen from the corner");
  b.add(false, "box-12kg-1x2x3", "box_inertia", {{"m", 12.0}, {"a", 1.0}, {"b", 2.0}, {"c", 3.0}}, "diag(13, 10, 5)");
  b.add(false, "cube", "box_inertia", {{"m", 2.0}, {"a", 0.1}, {"b", 0.1}, {"c", 0.1}});
  for (int k = 0; k < 3; ++k)
    b.add(k >= 1, fmt::format("random-{}", k + 1), "box_inertia",
          {{"m", r.uniform(0.1, 20)}, {"a", r.uniform(0.01, 2)}, {"b", r.uniform(0.01, 2)}, {"c", r.uniform(0.01, 2)}});
  const Robot& puma = model("puma560").robot();
  b.add(false, "puma-link3-about-frame-origin", "parallel_axis",
        {{"I_C", j(MatX(puma.links[2].dyn.I))}, {"m", puma.links[2].dyn.m}, {"P_C", j(VecX(puma.links[2].dyn.r))}},
        "the Puma 560's link 3 tensor moved to its frame's origin");
  for (int k = 0; k < 3; ++k) {
    const Mat3 R = r.rotation();
    const Vec3 d(r.uniform(0.1, 1), r.uniform(0.1, 1), r.uniform(0.1, 1));
    b.add(k >= 1, fmt::format("random-{}", k + 1), "parallel_axis",
          {{"I_C", j(MatX(R * d.asDiagonal() * R.transpose()))}, {"m", r.uniform(0.5, 5)}, {"P_C", j(r.vector(3, 1))}},
          "a rotated tensor with products of inertia");
  }
}

void newton_euler(Builder& b, Random& r) {
  struct State {
    std::string id, robot, note;
    VecX q, qd, qdd;
    bool hidden;
  };
  std::vector<State> states;
  // The lecture's toolbox session (dynlab/examples): its robot, pose and trajectory.
  const examples::ToolboxSession& tb = examples::toolbox_session();
  const int n = model(tb.robot).n();
  const VecX zero = VecX::Zero(n);
  const std::string pose = tb.robot + "-" + tb.configuration;
  states.push_back({pose + "-rest", tb.robot, "the lecture's rne(" + tb.configuration + ", qz, qz)",
                    config(tb.robot, tb.configuration), zero, zero, false});
  const Trajectory tr = jtraj(config(tb.robot, tb.jtraj_from), config(tb.robot, tb.jtraj_to), tb.jtraj_steps);
  const std::string jtraj_call = "jtraj(" + tb.jtraj_from + ", " + tb.jtraj_to + ", " + std::to_string(tb.jtraj_steps) + ")";
  states.push_back({tb.robot + "-jtraj-row5", tb.robot, "row 5 of the lecture's " + jtraj_call, tr.q.row(4).transpose(),
                    zero, zero, false});
  VecX e1 = zero;
  e1(0) = 1;
  states.push_back({pose + "-joint1-spinning", tb.robot, "the lecture's qd = [1 0 0 0 0 0]", config(tb.robot, tb.configuration),
                    e1, zero, false});
  const VecX z6 = VecX::Zero(6);
  states.push_back({"puma560-qz-singular", "puma560", "qz: a singular pose (wrist axes 4 and 6 aligned)", z6,
                    r.vector(6, 1), r.vector(6, 2), true});
  for (int k = 0; k < 3; ++k) {
    const Model& m = model("puma560");
    states.push_back({fmt::format("puma560-random-{}", k + 1), "puma560", "a random state within the joint limits",
                      random_q(r, m), r.vector(6, 2), r.vector(6, 3), k >= 1});
  }
  for (const char* robot : {"twolink", "puma560akb", "stanford"}) {
    const Model& m = model(robot);
    const std::string note = std::string(robot) == "stanford" ? "a prismatic joint (joint 3)"
                             : std::string(robot) == "puma560akb" ? "modified DH frames" : "the planar two-link arm";
    states.push_back({std::string(robot) + "-random", robot, note, random_q(r, m), r.vector(m.n(), 1.5), r.vector(m.n(), 2),
                      std::string(robot) == "puma560akb"});
  }
  for (const State& s : states) {
    const Model& m = model(s.robot);
    RneOptions rigid;
    rigid.friction = false;
    rigid.motor_inertia = false;
    const bool no_gravity = s.id == pose + "-joint1-spinning";
    if (no_gravity) rigid.gravity = Vec3::Zero();
    const Vec3 g0 = no_gravity ? Vec3::Zero() : m.gravity_base();
    json state = {{"robot", s.robot}, {"q", j(s.q)}, {"qd", j(s.qd)}, {"qdd", j(s.qdd)}};
    json outward = state;
    outward["v_dot_0"] = j(VecX(g0));
    b.add(s.hidden, s.id, "outward_pass", outward, s.note);
    // inward_pass gets the outward pass's F and N (computed by lib) as inputs.
    NewtonEulerData d;
    rne(m, s.q, s.qd, s.qdd, rigid, d);
    MatX F(m.n(), 3), N(m.n(), 3);
    for (int i = 0; i < m.n(); ++i) {
      F.row(i) = d.F[static_cast<std::size_t>(i)].transpose();
      N.row(i) = d.N[static_cast<std::size_t>(i)].transpose();
    }
    b.add(s.hidden, s.id, "inward_pass", {{"robot", s.robot}, {"q", j(s.q)}, {"F", j(F)}, {"N", j(N)}}, s.note);
    json full = state;
    full["gravity"] = j(VecX(g0));
    b.add(s.hidden, s.id, "rne", full, s.note, s.id == pose + "-rest" ? 2 : 1);
  }
}

void equations_of_motion(Builder& b, Random& r) {
  // The lecture's toolbox session (dynlab/examples): its robot, pose and Coriolis velocity.
  const examples::ToolboxSession& tb = examples::toolbox_session();
  const Vec3 g0 = model(tb.robot).gravity_base();
  const json q = j(config(tb.robot, tb.configuration));
  const std::string pose = tb.robot + "-" + tb.configuration;
  b.add(false, pose, "inertia_matrix", {{"robot", tb.robot}, {"q", q}},
        "the lecture's M(" + tb.configuration + ") without the motor inertia");
  b.add(false, pose, "gravity_torque", {{"robot", tb.robot}, {"q", q}, {"gravity", j(VecX(g0))}},
        "the lecture's gravload(" + tb.configuration + ")");
  VecX e = VecX::Zero(model(tb.robot).n());
  e(tb.coriolis_joint) = 1;
  const std::string ej = "e" + std::to_string(tb.coriolis_joint + 1);
  b.add(false, pose + "-" + ej, "velocity_torque", {{"robot", tb.robot}, {"q", q}, {"qd", j(e)}},
        "C(" + tb.configuration + ", " + ej + ") " + ej + ": the lecture's Coriolis matrix times qd");
  for (const char* robot : {"puma560", "stanford", "twolink"}) {
    const Model& m = model(robot);
    const bool hidden = std::string(robot) != "twolink";
    b.add(hidden, std::string(robot) + "-random", "inertia_matrix", {{"robot", robot}, {"q", j(random_q(r, m))}});
    b.add(hidden, std::string(robot) + "-random", "gravity_torque",
          {{"robot", robot}, {"q", j(random_q(r, m))}, {"gravity", j(VecX(m.gravity_base()))}});
    b.add(hidden, std::string(robot) + "-random", "velocity_torque",
          {{"robot", robot}, {"q", j(random_q(r, m))}, {"qd", j(r.vector(m.n(), 2))}});
  }
}

/// [m1, m2, l1, lc1, lc2, I1, I2, g] of a planar 2R arm: masses, the first link's length, the
/// distances joint -> centre of mass, the inertias about z through the centres, and |g|.
json planar_2r_json(const Planar2rParameters& p) { return {p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2, p.g}; }

/// Where the fixed cases' arm comes from: mdl_twolink for the lecture's set, else the student's own.
std::string lagrange_arm_note() {
  const std::string& id = examples::selected_examples().student;
  return id.empty() ? "mdl_twolink" : "student " + id + "'s own arm (dynlab/examples)";
}

/// C(θ, θ̇) and τ of the two-link arm, drawn after the M, G and k cases so that theirs stay as
/// they were. No case sits at s₂ = 0 or at rest: there C = 0, whatever a sign or an index.
void lagrange_in_full(Builder& b, Random& r, const json& twolink) {
  const json qn = {M_PI / 6, -M_PI / 6};
  b.add(false, "twolink-qn", "two_link_coriolis", {{"parameters", twolink}, {"theta", qn}, {"theta_dot", {1.0, -0.5}}},
        lagrange_arm_note());
  b.add(false, "twolink-elbow-up", "two_link_coriolis",
        {{"parameters", twolink}, {"theta", {0.0, M_PI / 2}}, {"theta_dot", {0.0, 1.0}}},
        "θ₂ = π/2, θ̇ = (0, 1): joint 2 alone, h = −m₂l₁lc₂ and C θ̇ = (h θ̇₂², 0)");
  b.add(false, "twolink-qn", "two_link_torque",
        {{"parameters", twolink}, {"theta", qn}, {"theta_dot", {1.0, -0.5}}, {"theta_ddot", {0.5, 1.0}}}, lagrange_arm_note());
  for (int k = 0; k < 3; ++k) {
    const json p = {r.uniform(0.5, 5), r.uniform(0.5, 5), r.uniform(0.3, 1.5), r.uniform(0.1, 0.5), r.uniform(0.1, 0.5),
                    r.uniform(0, 0.3), r.uniform(0, 0.3), standard_g()};
    const json theta = {r.uniform(-M_PI, M_PI), r.uniform(0.3, 2.8) * (k % 2 ? -1 : 1)};  // |s₂| well away from 0
    const json theta_dot = {r.uniform(0.5, 2), -r.uniform(0.5, 2) / 3};  // θ̇₁ + θ̇₂ ≠ 0
    const std::string id = fmt::format("random-{}", k + 1);
    b.add(k >= 1, id, "two_link_coriolis", {{"parameters", p}, {"theta", theta}, {"theta_dot", theta_dot}},
          "unequal links with inertia");
    b.add(k >= 1, id, "two_link_torque",
          {{"parameters", p}, {"theta", theta}, {"theta_dot", theta_dot}, {"theta_ddot", {r.uniform(-3, 3), r.uniform(-3, 3)}}},
          "unequal links with inertia");
  }
}

/// The second mechanism, the planar RP arm [m1, m2, lc1, I1, I2, g], drawn after every two-link
/// case so that theirs stay as they were. No case has d = 0 or θ̇ = 0, where C loses its terms.
void lagrange_rp(Builder& b, Random& r) {
  for (int k = 0; k < 4; ++k) {
    const json p = {r.uniform(0.5, 5), r.uniform(0.5, 5), r.uniform(0.1, 0.6), r.uniform(0, 0.3), r.uniform(0, 0.3), standard_g()};
    const json q = {r.uniform(-M_PI, M_PI), r.uniform(0.2, 1.5)};
    const json q_dot = {r.uniform(0.5, 2) * (k % 2 ? -1 : 1), r.uniform(-1, 1)};
    const std::string id = fmt::format("rp-random-{}", k + 1);
    const bool hidden = k >= 2;
    b.add(hidden, id, "rp_inertia", {{"parameters", p}, {"q", q}}, "q = (θ, d)");
    b.add(hidden, id, "rp_gravity", {{"parameters", p}, {"q", q}}, "q = (θ, d)");
    b.add(hidden, id, "rp_coriolis", {{"parameters", p}, {"q", q}, {"q_dot", q_dot}}, "q = (θ, d), q̇ = (θ̇, ḋ)");
    b.add(hidden, id, "rp_torque",
          {{"parameters", p}, {"q", q}, {"q_dot", q_dot}, {"q_ddot", {r.uniform(-3, 3), r.uniform(-3, 3)}}},
          "q = (θ, d), q̇ = (θ̇, ḋ), q̈ = (θ̈, d̈)");
  }
}

void lagrange(Builder& b, Random& r) {
  // mdl_twolink's numbers for the lecture's set, the student's own arm under --student
  // (examples::lagrange_arm, drawn within lib/data/student-variants.xml).
  const json twolink = planar_2r_json(examples::lagrange_arm().parameters);
  const std::string note = lagrange_arm_note();
  for (const auto& [id, t1, t2] : {std::tuple{"twolink-qz", 0.0, 0.0}, std::tuple{"twolink-qn", M_PI / 6, -M_PI / 6}}) {
    b.add(false, id, "two_link_inertia", {{"parameters", twolink}, {"theta", {t1, t2}}}, note);
    b.add(false, id, "two_link_gravity", {{"parameters", twolink}, {"theta", {t1, t2}}}, note);
    b.add(false, id, "two_link_kinetic_energy", {{"parameters", twolink}, {"theta", {t1, t2}}, {"theta_dot", {1.0, -0.5}}},
          note);
  }
  for (int k = 0; k < 3; ++k) {
    const json p = {r.uniform(0.5, 5), r.uniform(0.5, 5), r.uniform(0.3, 1.5), r.uniform(0.1, 0.5), r.uniform(0.1, 0.5),
                    r.uniform(0, 0.3), r.uniform(0, 0.3), standard_g()};
    const json theta = {r.uniform(-M_PI, M_PI), r.uniform(-M_PI, M_PI)};
    const std::string id = fmt::format("random-{}", k + 1);
    b.add(k >= 1, id, "two_link_inertia", {{"parameters", p}, {"theta", theta}}, "unequal links with inertia");
    b.add(k >= 1, id, "two_link_gravity", {{"parameters", p}, {"theta", theta}}, "unequal links with inertia");
    b.add(k >= 1, id, "two_link_kinetic_energy",
          {{"parameters", p}, {"theta", theta}, {"theta_dot", {r.uniform(-2, 2), r.uniform(-2, 2)}}});
  }
  lagrange_in_full(b, r, twolink);
  lagrange_rp(b, r);
}

void statics(Builder& b, Random& r) {
  const examples::StaticsArm& arm = examples::statics_arm();
  const bool lecture = examples::selected_examples().student.empty();
  b.add(false, lecture ? "lecture-10kg-at-zero" : "student-example", "two_link_tip_torques",
        {{"l1", arm.l1}, {"l2", arm.l2}, {"theta", j(VecX(arm.theta))}, {"F_tip", j(VecX(arm.tip_force()))}},
        whose_example() + " example (dynlab/examples): τ = [" + format_row(arm.torques(), NumberStyle::shortest(), ", ") + "]", 2);
  for (int k = 0; k < 3; ++k)
    b.add(k >= 1, fmt::format("random-{}", k + 1), "two_link_tip_torques",
          {{"l1", r.uniform(0.2, 2)}, {"l2", r.uniform(0.2, 2)}, {"theta", {r.uniform(-M_PI, M_PI), r.uniform(-M_PI, M_PI)}},
           {"F_tip", {r.uniform(-100, 100), r.uniform(-100, 100)}}});
  const Model& puma = model("puma560");
  b.add(false, "puma560-qn", "joint_torques", {{"J", j(jacob0(puma, config("puma560", "qn")))}, {"F", j(r.vector(6, 20))}},
        "J = p560.jacob0(qn)");
  b.add(true, "puma560-random", "joint_torques", {{"J", j(jacob0(puma, random_q(r, puma)))}, {"F", j(r.vector(6, 20))}});
  const examples::ToolboxSession& tb = examples::toolbox_session();
  // The session's payload hanging from the tool (0 − …, so that no component is written as -0).
  const Vec3 weight = Vec3::Zero() - tb.payload_mass * puma.gravity_base();
  b.add(false, "puma560-qn-weight", "joint_torques_from_force",
        {{"J", j(jacob0(puma, config("puma560", "qn")))}, {"F", j(VecX(weight))}},
        format_number(tb.payload_mass, NumberStyle::shortest()) + " kg (the toolbox session's payload) hanging from the tool");
  b.add(true, "stanford-random", "joint_torques_from_force",
        {{"J", j(jacob0(model("stanford"), random_q(r, model("stanford"))))}, {"F", j(r.vector(3, 50))}},
        "a prismatic joint: its column is a direction, not a lever");
}

/// The toolbox session's second half on the lecture's Puma 560 (dynlab/examples), then random
/// states, and robots with other parameters (modified DH, a prismatic joint) among the hidden.
void toolbox_dynamics(Builder& b, Random& r) {
  const examples::ToolboxSession& tb = examples::toolbox_session();
  const Model& puma = model(tb.robot);
  const int n = puma.n();
  const json q_tb = j(config(tb.robot, tb.configuration));
  const std::string pose = tb.robot + "-" + tb.configuration;
  const std::string payload_call = "payload(" + format_number(tb.payload_mass, NumberStyle::shortest()) + ", [" +
                                   format_row(tb.payload_offset, NumberStyle::shortest(), " ") + "])";
  // Friction: joint 1 alone, then both signs and a joint at rest (no Coulomb friction there).
  VecX e1 = VecX::Zero(n);
  e1(0) = 1;
  b.add(false, tb.robot + "-joint1", "friction_torque", {{"robot", tb.robot}, {"qd", j(e1)}},
        "q̇ = e1: viscous and Tc+ of joint 1 through its gear ratio G = " +
            format_number(puma.robot().links[0].dyn.G, NumberStyle::shortest()));
  VecX mixed = r.vector(n, 2);
  mixed(2) = 0;
  mixed(1) = -std::abs(mixed(1));
  mixed(0) = std::abs(mixed(0));
  b.add(false, tb.robot + "-mixed", "friction_torque", {{"robot", tb.robot}, {"qd", j(mixed)}},
        "both signs, and joint 3 at rest");
  for (const char* robot : {"puma560", "puma560akb", "stanford"})
    b.add(true, std::string(robot) + "-random", "friction_torque",
          {{"robot", robot}, {"qd", j(r.vector(model(robot).n(), 3))}});
  // The payload: the lecture's, then others.
  b.add(false, tb.robot + (examples::selected_examples().student.empty() ? "-lecture" : "-student"), "payload",
        {{"robot", tb.robot}, {"m", tb.payload_mass}, {"p", j(VecX(tb.payload_offset))}}, whose_example() + " p560." + payload_call);
  for (const char* robot : {"puma560", "stanford"})
    b.add(true, std::string(robot) + "-random", "payload",
          {{"robot", robot}, {"m", r.uniform(0.5, 10)}, {"p", j(r.vector(3, 0.2))}});
  // Wb before and after the payload.
  b.add(false, pose, "base_wrench_at_rest", {{"robot", tb.robot}, {"q", q_tb}}, "Wb before the payload");
  b.add(false, pose + "-payload", "base_wrench_at_rest", {{"robot", tb.robot}, {"q", q_tb}, {"payload_m", tb.payload_mass}, {"payload_p", j(VecX(tb.payload_offset))}},
        whose_example() + " [Q, Wb] = p560.rne(" + tb.configuration + ", qz, qz), after p560." + payload_call);
  b.add(true, "puma560-random", "base_wrench_at_rest", {{"robot", "puma560"}, {"q", j(random_q(r, puma))}});
  b.add(true, "puma560-random-payload", "base_wrench_at_rest",
        {{"robot", "puma560"}, {"q", j(random_q(r, puma))}, {"payload_m", r.uniform(0.5, 10)}, {"payload_p", j(r.vector(3, 0.2))}});
  b.add(true, "stanford-random", "base_wrench_at_rest", {{"robot", "stanford"}, {"q", j(random_q(r, model("stanford")))}});
  // The JᵀW term: a wrench at the tool, in the tool's frame (the toolbox's fext).
  b.add(false, pose, "external_wrench_torque", {{"robot", tb.robot}, {"q", q_tb}, {"W", j(r.vector(6, 20))}},
        "what rne(" + tb.configuration + ", qz, qz, 'fext', W) adds to τ: Jₑᵀ W");
  for (const char* robot : {"puma560", "puma560akb"})  // no tool transform: fext's frame n is jacobe's
    b.add(std::string(robot) != "puma560", std::string(robot) + "-random", "external_wrench_torque",
          {{"robot", robot}, {"q", j(random_q(r, model(robot)))}, {"W", j(r.vector(6, 20))}});
  // The motors: G²Jm, and itorque with it.
  for (const char* robot : {"puma560", "puma560akb", "stanford"})
    b.add(std::string(robot) != "puma560", robot, "motor_inertia", {{"robot", robot}}, "G² Jm of every joint");
  const auto itorque_case = [&](bool hidden, const std::string& id, const char* robot, const VecX& q, const std::string& note) {
    const Model& m = model(robot);
    b.add(hidden, id, "inertial_torque",
          {{"robot", robot}, {"M", j(inertia(m, q, InertiaOptions{false}))}, {"qdd", j(r.vector(m.n(), 2))}}, note);
  };
  itorque_case(false, pose, tb.robot.c_str(), config(tb.robot, tb.configuration),
               "M = p560.inertia(" + tb.configuration + ") without the motors; itorque(" + tb.configuration + ", qdd)");
  itorque_case(true, "puma560-random", "puma560", random_q(r, puma), "");
  itorque_case(true, "stanford-random", "stanford", random_q(r, model("stanford")), "a prismatic joint");
}

/// Torques along a real trajectory: the toolbox session's qz -> qr with the courseware's clock
/// (dynlab/examples/timed_trajectory), then random paths. A peak case is kept only where lib's
/// peak is unambiguous: above the last sample's |τ| by more than a Coulomb step (q̇ = 0 there
/// only up to rounding, so Tc may or may not count; at t = 0 it is exactly 0), clear of the
/// next-largest |τ| and of the next-largest term, so that rounding cannot move it.
void trajectory_torques(Builder& b, Random& r) {
  const examples::TimedTrajectory& e = examples::timed_trajectory();
  const VecX from = config(e.robot, e.from), to = config(e.robot, e.to);
  const std::string path = e.robot + "-" + e.from + "-" + e.to;
  const auto seconds = [](double T) { return format_number(T, NumberStyle::shortest()) + "s"; };
  const auto clear_peak = [](const Model& m, const VecX& q0, const VecX& q1, const VecX& t) {
    const TorqueTerms terms = torque_terms(m, jtraj(q0, q1, t));
    const PeakTorque peak = peak_torque(terms);
    const Eigen::Index last = terms.total.rows() - 1;
    double coulomb = 0;  // the largest Coulomb step a rounding of q̇ = 0 at either end could add
    for (int i = 0; i < m.n(); ++i) coulomb = std::max({coulomb, std::abs(m.body(i).Tc_pos_link), std::abs(m.body(i).Tc_neg_link)});
    const double end = terms.total.row(last).cwiseAbs().maxCoeff();
    MatX others = terms.total.cwiseAbs();
    others(peak.sample, peak.joint) = 0;
    const double sign = peak.tau < 0 ? -1 : 1, margin = 1e-4 * std::abs(peak.tau);
    int near_terms = 0;
    for (const TorqueTerm which : torque_term_order)
      near_terms += sign * (peak.term_value - terms.term(which)(peak.sample, peak.joint)) < margin;
    return peak.sample < last && std::abs(peak.tau) > end + coulomb + margin &&
           std::abs(peak.tau) - others.maxCoeff() > margin && near_terms == 1;  // only the term itself is near
  };
  const auto peak_case = [&](bool hidden, const std::string& id, const std::string& robot, const VecX& q0, const VecX& q1,
                             const VecX& t, const std::string& note) {
    if (!clear_peak(model(robot), q0, q1, t)) throw std::logic_error("trajectory-torques: " + id + " has no clear peak");
    b.add(hidden, id, "peak_torque", {{"robot", robot}, {"q0", j(q0)}, {"q1", j(q1)}, {"t", j(t)}}, note);
  };
  // The lecture's path with the courseware's clock: the peak moves from G to M q̈ as T shrinks.
  const std::string call = "jtraj(" + e.from + ", " + e.to + ", t)";
  b.add(false, path + "-" + seconds(e.duration), "jtraj_seconds",
        {{"q0", j(from)}, {"q1", j(to)}, {"t", j(VecX(VecX::LinSpaced(11, 0, e.duration)))}},
        call + " with t = 0 … " + seconds(e.duration) + " in 11 samples: q̇ per second, q̈ per second²");
  const Trajectory lecture = jtraj(from, to, e.times(e.duration));
  const Eigen::Index row = lecture.q.rows() * 3 / 10;
  b.add(false, path + "-" + seconds(e.duration) + "-row" + std::to_string(row + 1), "torque_terms",
        {{"robot", e.robot}, {"q", j(VecX(lecture.q.row(row).transpose()))}, {"qd", j(VecX(lecture.qd.row(row).transpose()))},
         {"qdd", j(VecX(lecture.qdd.row(row).transpose()))}},
        call + " at t = " + seconds(lecture.t(row)) + ": joints 1, 4, 5 and 6 stand still");
  double takeover = 0;  // visible: the lesson's duration and the longest one at which M q̈ takes over
  for (const double T : e.durations)
    if (peak_torque(torque_terms(model(e.robot), jtraj(from, to, e.times(T)))).term == TorqueTerm::inertial)
      takeover = std::max(takeover, T);
  for (const double T : e.durations)
    peak_case(T != e.duration && T != takeover, path + "-" + seconds(T), e.robot, from, to, e.times(T),
              call + " over " + seconds(T) + " in " + std::to_string(e.samples) + " samples" +
                  (T == takeover ? ": the longest of the lesson's durations where M q̈ takes over from G" : ""));
  // Random states and paths, on robots with modified DH frames and a prismatic joint among the hidden.
  for (const char* robot : {"puma560", "puma560akb", "stanford"}) {
    const Model& m = model(robot);
    const bool hidden = std::string(robot) != "puma560";
    b.add(hidden, std::string(robot) + "-random", "torque_terms",
          {{"robot", robot}, {"q", j(random_q(r, m))}, {"qd", j(r.vector(m.n(), 2))}, {"qdd", j(r.vector(m.n(), 3))}},
          "every joint moving, both signs of q̇");
    const double T = r.uniform(1.2, 3.5);  // never 1 s, where 1/T and 1/T² hide
    b.add(true, std::string(robot) + "-random", "jtraj_seconds",
          {{"q0", j(random_q(r, m))}, {"q1", j(random_q(r, m))}, {"t", j(VecX(VecX::LinSpaced(7, 0, T)))}},
          "T = " + seconds(T));
    for (int attempt = 0;; ++attempt) {
      const VecX q0 = random_q(r, m), q1 = random_q(r, m);
      const VecX t = VecX::LinSpaced(41, 0, r.uniform(0.4, 3));
      if (!clear_peak(m, q0, q1, t) && attempt < 20) continue;
      peak_case(true, std::string(robot) + "-random", robot, q0, q1, t, "a random path");
      break;
    }
  }
}

}  // namespace

std::vector<CaseSet> generate_case_inputs(const std::string& assignment, unsigned seed) {
  Builder b;
  Random r(seed);
  if (assignment == "rigid-body-acceleration") rigid_body(b, r);
  else if (assignment == "inertia-tensors") inertia_tensors(b, r);
  else if (assignment == "newton-euler") newton_euler(b, r);
  else if (assignment == "equations-of-motion") equations_of_motion(b, r);
  else if (assignment == "lagrange") lagrange(b, r);
  else if (assignment == "statics") statics(b, r);
  else if (assignment == "toolbox-dynamics") toolbox_dynamics(b, r);
  else if (assignment == "trajectory-torques") trajectory_torques(b, r);
  else throw std::invalid_argument("no case generator for '" + assignment + "'");
  for (int k = 0; k < 2; ++k) {
    b.sets[static_cast<std::size_t>(k)].assignment = assignment;
    b.sets[static_cast<std::size_t>(k)].set = k == 0 ? "visible" : "hidden";
    b.sets[static_cast<std::size_t>(k)].seed = seed;
  }
  return b.sets;
}

void fill_references(CaseSet& set, const std::string& solution_harness) {
  Limits limits;
  limits.drop_privileges = false;  // the solution is trusted
  // One case server (case_server.hpp), as a grading runs a submission: the sandbox and the
  // loader are paid once, not once per case (a student's own case sets, for make-cases
  // --student, grade --student and the workbook's editions, are made this way), and each case is
  // still a fresh fork of the pristine harness.
  std::vector<std::string> functions;
  std::map<std::string, std::vector<Case*>> by_function;
  for (Case& c : set.cases) {
    if (!by_function.count(c.function)) functions.push_back(c.function);
    by_function[c.function].push_back(&c);
  }
  std::vector<Case*> cases;  // grouped by function, in the order their first case comes
  for (const std::string& function : functions)
    cases.insert(cases.end(), by_function[function].begin(), by_function[function].end());
  const std::vector<CaseOutcome> outcomes =
      run_cases(solution_harness, std::vector<const Case*>(cases.begin(), cases.end()), limits);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const CaseOutcome& o = outcomes[k];
    if (!o.has_outputs || !o.reason.empty())
      throw std::runtime_error("case " + cases[k]->function + ":" + cases[k]->id + ": the solution failed: " +
                               (o.reason.empty() ? "no outputs" : o.reason));
    cases[k]->expected = o.outputs;
  }
}

}  // namespace dynlab::grader
