#include "numbers.hpp"

#include "dynlab/examples/statics_sign.hpp"

#include <cmath>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/document/plain_math.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/figures/figures.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "dynlab/workbook/expected.hpp"

namespace dynlab::workbook {

// The workbook prints through the project's one number policy (dynlab/util/number_format.hpp),
// typeset: a true minus sign (U+2212) in prose, tables and the expected answers alike, and every
// computed value with the same decimals, an exact zero included (four zeros after the point, as its
// neighbours), so a printed row or column reads evenly. (The toolbox's bare 0 for an exact zero
// stays on the terminal.)
std::string number(double x, int digits) { return format_number(x, NumberStyle::decimals(digits).typeset()); }

namespace {

Model load(const std::string& name) {
  return Model(load_robot(name).robot);
}

VecX config(const Model& m, const char* name) {
  const VecX* q = m.robot().configuration(name);
  return q ? *q : VecX::Zero(m.n());
}

double degrees(double radians) {
  return radians * 180 / M_PI;
}

}  // namespace

Numbers::Numbers() : puma(load("puma560")), two(load("twolink")) {
  qn = config(puma, "qn");
  qz = config(puma, "qz");
  qr = config(puma, "qr");
  const VecX zero = VecX::Zero(puma.n());
  tau_qn = rne(puma, qn, zero, zero);
  RneOptions nog;
  nog.gravity = Vec3::Zero();
  tau_qn_nograv = rne(puma, qn, zero, zero, nog);
  qd1 = zero;
  qd1(0) = 1;
  tau_qd1 = rne(puma, qn, qd1, zero, nog);
  G_qn = gravload(puma, qn);
  M_qn = inertia(puma, qn);
  InertiaOptions rigid;
  rigid.motor_inertia = false;
  M_rigid_qn = inertia(puma, qn, rigid);
  qd_coriolis = zero;
  qd_coriolis(session.coriolis_joint) = 1;
  C_qn = coriolis(puma, qn, qd_coriolis);
  const Model loaded(with_payload(puma.robot(), session.payload_mass, session.payload_offset));
  M_loaded = inertia(loaded, qn);
  NewtonEulerData data;
  rne(loaded, qn, zero, zero, {}, data);
  base_wrench = data.base_wrench;
  rne(puma, qn, zero, zero, {}, data);
  base_wrench_unloaded = data.base_wrench;
  tau_f_qd1 = friction(puma, qd1);
  armature = VecX(puma.n());
  for (int i = 0; i < puma.n(); ++i) armature(i) = puma.body(i).armature;
  loaded_mass = loaded.total_mass();
  puma_g = loaded.robot().gravity.norm();
  loaded_weight = loaded_mass * puma_g;
  const auto traj = jtraj(config(puma, session.jtraj_from.c_str()),
                          config(puma, session.jtraj_to.c_str()), session.jtraj_steps);
  q_traj = traj.q;
  tau_traj = rne_trajectory(puma, q_traj, MatX::Zero(q_traj.rows(), q_traj.cols()),
                            MatX::Zero(q_traj.rows(), q_traj.cols()));
  statics_tau = arm.torques();
  statics_hold = examples::holding_torques(arm);
  const Eigen::Vector2d raised(M_PI / 2, 0);  // the arm pointing straight up
  raised_deg = Eigen::Vector2d(degrees(raised(0)), degrees(raised(1)));
  raised_tau = planar_2r_statics(arm.l1, arm.l2, raised(0), raised(1), arm.tip_force());
  body_turn_deg = degrees(body.rpy.z());
  p2 = examples::lagrange_arm().parameters;  // mdl_twolink's, or the student's own arm
  lag_theta = config(two, "qn");  // the toolbox's qn of mdl_twolink: (π/6, −π/6)
  lag_thetad = Eigen::Vector2d(1, 0);
  lag_thetadd = Eigen::Vector2d::Zero();
  lag = planar_2r_dynamics(p2, lag_theta, lag_thetad, lag_thetadd);
  box = solid.mass_properties();
  acc = point_acceleration(body.body, body.point);
}

const Numbers& numbers() {
  static const Numbers n;
  return n;
}

std::string num(double x, int digits) {
  return number(x, digits);
}

std::string par(double x) { return format_number(x, NumberStyle::shortest().typeset()); }

std::string typeset_minus(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const bool starts_number = text[i] == '-' && i + 1 < text.size() &&
                               ((text[i + 1] >= '0' && text[i + 1] <= '9') || text[i + 1] == '.') &&
                               (i == 0 || std::string(" ([,;:=/|").find(text[i - 1]) != std::string::npos);
    out += starts_number ? std::string("−") : std::string(1, text[i]);
  }
  return out;
}

std::string par3(const Vec3& v) {
  return "(" + par(v.x()) + ", " + par(v.y()) + ", " + par(v.z()) + ")";
}

std::string vec3(const Vec3& v) {
  return "(" + num(v(0)) + ", " + num(v(1)) + ", " + num(v(2)) + ")";
}

std::string row_text_commas(const VecX& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + par(v(i));
  return s;
}

std::string row_text(const VecX& v, int digits) {
  std::string s;
  for (int i = 0; i < v.size(); ++i) s += (i ? "  " : "") + num(v(i), digits);
  return s;
}

std::vector<std::string> cells(const VecX& v, int digits) {
  std::vector<std::string> out;
  for (int i = 0; i < v.size(); ++i) out.push_back(num(v(i), digits));
  return out;
}

std::vector<std::vector<std::string>> matrix_cells(const MatX& m, int digits) {
  std::vector<std::vector<std::string>> out(static_cast<std::size_t>(m.rows()));
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j)
      out[static_cast<std::size_t>(i)].push_back(num(m(i, j), digits));
  return out;
}

std::string origin(const examples::Provenance& p) {
  const std::string source = examples::to_string(p.source);
  // "the Robotics Toolbox's mdl_twolink, ..." names its source already: not "the Robotics
  // Toolbox's: the Robotics Toolbox's mdl_twolink".
  if (p.note.rfind(source + " ", 0) == 0) return p.note;
  return source + ": " + p.note;
}

std::string jtraj_call(const examples::ToolboxSession& s) {
  return "jtraj(" + s.jtraj_from + ", " + s.jtraj_to + ", " + std::to_string(s.jtraj_steps) + ")";
}

std::string jtraj_maths(const examples::ToolboxSession& s) {
  return document::plain_math_markup("jtraj(" + figures::pose_plain(s.jtraj_from) + ", " +
                                     figures::pose_plain(s.jtraj_to) + ", " + std::to_string(s.jtraj_steps) + ")");
}

}  // namespace dynlab::workbook
