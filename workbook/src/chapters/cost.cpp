// The Lagrange chapter's section "What each costs": lib's operation counts of one inverse dynamics
// by Newton-Euler and by the Lagrangian (autodiff) route on generated chains, n = 2..12. Every
// number is computed here from ne_lagrange_op_counts(); none is typed.
#include "cost.hpp"

#include <string>
#include <utility>
#include <vector>

#include "dynlab/dynamics/op_count.hpp"

namespace dynlab::workbook {

namespace {

std::string count(long long x) { return num(static_cast<double>(x), 0); }

std::vector<long long> totals(const std::vector<OpCountRow>& rows, bool lagrange) {
  std::vector<long long> out;
  for (const OpCountRow& r : rows) out.push_back(lagrange ? r.lagrange.total() : r.newton_euler.total());
  return out;
}

/// The longest run of counts from the first that one polynomial follows: its last index and its
/// degree (as exact_polynomial_degree finds it, the same over two successive lengths), or {0, -1}.
std::pair<std::size_t, int> polynomial_run(const std::vector<long long>& counts) {
  std::pair<std::size_t, int> run{0, -1};
  int previous = -1;
  for (std::size_t m = 2; m <= counts.size(); ++m) {
    const int d = exact_polynomial_degree({counts.begin(), counts.begin() + static_cast<long>(m)});
    if (d >= 0 && d == previous)
      run = {m - 1, d};
    else if (run.second >= 0)
      break;
    previous = d;
  }
  return run;
}

}  // namespace

void cost_section(Writer& w, Document& d, const Numbers& /*n*/) {
  const std::vector<OpCountRow> rows = ne_lagrange_op_counts();
  std::vector<int> ns;
  for (const OpCountRow& r : rows) ns.push_back(r.n);
  const std::vector<long long> ne = totals(rows, false), lagrange = totals(rows, true);
  const OpCountRow& first = rows.front();
  const OpCountRow& second = rows[1];
  const OpCountRow& last = rows.back();
  const int crossover = op_count_crossover(rows);
  const std::pair<std::size_t, int> run = polynomial_run(lagrange);
  w.section("What each costs: Newton-Euler against Lagrange");
  d.paragraph(
      "Both give the same τ; they differ in work. lib counts it by running its own code on a scalar "
      "that tallies each multiplication, addition, division and cos or sin (<tt>rne_op_count</tt>, "
      "<tt>lagrange_op_count</tt>), on generated chains of n = " + std::to_string(first.n) + " to " +
      std::to_string(last.n) + " revolute links. Each added link costs Newton-Euler the same " +
      count(second.newton_euler.multiplications - first.newton_euler.multiplications) +
      " multiplications, " + count(second.newton_euler.additions - first.newton_euler.additions) +
      " additions and " + count(second.newton_euler.trig - first.newton_euler.trig) +
      " trigonometric calls: its count is exactly a polynomial of degree " +
      std::to_string(exact_polynomial_degree(ne)) + " in n. The Lagrangian route differentiates M(q) "
      "and u(q) by forward-mode autodiff: n link Jacobians, each product carrying n derivatives, "
      "give a count that is exactly a polynomial of degree " +
      std::to_string(run.second) + " in n up to n = " + std::to_string(rows[run.first].n) +
      ". Past it Eigen evaluates the n × n products of M by its blocked kernel instead of a "
      "coefficient loop, which does other arithmetic, and the count jumps. Over the whole range it "
      "grows as n to the power " + num(log_log_slope(ns, lagrange), 2) + " (least squares of log "
      "count over log n; Newton-Euler: " + num(log_log_slope(ns, ne), 2) + "): O(n⁴) is the limit, "
      "not yet reached at n = " + std::to_string(last.n) + ".");
  d.table({"n", "Newton-Euler ×, +, trig", "Lagrange ×, +, trig", "Lagrange / NE"},
          [&] {
            std::vector<std::vector<std::string>> body;
            for (const OpCountRow& r : rows)
              body.push_back({std::to_string(r.n),
                              count(r.newton_euler.multiplications) + ", " +
                                  count(r.newton_euler.additions) + ", " + count(r.newton_euler.trig),
                              count(r.lagrange.multiplications) + ", " + count(r.lagrange.additions) +
                                  ", " + count(r.lagrange.trig),
                              num(static_cast<double>(r.lagrange.total()) /
                                      static_cast<double>(r.newton_euler.total()), 1)});
            return body;
          }(),
          {0.1, 0.3, 0.35, 0.25});
  const std::string f = w.next_fig();
  d.paragraph(
      (crossover ? "Lagrange needs fewer operations from n = " + std::to_string(crossover) + "."
                 : "There is no crossover in n = " + std::to_string(first.n) + ".." +
                       std::to_string(last.n) + ": Newton-Euler needs fewer operations at every n, " +
                       num(static_cast<double>(first.lagrange.total()) /
                               static_cast<double>(first.newton_euler.total()), 1) +
                       " times fewer at n = " + std::to_string(first.n) + " and " +
                       num(static_cast<double>(last.lagrange.total()) /
                               static_cast<double>(last.newton_euler.total()), 1) +  // the table's digits
                       " times fewer at n = " + std::to_string(last.n) + ".") +
      " " + f + " draws the counts on a log axis. Times follow the counts: "
      "<tt>dynlab-bench-cost</tt> measures both in Google Benchmark, and <tt>--plot</tt> draws them.");
  w.figure(f, "ne-lagrange-cost", 0.75);
}

}  // namespace dynlab::workbook
