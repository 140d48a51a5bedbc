// Lecture: "Inertia matrix" — M(q) by the composite-rigid-body algorithm, written with 3-D
// vectors: each composite body (i..n-1) is its mass, first moment and rotational inertia about the
// origin of {i}; column i of M is the wrench that a unit acceleration of joint i needs.
//
// Every body frame has its z axis along its joint axis, Ẑ = (0, 0, 1) (z_hat.hpp: Ẑ × h, h × Ẑ,
// J Ẑ and wᵀẐ cost only its one nonzero component).
#include "dynlab/dynamics/inertia_matrix.hpp"

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/parent_from_body.hpp"
#include "z_hat.hpp"

namespace dynlab {

namespace {

/// Adds a composite body given in child frame coordinates (x_parent = X * x_child) to a parent's:
/// J about the parent origin gains R J_k Rᵀ + m(|p|² 1 - p pᵀ) + 2 (p·h') 1 - (p h'ᵀ + h' pᵀ),
/// h' = R h_k. Every term is symmetric: only the upper triangle is computed, then mirrored.
void add_composite(const Transform& X, double m_k, const Vec3& h_k, const Mat3& J_k, double& m,
                   Vec3& h, Mat3& J) {
  const Vec3 h_rot = X.R * h_k;
  const Vec3& p = X.p;
  const Mat3 RJ = X.R * J_k;
  const double diagonal = m_k * p.squaredNorm() + 2 * p.dot(h_rot);  // the terms times 1
  m += m_k;
  h += h_rot + m_k * p;
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c) {
      double dJ = RJ.row(r).dot(X.R.row(c)) - m_k * p(r) * p(c) -
                  (p(r) * h_rot(c) + h_rot(r) * p(c));
      if (r == c) dJ += diagonal;
      J(r, c) += dJ;
      if (r != c) J(c, r) += dJ;
    }
  }
}

}  // namespace

void inertia(const Model& model, const VecX& q, const InertiaOptions& options, CrbaData& d) {
  const int n = model.n();
  if (q.size() != n || !q.allFinite()) check_size(model, q, "q");  // throws, with the message
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);
  // Each body alone, about its own origin: J = I_C + m(|c|² 1 - c cᵀ) (parallel axis).
  for (int i = 0; i < n; ++i) {
    const Body& b = model.body(i);
    parent_from_body(b, angle[i], d.X[i]);  // ^{i-1}_{i}T
    d.mass[i] = b.m;
    d.h[i] = b.m * b.P_c;
    d.J[i] = b.I_c + b.m * (b.P_c.squaredNorm() * Mat3::Identity() - b.P_c * b.P_c.transpose());
  }
  // Composites, from the tip inward.
  for (int i = n - 1; i > 0; --i)
    add_composite(d.X[i], d.mass[i], d.h[i], d.J[i], d.mass[i - 1], d.h[i - 1], d.J[i - 1]);

  d.M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    // Wrench (f, m about the origin of {i}) for a unit acceleration of joint i, at rest.
    Vec3 f, m;
    if (model.body(i).type == JointType::revolute) {
      f = cross(Z, d.h[i]);          // Σ m ω̇ × r = Ẑ × h
      m = d.J[i] * Z;                // J ω̇ = J Ẑ
    } else {
      f = Vec3(0.0, 0.0, d.mass[i]);  // Σ m v̇ = m Ẑ
      m = cross(d.h[i], Z);           // Σ m r × v̇ = h × Ẑ
    }
    // M_ji = S_jᵀ (wrench carried to {j}) = m_z (prismatic: f_z), for j = i, i-1, ..., 0;
    // M is symmetric, so each value fills M_ij too.
    for (int j = i; j >= 0; --j) {
      d.M(j, i) = model.body(j).type == JointType::revolute ? dot(m, Z) : dot(f, Z);
      d.M(i, j) = d.M(j, i);
      if (j > 0) {
        const Transform& X = d.X[j];
        f = X.R * f;
        m = X.R * m + X.p.cross(f);
      }
    }
    if (options.motor_inertia) d.M(i, i) += model.body(i).armature;
  }
}

MatX inertia(const Model& model, const VecX& q, const InertiaOptions& options) {
  CrbaData data;
  inertia(model, q, options, data);
  return data.M;
}

MatX inertia_by_rne(const Model& model, const VecX& q, const InertiaOptions& options) {
  const int n = model.n();
  RneOptions rigid;
  rigid.gravity = Vec3::Zero();
  rigid.friction = false;
  rigid.motor_inertia = options.motor_inertia;
  MatX M(n, n);
  const VecX zero = VecX::Zero(n);
  NewtonEulerData data;
  for (int j = 0; j < n; ++j) {
    rne(model, q, zero, VecX::Unit(n, j), rigid, data);
    M.col(j) = data.tau;
  }
  return M;
}

VecX itorque(const Model& model, const VecX& q, const VecX& qdd) {
  RneOptions rigid;
  rigid.gravity = Vec3::Zero();
  rigid.friction = false;
  return rne(model, q, VecX::Zero(model.n()), qdd, rigid);
}

}  // namespace dynlab
