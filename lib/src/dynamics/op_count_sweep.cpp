// The operation counts over n (op_count.hpp): both algorithms on generated chains, and what the
// numbers show, the exact polynomial degree, the log-log growth exponent and the crossover.
#include <cmath>
#include <stdexcept>
#include <string>

#include "dynlab/dynamics/generated_chain.hpp"
#include "dynlab/dynamics/op_count.hpp"

namespace dynlab {

std::vector<OpCountRow> ne_lagrange_op_counts(int first, int last, unsigned seed) {
  if (first < 1 || last < first || last > max_joints)
    throw std::invalid_argument("ne_lagrange_op_counts: need 1 <= first <= last <= " +
                                std::to_string(max_joints));
  std::vector<OpCountRow> rows;
  for (int n = first; n <= last; ++n) {
    const Model chain(generated_chain(n, seed));
    const VecX q = VecX::LinSpaced(n, -1.0, 1.0), qd = VecX::LinSpaced(n, 0.5, -0.5),
               qdd = VecX::LinSpaced(n, 1.0, 2.0);  // dynlab-bench-cost's state
    rows.push_back({n, rne_op_count(chain, q, qd, qdd), lagrange_op_count(chain, q, qd, qdd)});
  }
  return rows;
}

int exact_polynomial_degree(const std::vector<long long>& counts) {
  std::vector<long long> diff = counts;
  for (int d = 0; d + 1 < static_cast<int>(counts.size()); ++d) {
    for (std::size_t k = 0; k + 1 < diff.size(); ++k) diff[k] = diff[k + 1] - diff[k];
    diff.pop_back();  // now the (d+1)-th differences
    bool zero = true;
    for (long long x : diff) zero = zero && x == 0;
    if (zero) return d;
  }
  return -1;
}

double log_log_slope(const std::vector<int>& n, const std::vector<long long>& counts) {
  if (n.size() != counts.size() || n.size() < 2)
    throw std::invalid_argument("log_log_slope: need two or more (n, count) pairs");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(n.size());
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (n[k] <= 0 || counts[k] <= 0) throw std::invalid_argument("log_log_slope: a value <= 0");
    const double x = std::log(n[k]), y = std::log(static_cast<double>(counts[k]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

int op_count_crossover(const std::vector<OpCountRow>& rows) {
  for (const OpCountRow& row : rows)
    if (row.lagrange.total() < row.newton_euler.total()) return row.n;
  return 0;
}

}  // namespace dynlab
