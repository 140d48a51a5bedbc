// Lecture: "Coriolis matrix" — C(q, q̇) in O(n²) from one outward pass, in spatial vectors written
// as pairs of 3-vectors, every one in the base frame {0} and about its origin (so composites are
// plain sums, no transforms). Body k's spatial velocity is v_k = Σ_{j≤k} S_j q̇_j, with joint j's
// axis S_j = (ẑ_j, o_j × ẑ_j) (revolute) or (0, ẑ_j) (prismatic), and M = Σ_k J_kᵀ I_k J_k with
// J_k = [S_0 .. S_k 0 ..]. The Christoffel C is (Echeandia and Wensing 2021)
//     C = Σ_k J_kᵀ (I_k J̇_k + B_k J_k),   J̇_k's columns Ṡ_j = v_j × S_j,
//     B_k = ½ (İ_k + (I_k v_k) ×̄*),       (μ ×̄*) s = s ×* μ,   İ_k = v_k ×* I_k - I_k v_k ×.
// Both sums run over k ≥ max(i, j), so with the composites I^C_i = Σ_{k≥i} I_k, İ^C_i and the
// composite momentum μ^C_i = Σ_{k≥i} I_k v_k (all O(n)), each entry is one dot product:
//     C_ji = S_jᵀ (I^C_i Ṡ_i + ½ İ^C_i S_i + ½ S_i ×* μ^C_i)          for j ≤ i,
//     C_ij = (I^C_i S_i)ᵀ Ṡ_j + (½ İ^C_i S_i - ½ S_i ×* μ^C_i)ᵀ S_j   for j < i.
// Only those dot products are O(n²); on the Puma 560 the whole costs about two rne calls.
#include "dynlab/dynamics/coriolis.hpp"

#include <array>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/parent_from_body.hpp"
#include "../kinematics/compose.hpp"

namespace dynlab {

namespace {

// The types below are left uninitialised by default, as Eigen's are: coriolis() fills its per-link
// arrays before reading them, and zeroing 16 links of them on every call would cost time.

/// A spatial motion: angular velocity ω, and v, the velocity of the body point at the origin.
struct Motion {
  Vec3 omega, v;
};
/// A spatial force: moment n about the origin, and force f.
struct Force {
  Vec3 n, f;
};

Motion operator*(const Motion& s, double x) {
  return {s.omega * x, s.v * x};
}
Motion operator+(const Motion& a, const Motion& b) {
  return {a.omega + b.omega, a.v + b.v};
}
Force operator+(const Force& a, const Force& b) {
  return {a.n + b.n, a.f + b.f};
}
Force operator-(const Force& a, const Force& b) {
  return {a.n - b.n, a.f - b.f};
}
Force operator*(double x, const Force& a) {
  return {x * a.n, x * a.f};
}
/// sᵀ w, the power of a force along a motion.
double dot(const Motion& s, const Force& w) {
  return s.omega.dot(w.n) + s.v.dot(w.f);
}
/// u × s (motion cross motion).
Motion cross(const Motion& u, const Motion& s) {
  return {u.omega.cross(s.omega), u.omega.cross(s.v) + u.v.cross(s.omega)};
}
/// u ×* w (motion cross force).
Force cross_star(const Motion& u, const Force& w) {
  return {u.omega.cross(w.n) + u.v.cross(w.f), u.omega.cross(w.f)};
}

/// A spatial inertia about the origin: mass m, first moment h = m c, rotational inertia J about
/// the origin. Its time derivative İ has the same form (with m = 0).
struct Inertia {
  double m;
  Vec3 h;
  Mat3 J;
  /// I s: the momentum (n, f) = (J ω + h × v, m v - h × ω).
  Force operator*(const Motion& s) const {
    return {J * s.omega + h.cross(s.v), m * s.v - h.cross(s.omega)};
  }
  Inertia& operator+=(const Inertia& o) {
    m += o.m, h += o.h, J += o.J;
    return *this;
  }
};

/// Body b at pose T ({0} <- {i}) as an Inertia about the origin of {0}.
Inertia inertia_in_base(const Body& b, const Transform& T) {
  const Vec3 c = apply(T, b.P_c);
  const Mat3 I_c = T.R * b.I_c * T.R.transpose();
  return {b.m, b.m * c, I_c + b.m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose())};
}

/// İ = v ×* I - I v × for a body moving with v: ḣ = ω × h + m v, and
/// J̇ = ω× J - J ω× + 2 (v·h) 1 - (h vᵀ + v hᵀ).
Inertia inertia_rate(const Inertia& I, const Motion& v) {
  Mat3 W;  // ω× J; J ω× = -(ω× J)ᵀ since J is symmetric
  for (int c = 0; c < 3; ++c) W.col(c) = v.omega.cross(I.J.col(c));
  const Mat3 hv = I.h * v.v.transpose();
  return {0.0, v.omega.cross(I.h) + I.m * v.v,
          W + W.transpose() + 2 * v.v.dot(I.h) * Mat3::Identity() - (hv + hv.transpose())};
}

void check_state(const Model& model, const VecX& q, const VecX& qd) {
  if (q.size() != model.n() || !q.allFinite()) check_size(model, q, "q");  // throws
  if (qd.size() != model.n() || !qd.allFinite()) check_size(model, qd, "qd");
}

}  // namespace

void coriolis(const Model& model, const VecX& q, const VecX& qd, JointMat& C) {
  check_state(model, q, qd);
  const int n = model.n();
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);

  // Outward: each joint's axis S_i and its rate Ṡ_i, each body's I, İ and momentum I v.
  std::array<Motion, max_joints> S, S_dot;
  std::array<Inertia, max_joints> I, I_dot;  // then the composites I^C, İ^C
  std::array<Force, max_joints> mu;          // momentum I v, then the composite μ^C
  Transform T;                               // {0} <- {i}
  Motion v{Vec3::Zero(), Vec3::Zero()};      // v_i, from the base at rest
  for (int i = 0; i < n; ++i) {
    const Body& b = model.body(i);
    Transform X;  // ^{i-1}_{i}T
    parent_from_body(b, angle[i], X);
    T = compose(T, X);
    const Vec3 z = T.R.col(2), o = T.p;
    S[i] = b.type == JointType::revolute ? Motion{z, o.cross(z)} : Motion{Vec3::Zero(), z};
    v = v + S[i] * qd(i);       // v_i = v_{i-1} + S_i q̇_i
    S_dot[i] = cross(v, S[i]);  // Ṡ_i = v_i × S_i
    I[i] = inertia_in_base(b, T);
    I_dot[i] = inertia_rate(I[i], v);
    mu[i] = I[i] * v;  // μ_i = I_i v_i
  }
  // Inward: the composites of bodies i..n-1.
  for (int i = n - 2; i >= 0; --i) {
    I[i] += I[i + 1];
    I_dot[i] += I_dot[i + 1];
    mu[i] = mu[i] + mu[i + 1];
  }
  // C, column i above and on the diagonal, row i left of it.
  C.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const Force half_I_dot_S = 0.5 * (I_dot[i] * S[i]);
    const Force half_S_mu = 0.5 * cross_star(S[i], mu[i]);
    const Force column = I[i] * S_dot[i] + half_I_dot_S + half_S_mu;
    for (int j = 0; j <= i; ++j) C(j, i) = dot(S[j], column);
    const Force I_S = I[i] * S[i], row = half_I_dot_S - half_S_mu;
    for (int j = 0; j < i; ++j) C(i, j) = dot(S_dot[j], I_S) + dot(S[j], row);
  }
}

MatX coriolis(const Model& model, const VecX& q, const VecX& qd) {
  JointMat C;
  coriolis(model, q, qd, C);
  return C;
}

}  // namespace dynlab
