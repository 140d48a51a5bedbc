#include "dynlab/grader/case_generator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/joint_range.hpp"
#include "dynlab/model/robot_file.hpp"

namespace dynlab::grader {

namespace {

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

json j(const VecX& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

json j(const MatX& m) {
  json a = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(j(VecX(m.row(i).transpose())));
  return a;
}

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
  const VecX z6 = VecX::Zero(6);
  states.push_back({"puma560-qn-rest", "puma560", "the lecture's rne(qn, qz, qz)", config("puma560", "qn"), z6, z6, false});
  const Trajectory tr = jtraj(config("puma560", "qz"), config("puma560", "qr"), 10);
  states.push_back({"puma560-jtraj-row5", "puma560", "row 5 of the lecture's jtraj(qz, qr, 10)", tr.q.row(4).transpose(), z6, z6, false});
  VecX e1 = z6;
  e1(0) = 1;
  states.push_back({"puma560-qn-joint1-spinning", "puma560", "the lecture's qd = [1 0 0 0 0 0]", config("puma560", "qn"), e1, z6, false});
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
    const bool no_gravity = s.id == "puma560-qn-joint1-spinning";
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
    b.add(s.hidden, s.id, "rne", full, s.note, s.id == "puma560-qn-rest" ? 2 : 1);
  }
}

void equations_of_motion(Builder& b, Random& r) {
  const Vec3 g0 = model("puma560").gravity_base();
  b.add(false, "puma560-qn", "inertia_matrix", {{"robot", "puma560"}, {"q", j(config("puma560", "qn"))}},
        "the lecture's M(qn) without the motor inertia");
  b.add(false, "puma560-qn", "gravity_torque", {{"robot", "puma560"}, {"q", j(config("puma560", "qn"))}, {"gravity", j(VecX(g0))}},
        "the lecture's gravload(qn)");
  VecX e3 = VecX::Zero(6);
  e3(2) = 1;
  b.add(false, "puma560-qn-e3", "velocity_torque", {{"robot", "puma560"}, {"q", j(config("puma560", "qn"))}, {"qd", j(e3)}},
        "C(qn, e3) e3: the lecture's Coriolis matrix times qd");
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

void lagrange(Builder& b, Random& r) {
  const json twolink = {1.0, 1.0, 1.0, 0.5, 0.5, 0.0, 0.0, 9.81};
  for (const auto& [id, t1, t2] : {std::tuple{"twolink-qz", 0.0, 0.0}, std::tuple{"twolink-qn", M_PI / 6, -M_PI / 6}}) {
    b.add(false, id, "two_link_inertia", {{"parameters", twolink}, {"theta", {t1, t2}}}, "mdl_twolink");
    b.add(false, id, "two_link_gravity", {{"parameters", twolink}, {"theta", {t1, t2}}}, "mdl_twolink");
    b.add(false, id, "two_link_kinetic_energy", {{"parameters", twolink}, {"theta", {t1, t2}}, {"theta_dot", {1.0, -0.5}}},
          "mdl_twolink");
  }
  for (int k = 0; k < 3; ++k) {
    const json p = {r.uniform(0.5, 5), r.uniform(0.5, 5), r.uniform(0.3, 1.5), r.uniform(0.1, 0.5), r.uniform(0.1, 0.5),
                    r.uniform(0, 0.3), r.uniform(0, 0.3), 9.81};
    const json theta = {r.uniform(-M_PI, M_PI), r.uniform(-M_PI, M_PI)};
    const std::string id = fmt::format("random-{}", k + 1);
    b.add(k >= 1, id, "two_link_inertia", {{"parameters", p}, {"theta", theta}}, "unequal links with inertia");
    b.add(k >= 1, id, "two_link_gravity", {{"parameters", p}, {"theta", theta}}, "unequal links with inertia");
    b.add(k >= 1, id, "two_link_kinetic_energy",
          {{"parameters", p}, {"theta", theta}, {"theta_dot", {r.uniform(-2, 2), r.uniform(-2, 2)}}});
  }
}

void statics(Builder& b, Random& r) {
  b.add(false, "lecture-10kg-at-zero", "two_link_tip_torques",
        {{"l1", 1.0}, {"l2", 1.0}, {"theta", {0.0, 0.0}}, {"F_tip", {0.0, -98.0}}}, "the lecture's example: [-196, -98]", 2);
  for (int k = 0; k < 3; ++k)
    b.add(k >= 1, fmt::format("random-{}", k + 1), "two_link_tip_torques",
          {{"l1", r.uniform(0.2, 2)}, {"l2", r.uniform(0.2, 2)}, {"theta", {r.uniform(-M_PI, M_PI), r.uniform(-M_PI, M_PI)}},
           {"F_tip", {r.uniform(-100, 100), r.uniform(-100, 100)}}});
  const Model& puma = model("puma560");
  b.add(false, "puma560-qn", "joint_torques", {{"J", j(jacob0(puma, config("puma560", "qn")))}, {"F", j(r.vector(6, 20))}},
        "J = p560.jacob0(qn)");
  b.add(true, "puma560-random", "joint_torques", {{"J", j(jacob0(puma, random_q(r, puma)))}, {"F", j(r.vector(6, 20))}});
  b.add(false, "puma560-qn-weight", "joint_torques_from_force",
        {{"J", j(jacob0(puma, config("puma560", "qn")))}, {"F", {0.0, 0.0, -24.525}}}, "2.5 kg hanging from the tool");
  b.add(true, "stanford-random", "joint_torques_from_force",
        {{"J", j(jacob0(model("stanford"), random_q(r, model("stanford"))))}, {"F", j(r.vector(3, 50))}},
        "a prismatic joint: its column is a direction, not a lever");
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
  for (Case& c : set.cases) {
    try {
      c.expected = run_case(solution_harness, c, limits);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("case " + c.function + ":" + c.id + ": the solution failed: " + e.what());
    }
  }
}

}  // namespace dynlab::grader
