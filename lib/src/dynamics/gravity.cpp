// Lecture: "Gravity term" — G(q) = rne(q, 0, 0): at rest only gravity needs a torque. This is
// newton_euler.cpp with θ̇ = θ̈ = 0, equation by equation (the numbers are newton_euler.hpp's):
// ω = ω̇ = 0, so (1), (2) and (6) vanish, (3) only rotates the base's upward acceleration g into
// each frame, (4) is v̇_C = v̇, and the inward (7)-(9) are unchanged (no fext).
#include "dynlab/dynamics/gravity.hpp"

#include <array>
#include <stdexcept>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/parent_from_body.hpp"
#include "z_hat.hpp"

namespace dynlab {

void gravload(const Model& model, const VecX& q, JointVec& G, const std::optional<Vec3>& gravity) {
  if (q.size() != model.n() || !q.allFinite())
    check_size(model, q, "q");  // throws, with the message
  if (gravity && !gravity->allFinite())
    throw std::invalid_argument("gravity has a non-finite value");
  const int last = model.n() - 1;
  JointAngles angle;  // every θ, cos θ, sin θ first, in one pass
  joint_angles(model, q, angle);

  // Outward: ⁰v̇₀ = g (the lecture's trick), then (3) with ω = ω̇ = 0 and (5) with (4) v̇_C = v̇.
  std::array<Transform, max_joints + 1> steps;  // ^{i-1}_{i}T for every body; the tip's unused
  std::array<Vec3, max_joints> F;
  Vec3 v_dot = gravity ? Vec3(model.base().R.transpose() * *gravity) : model.gravity_base();
  for (int i = 0; i <= last; ++i) {
    parent_from_body(model.body(i), angle[i], steps[i]);
    v_dot = steps[i].R.transpose() * v_dot;  // (3)
    F[i] = model.body(i).m * v_dot;          // (5)
  }

  // Inward: (7)-(9) with N = 0; beyond the last link nothing pushes (f = n = 0, no fext).
  G.resize(model.n());
  Vec3 f = Vec3::Zero(), n = Vec3::Zero();
  for (int i = last; i >= 0; --i) {
    const Body& b = model.body(i);
    const Mat3& R = steps[i + 1].R;  // ^{i}_{i+1}R
    const Vec3& P = steps[i + 1].p;  // ^{i}P_{i+1}
    const Vec3 R_f = R * f;
    f = R_f + F[i];                                                // (7)
    n = R * n + b.P_c.cross(F[i]) + P.cross(R_f);                  // (8)
    G(i) = b.type == JointType::revolute ? dot(n, Z) : dot(f, Z);  // (9)
  }
}

VecX gravload(const Model& model, const VecX& q, const std::optional<Vec3>& gravity) {
  JointVec G;
  gravload(model, q, G, gravity);
  return G;
}

}  // namespace dynlab
