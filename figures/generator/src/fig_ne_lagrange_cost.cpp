// Newton-Euler against Lagrange, cost: lib's operation counts (op_count.hpp) over n, the growth
// each shows (exact polynomial degree, log-log slope) and the crossover, all computed here.
#include "fig_ne_lagrange_cost.hpp"

#include <fmt/format.h>

#include "dynlab/dynamics/op_count.hpp"

namespace dynlab::figures::detail {

using namespace plot2d;

FigurePtr fig_ne_lagrange_cost(Context&) {
  const std::vector<OpCountRow> rows = ne_lagrange_op_counts();
  std::vector<int> n;
  std::vector<long long> ne, lagrange;
  std::vector<double> x, ne_y, lagrange_y;
  for (const OpCountRow& r : rows) {
    n.push_back(r.n);
    ne.push_back(r.newton_euler.total());
    lagrange.push_back(r.lagrange.total());
    x.push_back(r.n);
    ne_y.push_back(static_cast<double>(ne.back()));
    lagrange_y.push_back(static_cast<double>(lagrange.back()));
  }
  const int crossover = op_count_crossover(rows);
  LinePlot p;
  p.title = crossover
                ? fmt::format("Lagrange needs fewer operations from n = {}", crossover)
                : fmt::format("No crossover in n = {}..{}; at n = {} Lagrange needs {}× as many",
                              n.front(), n.back(), n.back(),
                              num(lagrange_y.back() / ne_y.back(), "%.1f"));  // the table's digits
  p.x.label = "n (links of a generated chain)";
  p.y = AxisOptions{"operations per τ(q, q̇, q̈): ×, +, ÷, cos, sin", {}, {}, Scale::log};
  // Each named with the growth it shows: the exact degree where one polynomial fits all points
  // (Newton-Euler), and the log-log slope.
  auto label = [&](const char* name, const std::vector<long long>& counts) {
    const int degree = exact_polynomial_degree(counts);
    const std::string slope = "log-log slope " + num(log_log_slope(n, counts), "%.2f");
    return degree >= 0 ? fmt::format("{}: degree {} in n, {}", name, degree, slope)
                       : fmt::format("{}: {}", name, slope);
  };
  p.add(label("Newton–Euler (rne), O(n)", ne), x, ne_y,
        SeriesStyle{series_color(0), Dash::solid, Marker::circle});
  p.add(label("Lagrange (autodiff), O(n⁴)", lagrange), x, lagrange_y,
        SeriesStyle{series_color(1), Dash::dashed, Marker::square});
  p.legend = LegendPlace::bottom_right;  // under Newton-Euler's line, where nothing is drawn
  return std::make_shared<LinePlot>(std::move(p));
}

}  // namespace dynlab::figures::detail
