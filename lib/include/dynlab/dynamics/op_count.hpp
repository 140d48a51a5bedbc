// Operation counts of one inverse dynamics τ(q, q̇, q̈) (issue "Newton-Euler against Lagrange,
// cost"), by running lib's own algorithms on a counting scalar: rne()'s outward and inward
// iterations (newton_euler_passes.hpp, the code rne() runs) and lagrange_inverse_dynamics()'s
// forward-mode autodiff of M(q) and u(q), its Christoffel symbols and τ = M q̈ + C q̇ + G (the
// code lagrange_inverse_dynamics() runs). Nothing is a formula: every count is a tally of the
// arithmetic the run made.
//
// Example:
//   const Model chain(generated_chain(6, 1));
//   const OpCount ne = rne_op_count(chain, q, qd, qdd);
//   ne.multiplications;  // the multiplications of one rne, the rigid-body torque plus armature
//   lagrange_op_count(chain, q, qd, qdd).total() / ne.total();  // how much more Lagrange costs
#pragma once

#include <vector>

#include "dynlab/model/model.hpp"

namespace dynlab {

/// The arithmetic of one run. An addition includes a subtraction; a sign flip or a comparison is
/// not counted; trig is every cos and sin call (a sincos pair is two).
struct OpCount {
  long long multiplications = 0;
  long long additions = 0;
  long long divisions = 0;
  long long trig = 0;
  /// Every counted operation: multiplications + additions + divisions + trig.
  long long total() const { return multiplications + additions + divisions + trig; }
};

/// The operations of rne(model, q, qd, qdd, {friction = false}): joint angles (θ, cos θ, sin θ),
/// the outward iterations (1)-(6), the inward iterations (7)-(9), the armature term and the base
/// wrench; no friction (lagrange_inverse_dynamics() has none). τ agrees with rne() to rounding.
/// q, qd, qdd: n values each; throws std::invalid_argument as rne() does.
OpCount rne_op_count(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                     VecX* tau = nullptr);

/// The operations of lagrange_inverse_dynamics(model, q, qd, qdd): the autodiff pass of M(q) and
/// u(q) with n derivatives, ∂M/∂q, Ṁ, C from the Christoffel symbols, and τ = M q̈ + C q̇ + G.
/// τ (if asked) agrees with lagrange_inverse_dynamics() to rounding. Throws as it does.
OpCount lagrange_op_count(const Model& model, const VecX& q, const VecX& qd, const VecX& qdd,
                          VecX* tau = nullptr);

/// Both counts on one generated chain (generated_chain.hpp).
struct OpCountRow {
  int n = 0;
  OpCount newton_euler;  ///< rne_op_count
  OpCount lagrange;      ///< lagrange_op_count
};

/// The counts on generated_chain(n, seed) for n = first..last, at the state dynlab-bench-cost
/// times (q, q̇, q̈ evenly spaced in [-1, 1], [0.5, -0.5], [1, 2]). Example: the default sweep,
/// n = 2..12, is the workbook's and the figure ne-lagrange-cost's. Throws std::invalid_argument
/// unless 1 <= first <= last <= max_joints.
std::vector<OpCountRow> ne_lagrange_op_counts(int first = 2, int last = 12, unsigned seed = 1);

/// The degree d of the polynomial in n that equally spaced counts follow exactly: the smallest d
/// whose (d+1)-th finite differences are all zero. -1 if even the last difference that the points
/// allow (of order size - 1) is not zero, i.e. the points do not pin a polynomial down.
/// Example: {3, 5, 7, 9} -> 1; {1, 4, 9, 16, 25} -> 2.
int exact_polynomial_degree(const std::vector<long long>& counts);

/// The least-squares slope of log(count) over log(n): the growth exponent the points show.
/// Example: counts 2n³ at n = 2..12 -> 3. Throws std::invalid_argument for fewer than 2 points or a
/// count <= 0.
double log_log_slope(const std::vector<int>& n, const std::vector<long long>& counts);

/// The smallest n of the rows from which Lagrange needs fewer operations (total()) than
/// Newton-Euler, or 0 if it never does among them.
int op_count_crossover(const std::vector<OpCountRow>& rows);

}  // namespace dynlab
