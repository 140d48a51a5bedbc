// dynlab-bench-cost: Newton-Euler against Lagrange, the time of one inverse dynamics τ(q, q̇, q̈)
// on generated chains of n = 2..12 links (lib's generated_chain). rne is O(n); lib's Lagrange is
// the symbolic-free forward-mode autodiff form, O(n⁴). The crossover is read from the output:
//   build/bin/dynlab-bench-cost --benchmark_format=json > cost.json
#include <benchmark/benchmark.h>

#include "dynlab/dynamics/generated_chain.hpp"
#include "dynlab/dynamics/lagrange.hpp"
#include "dynlab/dynamics/newton_euler.hpp"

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
