// The geometric Jacobian by central differences of fkine, for tests that check jacob0 against
// an independent construction (header-only: only the kinematics tests' binaries link fkine).
#pragma once

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab::test {

/// Translational rows from the positions, rotational rows from the skew part of dR Rᵀ; step h.
inline MatX numeric_jacobian(const Model& m, const VecX& q, double h) {
  MatX J(6, m.n());
  const Mat3 R_T = fkine(m, q).R.transpose();
  for (int i = 0; i < m.n(); ++i) {
    VecX qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    const Transform Tp = fkine(m, qp), Tm = fkine(m, qm);
    J.block<3, 1>(0, i) = (Tp.p - Tm.p) / (2 * h);
    const Mat3 W = (Tp.R - Tm.R) / (2 * h) * R_T;
    J.block<3, 1>(3, i) = Vec3(W(2, 1), W(0, 2), W(1, 0));
  }
  return J;
}

}  // namespace dynlab::test
