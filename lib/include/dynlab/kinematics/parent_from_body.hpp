// The one joint-transform step (lecture: the transform ^{i}_{i+1}T that the Newton-Euler outward
// iterations walk along): the pose of body frame {i} in its parent frame {i-1}, X_tree[i] *
// motion(q_i + offset_i). fkine, Newton-Euler and the CRBA all take their step from here, and so
// do the operation counts (op_count.hpp), which run the same lines on a counting scalar.
//
// Example: const Transform X = parent_from_body(model.body(i), q(i));
//          X.R = ^{i-1}_{i}R, X.p = ^{i-1}P_{i}  (so the lecture's ^{i}_{i-1}R is X.R.transpose())
// Cost: one sin and one cos (revolute), then 12 multiplications. The in-place step is a template
// (on the scalar) in this header, so that the loops of rne and the CRBA inline it and a file that
// includes the header without calling it compiles none of its Eigen code.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "dynlab/kinematics/sin_cos.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab {

/// Joint i's value as the step needs it: θ = q_i + offset_i (an angle, or a displacement d for a
/// prismatic joint) with its cosine and sine, on scalar T (double; op_count.cpp's counting
/// scalar).
template <class T>
struct JointAngleT {
  T theta = T(0), c = T(1), s = T(0);
};
using JointAngle = JointAngleT<double>;

/// θ = q + body.offset and its cosine and sine.
template <class T>
JointAngleT<T> joint_angle(const Body& body, const T& q) {
  static_assert(!std::is_integral_v<T>, "a joint value is a double (write 1.0, not 1)");
  using std::cos, std::sin;
  const T theta = q + body.offset;  // (a local: cos and sin become one sincos)
  return {theta, cos(theta), sin(theta)};
}

/// Every joint's θ, cos θ and sin θ at one state, for the loops of chain_frames, rne and the CRBA.
struct JointAngles {
  std::array<double, max_joints> theta, c, s;
  JointAngle operator[](int i) const { return {theta[i], c[i], s[i]}; }
};

/// θ_i = q_i + offset_i for the model's n joints (q: n values), then all the sines and cosines in
/// one vectorised pass (sin_cos.hpp: within 1 ulp of libm's, without a libm call per joint).
inline void joint_angles(const Model& model, const VecX& q, JointAngles& out) {
  for (int i = 0; i < model.n(); ++i) out.theta[i] = q(i) + model.body(i).offset;
  sin_cos(out.theta.data(), out.s.data(), out.c.data(), model.n());
}

/// X = ^{i-1}_{i}T = X_tree * motion(θ), composed in place. Revolute: R = X_tree.R Rz(θ), whose
/// columns are c A0 + s A1, -s A0 + c A1, A2 for the columns Ak of X_tree.R, and p = X_tree.p (a
/// rotation about z leaves the origin where it is). Prismatic: R = X_tree.R and p = X_tree.p +
/// X_tree.R (0, 0, d). X is a Transform for double; on another scalar T, any pose whose R is a
/// 3x3 and p a 3-vector of T.
template <class T, class Pose>
[[gnu::always_inline]] inline void parent_from_body(const Body& body, const JointAngleT<T>& angle,
                                                    Pose& X) {
  const Mat3& A = body.X_tree.R;
  if (body.type == JointType::revolute) {
    X.R.col(0) = angle.c * A.col(0) + angle.s * A.col(1);
    X.R.col(1) = -angle.s * A.col(0) + angle.c * A.col(1);
    X.R.col(2) = A.col(2);
    X.p = body.X_tree.p;
  } else {
    X.R = A;
    X.p = body.X_tree.p + angle.theta * A.col(2);
  }
}

/// The same at joint value q: ^{i-1}_{i}T, the pose of frame {i} in frame {i-1} ({-1} is the base
/// frame {0}). Defined in parent_from_body.cpp, not here: inline, its Eigen code would be compiled
/// in every file that includes this header (every student's), called or not.
Transform parent_from_body(const Body& body, double q);

}  // namespace dynlab
