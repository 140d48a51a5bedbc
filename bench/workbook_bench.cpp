// Time to build the whole workbook, both editions, end to end (Google Benchmark, real time): the
// figures built from scratch (a new renderer, so the first frame's shader compilation counts),
// then the student and the instructor edition laid out and written, each PDF atomically. Issue 8
// asks for under 20 s on a 2-core machine; run
//   build/bin/dynlab-bench-workbook
// and read the median (3 repetitions of one build each).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "dynlab/workbook/workbook.hpp"

namespace {

namespace fs = std::filesystem;
namespace wb = dynlab::workbook;

void both_editions(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / ("dynlab-bench-workbook-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int pages_student = 0, pages_instructor = 0, figures = 0;
  for (auto _ : state) {
    wb::Figures figs;  // fresh: every figure is built and rendered again
    wb::Options o;
    o.edition = wb::Edition::student;
    pages_student = wb::write_workbook(o, figs, dir / "workbook-student.pdf").pages;
    o.edition = wb::Edition::instructor;
    pages_instructor = wb::write_workbook(o, figs, dir / "workbook-instructor.pdf").pages;
    figures = figs.built();
  }
  state.counters["pages_student"] = pages_student;
  state.counters["pages_instructor"] = pages_instructor;
  state.counters["figures_built"] = figures;  // each once, shared by the two editions
  std::error_code ec;
  fs::remove_all(dir, ec);
}
BENCHMARK(both_editions)
    ->Name("workbook/both-editions")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3);

}  // namespace

// main: bench_main.cpp (Google Benchmark after --version).
