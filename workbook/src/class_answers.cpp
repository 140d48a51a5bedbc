// The class answers: each roster student's worked examples and lib's answers to them (see the
// header).
#include "dynlab/workbook/class_answers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/workbook/expected.hpp"
#include "units.hpp"

namespace dynlab::workbook {

namespace {

double degrees(double radians) { return radians * 180 / M_PI; }

void append(std::vector<double>& out, const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
}

/// The answers' decimals: the workbook's four (the toolbox's format short), five for the box's
/// small moments, as its inertia chapter prints them.
constexpr int answer_digits = 4, inertia_digits = 5;

/// The decimals that print every value of a drawn parameter exactly: those of its range's step
/// (lib/data/student-variants.xml, in the parameter's unit).
int drawn(const std::string& example, const std::string& name) {
  for (const examples::VariantParameter& p : examples::shipped_variant_ranges().parameters)
    if (p.example == example && p.name == name)
      return std::max(0, static_cast<int>(std::ceil(-std::log10(p.step) - 1e-9)));
  throw std::logic_error("no drawn parameter " + example + "." + name + " in the variant ranges");
}

ClassAnswerTable statics_table() {
  return {"statics",
          "The two-link arm holding its load at the student's pose θ: τ = J<sup>T</sup> F<sub>tip</sub>",
          {{"l<sub>1</sub> (m)", 1, drawn("statics_arm", "l1")},
           {"l<sub>2</sub> (m)", 1, drawn("statics_arm", "l2")},
           {"m (kg)", 1, drawn("statics_arm", "load_mass")},
           {"θ (°)", 2, drawn("statics_arm", "theta1")},
           {"τ<sub>1</sub> (" + units::torque + ")", 1, answer_digits},
           {"τ<sub>2</sub> (" + units::torque + ")", 1, answer_digits}},
          {0.13, 0.11, 0.09, 0.09, 0.09, 0.15, 0.17, 0.17},
          {}};
}

std::vector<double> statics_row(const examples::Examples& e) {
  const examples::StaticsArm& arm = e.statics_arm;
  std::vector<double> v{arm.l1, arm.l2, arm.load_mass, degrees(arm.theta(0)), degrees(arm.theta(1))};
  append(v, arm.torques());  // τ = Jᵀ F_tip at θ (lecture: "Static Forces - Example")
  return v;
}

ClassAnswerTable rigid_body_table() {
  return {"rigid-body-acceleration",
          "The point Q on the turning body: <sup>A</sup>V̇<sub>Q</sub>",
          {{"<sup>B</sup>Q (m)", 3, drawn("rotating_body", "Q_x")},
           {"turn (°)", 1, drawn("rotating_body", "yaw")},
           {"<sup>A</sup>V̇<sub>Q</sub> (m/s²)", 3, answer_digits}},
          {0.14, 0.12, 0.27, 0.09, 0.38},
          {}};
}

std::vector<double> rigid_body_row(const examples::Examples& e) {
  const examples::RotatingBody& body = e.rotating_body;
  std::vector<double> v;
  append(v, body.point.position);
  v.push_back(degrees(body.rpy.z()));
  append(v, point_acceleration(body.body, body.point).total);  // lecture: "Linear acceleration"
  return v;
}

ClassAnswerTable box_table() {
  return {"inertia-tensors",
          "The solid box: its tensor about the centre, <sup>C</sup>I (diagonal)",
          {{"m (kg)", 1, drawn("box", "mass")},
           {"a, b, c (m)", 3, drawn("box", "a")},
           {"I<sub>xx</sub>, I<sub>yy</sub>, I<sub>zz</sub> (" + units::inertia + ")", 3, inertia_digits}},
          {0.14, 0.12, 0.1, 0.26, 0.38},
          {}};
}

std::vector<double> box_row(const examples::Examples& e) {
  std::vector<double> v{e.box.mass};
  append(v, e.box.size);
  append(v, e.box.mass_properties().I_com.diagonal());  // lib's solid_box (lecture: "Mass Distribution")
  return v;
}

ClassAnswerTable newton_euler_table() {
  return {"newton-euler",
          "The three-link arm of the Newton-Euler data flow: τ = rne(q, q̇, q̈)",
          {{"q (°)", 3, drawn("newton_euler_arm", "q1")}, {"τ (" + units::torque + ")", 3, answer_digits}},
          {0.14, 0.12, 0.3, 0.44},
          {}};
}

std::vector<double> newton_euler_row(const examples::Examples& e) {
  const examples::NewtonEulerArm& arm = e.newton_euler_arm;
  std::vector<double> v;
  for (int i = 0; i < 3; ++i) v.push_back(degrees(arm.q(i)));
  const Model model(arm.robot());
  append(v, rne(model, arm.q, arm.qd, arm.qdd));  // the outward and inward iterations
  return v;
}

/// The loaded Puma's gravity torque at the session's pose (p560.payload(m, [0 0 z]), then
/// rne(qn, qz, qz)).
VecX loaded_gravity_torque(const examples::ToolboxSession& s) {
  const Model puma(load_robot(s.robot).robot);
  const Model loaded(with_payload(puma.robot(), s.payload_mass, s.payload_offset));
  const VecX* q = puma.robot().configuration(s.configuration);
  if (!q) throw std::runtime_error("the " + s.robot + " model has no configuration " + s.configuration);
  const VecX zero = VecX::Zero(puma.n());
  return rne(loaded, *q, zero, zero);
}

/// Below this a joint's gravity torque is zero (N·m): the payload sits on the tool axis, so at
/// the lecture's pose some joints carry none whatever its mass and offset.
constexpr double zero_torque = 1e-9;

/// The joints (0-based) whose torque the lecture's loaded arm needs at the pose; the others are
/// left out of the table, and payload_row checks they stay zero for every student.
std::vector<int> loaded_joints() {
  const VecX tau = loaded_gravity_torque(examples::lecture_examples().toolbox_session);
  std::vector<int> joints;
  for (int j = 0; j < tau.size(); ++j)
    if (std::abs(tau(j)) > zero_torque) joints.push_back(j);
  return joints;
}

ClassAnswerTable payload_table() {
  const examples::ToolboxSession& s = examples::lecture_examples().toolbox_session;
  const std::string q = "q<sub>" + s.configuration.substr(1) + "</sub>";
  ClassAnswerTable t{"toolbox-dynamics",
                     "The " + s.robot + " with the payload, at rest at " + q + ": τ = G(" + q + ")",
                     {{"m (kg)", 1, drawn("toolbox_session", "payload_mass")},
                      {"z (m)", 1, drawn("toolbox_session", "payload_z")}},
                     {0.14, 0.12, 0.1, 0.1},
                     {}};
  const std::vector<int> joints = loaded_joints();
  std::string others;
  for (int j = 0, n = static_cast<int>(loaded_gravity_torque(s).size()); j < n; ++j)
    if (std::find(joints.begin(), joints.end(), j) == joints.end())
      others += (others.empty() ? "" : ", ") + std::to_string(j + 1);
  for (int j : joints) {
    t.columns.push_back({"τ<sub>" + std::to_string(j + 1) + "</sub> (" + units::torque + ")", 1, answer_digits});
    t.widths.push_back(0.54 / static_cast<double>(joints.size()));
  }
  if (!others.empty()) t.title += "; joints " + others + " need none";
  return t;
}

std::vector<double> payload_row(const examples::Examples& e) {
  static const std::vector<int> joints = loaded_joints();
  const examples::ToolboxSession& s = e.toolbox_session;
  const VecX tau = loaded_gravity_torque(s);
  std::vector<double> v{s.payload_mass, s.payload_offset.z()};
  for (int j = 0; j < tau.size(); ++j) {
    if (std::find(joints.begin(), joints.end(), j) != joints.end()) v.push_back(tau(j));
    else if (std::abs(tau(j)) > zero_torque)  // the title says it needs none
      throw std::logic_error("joint " + std::to_string(j + 1) + " of student " + e.student +
                             "'s loaded arm carries a gravity torque the class table leaves out");
  }
  return v;
}

}  // namespace

std::vector<ClassAnswerTable> class_answers(const std::vector<RosterStudent>& roster, std::string_view secret) {
  using RowOf = std::vector<double> (*)(const examples::Examples&);
  // In the chapters' order.
  std::vector<ClassAnswerTable> tables{rigid_body_table(), box_table(), newton_euler_table(), statics_table(),
                                       payload_table()};
  const RowOf rows[] = {rigid_body_row, box_row, newton_euler_row, statics_row, payload_row};
  for (const RosterStudent& s : roster) {
    const examples::Examples e = examples::student_examples(secret, s.id);
    for (std::size_t t = 0; t < tables.size(); ++t) tables[t].rows.push_back({s.folder, s.id, rows[t](e)});
  }
  return tables;
}

std::vector<std::string> class_answer_cells(const ClassAnswerTable& table, const ClassAnswerRow& row) {
  std::vector<std::string> cells{row.folder, row.id};
  std::size_t k = 0;
  for (const ClassColumn& c : table.columns) {
    std::string cell;
    for (int i = 0; i < c.count && k < row.values.size(); ++i, ++k)
      cell += (i ? ", " : "") + number(row.values[k], c.digits);
    cells.push_back(c.count > 1 ? "(" + cell + ")" : cell);
  }
  return cells;
}

}  // namespace dynlab::workbook
