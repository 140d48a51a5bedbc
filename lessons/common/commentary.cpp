#include "commentary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "dynlab/util/number_format.hpp"

namespace dynlab::lesson {

namespace {

/// "f_x", "f_y", "f_z" when the direction is a frame axis, else "f·ĝ".
std::string component_name(const Vec3& direction) {
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(direction(k)) - 1) < 1e-12) return fmt::format("f_{}", axes[k]);
  return "f·ĝ";
}

/// "joint 2", "joints 2 and 3", "joints 2, 3 and 5" (1-based, as the lecture names them).
std::string joint_list(const std::vector<int>& joints) {
  std::string s = joints.size() == 1 ? "joint " : "joints ";
  for (std::size_t k = 0; k < joints.size(); ++k)
    s += (k == 0 ? "" : k + 1 == joints.size() ? " and " : ", ") + std::to_string(joints[k] + 1);
  return s;
}

/// A change with its sign always shown: "+3.1416", "-0.5000" (toolbox digits).
std::string signed_change(double value) {
  const std::string text = format_number(value);
  return text[0] == '-' ? text : "+" + text;
}

}  // namespace

std::string base_load(const Vec6& base_wrench, const Vec3& gravity, double total_mass, bool at_rest) {
  const Vec3 f = base_wrench.head<3>();
  const double g = gravity.norm();
  if (g == 0) return fmt::format("no gravity: the base carries no weight (|f| = {} N, the links' motion)",
                                   format_number(f.norm()));
  const Vec3 up = gravity / g;
  const double along = f.dot(up), weight = total_mass * g, rest = along - weight;
  const std::string name = component_name(up);
  if (at_rest)
    return fmt::format("at rest the base carries the weight: {} = {} N = m g ({} kg × {} m/s²)", name,
                       format_number(along), format_number(total_mass), format_number(g));
  if (std::abs(rest) <= 1e-9 * (1 + weight))
    return fmt::format("the base carries {} = {} N along gravity: m g alone (no acceleration along it)", name,
                       format_number(along));
  return fmt::format("the base carries {} = {} N along gravity: m g = {} N, {} N of acceleration", name,
                     format_number(along), format_number(weight), signed_change(rest));
}

std::string heaviest_joint(const MatX& torques) {
  if (torques.rows() == 0 || torques.cwiseAbs().maxCoeff() == 0) return "no gravity torque anywhere along it";
  Eigen::Index joint = 0;
  torques.row(0).cwiseAbs().maxCoeff(&joint);
  const double start = torques(0, joint), end = torques(torques.rows() - 1, joint);
  const char* trend = std::abs(end) < std::abs(start) ? "falling" : std::abs(end) > std::abs(start) ? "rising" : "staying";
  return fmt::format("joint {} carries the most weight at first ({} N·m), {} to {} N·m", joint + 1,
                     format_number(start), trend, format_number(end));
}

std::string spin_breakdown(const VecX& tau, const VecX& friction_torque, int joint) {
  const auto j = static_cast<Eigen::Index>(joint);
  const double total = tau(j), from_friction = -friction_torque(j);  // rne adds −τ_f
  const double scale = 1e-9 * (1 + tau.cwiseAbs().maxCoeff());  // rounding, against the largest torque
  std::string share;
  if (std::abs(total) <= scale)
    share = "no torque, it has no friction";  // a steady spin about its own axis needs none
  else if (std::abs(total - from_friction) <= 1e-9 * (1 + std::abs(total)))
    share = "entirely friction";
  else
    share = fmt::format("{} % friction", format_number(100 * std::abs(from_friction) / std::abs(total),
                                                       NumberStyle::decimals(0)));
  std::vector<int> loaded;
  for (Eigen::Index k = 0; k < tau.size(); ++k)
    if (k != j && std::abs(tau(k)) > scale) loaded.push_back(static_cast<int>(k));
  std::string s = fmt::format("joint {}: {}", joint + 1, share);
  s += loaded.empty() ? "; no other joint feels the motion" : "; " + joint_list(loaded) + ": the velocity terms";
  return s;
}

std::string joint_units(const Model& model, const std::string& revolute, const std::string& prismatic) {
  std::vector<int> sliding;
  for (int i = 0; i < model.n(); ++i)
    if (model.body(i).type == JointType::prismatic) sliding.push_back(i);
  if (sliding.empty()) return revolute;
  return fmt::format("{} ({} for {})", revolute, prismatic, joint_list(sliding));
}

std::string joint_unit(const Model& model, int joint, const std::string& revolute, const std::string& prismatic) {
  return model.body(joint).type == JointType::prismatic ? prismatic : revolute;
}

}  // namespace dynlab::lesson
