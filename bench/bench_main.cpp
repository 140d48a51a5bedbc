// The main of the presentation and workbook benchmarks: Google Benchmark's BENCHMARK_MAIN body,
// after --version (which Google Benchmark does not know), then the table of goals (goals.hpp).
#include <benchmark/benchmark.h>

#include "dynlab/version.hpp"
#include "goals.hpp"

int main(int argc, char** argv) {
  if (dynlab::answered_version(argc, argv)) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  dynlab::bench::print_goals();
  benchmark::Shutdown();
  return 0;
}
