// Geometric Jacobians (lecture: "Manipulator Jacobian"): column i is [z_i x (p - o_i); z_i] for a
// revolute joint and [z_i; 0] for a prismatic one, with z_i, o_i the axis and origin of joint i.
#include "dynlab/kinematics/jacobian.hpp"
#include "compose.hpp"

namespace dynlab {

namespace {

/// Column i of a Jacobian of the point p (world frame) for joint i with axis z through o.
template <typename Column>
void jacobian_column(JointType type, const Vec3& z, const Vec3& o, const Vec3& p, Column&& column) {
  if (type == JointType::revolute) {
    column.template head<3>() = z.cross(p - o);
    column.template tail<3>() = z;
  } else {
    column.template head<3>() = z;
    column.template tail<3>().setZero();
  }
}

/// jacob0 into J; returns the tool frame's world rotation (jacobe's).
Mat3 jacob0_and_tool_rotation(const Model& model, const VecX& q, JointJacobian& J) {
  if (q.size() != model.n() || !q.allFinite())
    check_size(model, q, "q");  // throws, with the message
  const int n = model.n();
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);
  std::array<Vec3, max_joints> z, o;  // joint i's axis and origin, world frame
  Transform T = model.base();
  for (int i = 0; i < n; ++i) {
    Transform X;  // ^{i-1}_{i}T
    parent_from_body(model.body(i), angle[i], X);
    T = compose(T, X);
    z[i] = T.R.col(2);
    o[i] = T.p;
  }
  const Transform& tool = model.tool_from_last_body();
  const Vec3 p = apply(T, tool.p);  // the tool point
  J.resize(6, n);
  for (int i = 0; i < n; ++i) jacobian_column(model.body(i).type, z[i], o[i], p, J.col(i));
  return T.R * tool.R;
}

}  // namespace

MatX point_jacobian(const Model& model, const ChainFrames& frames, int k, const Vec3& point_in_k) {
  MatX J = MatX::Zero(6, model.n());
  const Vec3 p = frames.body[static_cast<std::size_t>(k)] * point_in_k;
  for (int i = 0; i <= k; ++i) {
    const Transform& Ti = frames.body[static_cast<std::size_t>(i)];
    jacobian_column(model.body(i).type, Ti.R.col(2), Ti.p, p, J.col(i));
  }
  return J;
}

void jacob0(const Model& model, const VecX& q, JointJacobian& J) {
  jacob0_and_tool_rotation(model, q, J);
}

void jacobe(const Model& model, const VecX& q, JointJacobian& J) {
  const Mat3 R_tool_T = jacob0_and_tool_rotation(model, q, J).transpose();
  for (int i = 0; i < model.n(); ++i) {
    J.col(i).head<3>() = R_tool_T * J.col(i).head<3>();
    J.col(i).tail<3>() = R_tool_T * J.col(i).tail<3>();
  }
}

MatX jacob0(const Model& model, const VecX& q) {
  JointJacobian J;
  jacob0(model, q, J);
  return J;
}

MatX jacobe(const Model& model, const VecX& q) {
  JointJacobian J;
  jacobe(model, q, J);
  return J;
}

}  // namespace dynlab
