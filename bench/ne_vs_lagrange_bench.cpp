// dynlab-bench-cost: Newton-Euler against Lagrange, the time of one inverse dynamics τ(q, q̇, q̈)
// on generated chains of n = 2..12 links (lib's generated_chain). rne is O(n); lib's Lagrange is
// the symbolic-free forward-mode autodiff form, O(n⁴).
//   build/bin/dynlab-bench-cost [--plot cost.png] [Google Benchmark options]
// --plot draws the measured CPU times over n (log axis) and names the crossover, the smallest n
// from which Lagrange is the faster, or that there is none in 2..12.
#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#ifdef DYNLAB_BENCH_HAVE_PLOT2D
#include <fmt/format.h>

#include "dynlab/plot2d/plot2d.hpp"
#endif
#include "dynlab/dynamics/generated_chain.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/version.hpp"

namespace {

using namespace dynlab;

struct State {
  Model chain;
  VecX q, qd, qdd;
  explicit State(int n)
      : chain(generated_chain(n, 1)),
        q(VecX::LinSpaced(n, -1.0, 1.0)),
        qd(VecX::LinSpaced(n, 0.5, -0.5)),
        qdd(VecX::LinSpaced(n, 1.0, 2.0)) {}
};

void ne(benchmark::State& st) {
  const State s(static_cast<int>(st.range(0)));
  NewtonEulerData data;
  for (auto _ : st) {
    rne(s.chain, s.q, s.qd, s.qdd, {}, data);
    benchmark::DoNotOptimize(data.tau.data());
  }
  st.counters["n"] = static_cast<double>(st.range(0));
}

void lagrange(benchmark::State& st) {
  const State s(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    VecX tau = lagrange_inverse_dynamics(s.chain, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(tau.data());
  }
  st.counters["n"] = static_cast<double>(st.range(0));
}

}  // namespace

BENCHMARK(ne)->Name("cost/newton_euler")->DenseRange(2, 12)->Unit(benchmark::kMicrosecond);
BENCHMARK(lagrange)->Name("cost/lagrange")->DenseRange(2, 12)->Unit(benchmark::kMicrosecond);

namespace {

/// The console output, and each run's CPU time per iteration (µs) by family and n.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, std::map<int, double>> cpu_us;
  Collector() : ConsoleReporter(OO_None) {}  // plain text, as Google Benchmark writes to a pipe
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      const std::string name = run.benchmark_name();
      const std::size_t slash = name.rfind('/');
      const int n = std::stoi(name.substr(slash + 1));
      cpu_us[name.substr(0, slash)][n] = run.GetAdjustedCPUTime();  // in the run's unit, µs
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

#ifdef DYNLAB_BENCH_HAVE_PLOT2D
int plot(const Collector& c, const std::string& path) {
  const auto& ne_t = c.cpu_us.at("cost/newton_euler");
  const auto& la_t = c.cpu_us.at("cost/lagrange");
  std::vector<double> n, ne_y, la_y;
  int crossover = 0;
  for (const auto& [k, t] : ne_t) {
    if (!la_t.count(k)) continue;
    n.push_back(k);
    ne_y.push_back(t);
    la_y.push_back(la_t.at(k));
    if (!crossover && la_t.at(k) < t) crossover = k;
  }
  using namespace dynlab::plot2d;
  LinePlot p;
  p.title = crossover ? fmt::format("Lagrange is faster from n = {}", crossover)
                      : fmt::format("No crossover in n = {}..{}: rne is faster, {:.0f}× at n = {}",
                                    n.front(), n.back(), la_y.back() / ne_y.back(), n.back());
  p.x.label = "n (links of a generated chain)";
  p.y = AxisOptions{"CPU time per τ(q, q̇, q̈) [µs]", {}, {}, Scale::log};
  p.add("Newton–Euler, rne: O(n)", n, ne_y,
        SeriesStyle{series_color(0), Dash::solid, Marker::circle});
  p.add("Lagrange, autodiff: O(n⁴)", n, la_y,
        SeriesStyle{series_color(1), Dash::dashed, Marker::square});
  p.legend = LegendPlace::top_left;
  save_figure(p, path, {440, 270});
  std::cerr << "dynlab-bench-cost: wrote " << path << "\n";
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (dynlab::answered_version(argc, argv)) return 0;
  std::string plot_path;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--plot") == 0 && i + 1 < argc) {
      plot_path = argv[++i];
      continue;
    }
    args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();
  if (plot_path.empty()) return 0;
#ifdef DYNLAB_BENCH_HAVE_PLOT2D
  if (!collector.cpu_us.count("cost/newton_euler") || !collector.cpu_us.count("cost/lagrange")) {
    std::cerr << "dynlab-bench-cost: error: --plot needs both families (no --benchmark_filter)\n";
    return 2;
  }
  return plot(collector, plot_path);
#else
  std::cerr << "dynlab-bench-cost: error: --plot needs the figures room (plot2d), not built here\n";
  return 2;
#endif
}
