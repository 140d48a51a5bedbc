// Lecture: "Coriolis matrix" — C(q, q̇) from rne calls at zero acceleration, no gravity, no
// friction (the toolbox's method). rne(q, e_j, 0) gives the q̇_j² terms (column j times q̇_j);
// rne(q, e_j + e_k, 0) minus both squares gives twice the q̇_j q̇_k cross terms, shared equally
// between columns j and k. The result is the Christoffel-symbol matrix.
#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/fkine.hpp"

namespace dynlab {

MatX coriolis_by_rne(const Model& model, const VecX& q, const VecX& qd) {
  check_size(model, qd, "qd");
  const int n = model.n();
  RneOptions rigid;
  rigid.gravity = Vec3::Zero();
  rigid.friction = false;
  const VecX zero = VecX::Zero(n);
  NewtonEulerData data;
  MatX squares(n, n);  // column j: rne(q, e_j, 0)
  for (int j = 0; j < n; ++j) {
    rne(model, q, VecX::Unit(n, j), zero, rigid, data);
    squares.col(j) = data.tau;
  }
  MatX C = MatX::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    for (int k = j + 1; k < n; ++k) {
      rne(model, q, VecX::Unit(n, j) + VecX::Unit(n, k), zero, rigid, data);
      const VecX cross = data.tau - squares.col(j) - squares.col(k);  // 2 c_jk
      C.col(k) += cross * qd(j) / 2;
      C.col(j) += cross * qd(k) / 2;
    }
  }
  return C + squares * qd.asDiagonal();
}

}  // namespace dynlab
