// The Coriolis/centripetal matrix C(q, q̇) of Q = M q̈ + C q̇ + F + G + JᵀW (lecture:
// "Rigid-Body Equations of Motions - Coriolis matrix"): the Christoffel-symbol C, so Ṁ - 2C is
// skew-symmetric, as the toolbox's coriolis() gives it.
//
// coriolis() computes it in O(n²) from the per-link quantities of one outward pass (coriolis.cpp;
// the factorisation of Echeandia and Wensing, 2021, that Pinocchio's computeCoriolisMatrix also
// uses). coriolis_by_rne() is the toolbox's method, n(n+1)/2 rne calls, kept as the
// independent reference it is tested against.
//
// Example (dynlab coriolis --robot puma560 --q qn --qd 0,0,1,0,0,0): first row
//   0.3607 -0.0957 -0.0957 0.0005 -0.0004 0.0000.
#pragma once

#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab {

/// C(q, q̇) into a fixed-capacity matrix: O(n²), no heap allocation. Throws
/// std::invalid_argument on a wrong size or a non-finite value.
void coriolis(const Model& model, const VecX& q, const VecX& qd, JointMat& C);
/// Convenience form (allocates the result).
MatX coriolis(const Model& model, const VecX& q, const VecX& qd);

/// C(q, q̇) the toolbox's way, from rne at zero acceleration without gravity or friction:
/// rne(q, e_j, 0) gives the q̇_j² terms, rne(q, e_j + e_k, 0) minus both the q̇_j q̇_k cross terms.
/// n(n+1)/2 rne calls.
MatX coriolis_by_rne(const Model& model, const VecX& q, const VecX& qd);

}  // namespace dynlab
