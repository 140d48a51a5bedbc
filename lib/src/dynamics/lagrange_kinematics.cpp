// Lecture: "Langangian Formulation of Manipulator Dynamics" — the kinematics the energies need:
// link poses, centre-of-mass Jacobians and link velocities, for any scalar type (see the header).
#include "lagrange_kinematics.hpp"

#include <cmath>

namespace dynlab::lagrange_detail {

namespace {

template <class T>
Mat3T<T> rot_z(const T& angle, const T& zero) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle), minus_s = -s, one = zero + 1.0;
  Mat3T<T> R;
  R << c, minus_s, zero,  //
      s, c, zero,         //
      zero, zero, one;
  return R;
}

}  // namespace

template <class T>
void body_poses(const Model& model, const JointVecT<T>& q, const T& zero, BodyPosesT<T>& out) {
  out.n = model.n();
  Mat3T<T> R = lift_mat(model.base().R, zero);  // world <- {0}
  Vec3T<T> p = lift_vec(model.base().p, zero);
  for (int i = 0; i < model.n(); ++i) {
    const Body& body = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    p = p + R * lift_vec(body.X_tree.p, zero);  // ^0T_i = ^0T_{i-1} X_tree[i] motion(q_i)
    R = R * lift_mat(body.X_tree.R, zero);
    const T joint = q(i) + body.offset;
    if (body.type == JointType::revolute)
      R = R * rot_z(joint, zero);  // Rz(θ_i): the axis z and the origin stay
    else
      p = p + R.col(2) * joint;  // Tz(d_i)
    out.R[k] = R;
    out.o[k] = p;
    out.c[k] = p + R * lift_vec(body.P_c, zero);  // ^0P_{C_i} = ^0T_i ^iP_{C_i}
  }
}

template <class T>
void com_jacobian(const BodyPosesT<T>& poses, const Model& model, int i, const T& zero,
                  LinkJacobianT<T>& Jv, LinkJacobianT<T>& Jw) {
  const int n = model.n();
  Jv.resize(3, n);
  Jw.resize(3, n);
  Jv.setConstant(zero);
  Jw.setConstant(zero);
  const Vec3T<T>& c = poses.c[static_cast<std::size_t>(i)];
  for (int j = 0; j <= i; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Vec3T<T> z = poses.R[k].col(2);  // joint j's axis, world
    if (model.body(j).type == JointType::revolute) {
      const Vec3T<T> arm = c - poses.o[k];
      Jv.col(j) = z.cross(arm);  // ∂v_C/∂q̇_j = z_j × (p_C - o_j)
      Jw.col(j) = z;             // ∂ω/∂q̇_j = z_j
    } else {
      Jv.col(j) = z;  // a prismatic joint translates along z_j and does not rotate
    }
  }
}

template <class T>
void body_velocities(const BodyPosesT<T>& poses, const Model& model, const JointVecT<T>& qd,
                     const T& zero, BodyVelocitiesT<T>& out) {
  Vec3T<T> omega = lift_vec(Vec3::Zero(), zero);  // the base is at rest
  Vec3T<T> v_o = lift_vec(Vec3::Zero(), zero);
  Vec3T<T> o_previous = lift_vec(model.base().p, zero);
  for (int i = 0; i < model.n(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3T<T> z = poses.R[k].col(2);
    const Vec3T<T> step = poses.o[k] - o_previous;
    v_o = v_o + omega.cross(step);  // a point fixed in link i-1 (for a revolute joint, o_i)
    if (model.body(i).type == JointType::revolute)
      omega = omega + z * qd(i);  // ω_i = ω_{i-1} + θ̇_i z_i
    else
      v_o = v_o + z * qd(i);  // + ḋ_i z_i
    const Vec3T<T> arm = poses.c[k] - poses.o[k];
    out.omega[k] = omega;
    out.v_c[k] = v_o + omega.cross(arm);  // v_{C_i} = v_{o_i} + ω_i × (p_{C_i} - o_i)
    o_previous = poses.o[k];
  }
}

#define DYNLAB_LAGRANGE_KINEMATICS(T)                                                             \
  template void body_poses<T>(const Model&, const JointVecT<T>&, const T&, BodyPosesT<T>&);       \
  template void com_jacobian<T>(const BodyPosesT<T>&, const Model&, int, const T&,                \
                                LinkJacobianT<T>&, LinkJacobianT<T>&);                            \
  template void body_velocities<T>(const BodyPosesT<T>&, const Model&, const JointVecT<T>&,       \
                                   const T&, BodyVelocitiesT<T>&);
DYNLAB_LAGRANGE_KINEMATICS(double)
DYNLAB_LAGRANGE_KINEMATICS(AdQ)
DYNLAB_LAGRANGE_KINEMATICS(AdQQd)
DYNLAB_LAGRANGE_KINEMATICS(AdCounted)
#undef DYNLAB_LAGRANGE_KINEMATICS

}  // namespace dynlab::lagrange_detail
