// Timings of the presentation layer's long jobs (Google Benchmark, real time; run by bench/run
// with --benchmark_filter or directly):
//   grade/newton-euler  — grading the model answer end to end: compile + link + 18 sandboxed cases
//                         + report (issue goal: under 3 s on a 2-core machine)
//   grade/looping-submission — the sample that loops in every function, default limits: the
//                         sandbox's containment must grade it in under 30 s (issue 13)
//   render/puma-1024x768 — one 4x-MSAA frame of the Puma 560 after the first (frames per second)
//   grade/class-of-30    — `grade --batch --jobs 2` on a class of 30 newton-euler submissions (the
//                         model answer, the samples that build, crash or are refused, and every
//                         known wrong variant, in turn; not the endless loop, whose CPU limit alone
//                         would set the time); its peer, grade/one-of-the-class, grades the model
//                         answer alone in the same process: the ratio is batch time per student
//                         against one student graded alone (issue 9: submissions per minute)
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/batch.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/render3d/render3d.hpp"

namespace {

/// newton-euler's visible and hidden cases, as an instructor grades them.
std::vector<dynlab::grader::CaseSet> all_newton_euler_cases() {
  using namespace dynlab::grader;
  return {read_cases(toolchain().cases_dir + "/newton-euler/visible.xml"),
          read_cases(toolchain().cases_dir + "/newton-euler/hidden.xml")};
}

void grade_newton_euler(benchmark::State& state) {
  using namespace dynlab::grader;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = {read_cases(toolchain().cases_dir + "/newton-euler/visible.xml")};
  const std::string out = (std::filesystem::temp_directory_path() / "dynlab-bench-grade").string();
  for (auto _ : state) {
    const GradeResult r = grade_submission(a, toolchain().solutions_dir + "/newton-euler", sets, {});
    write_reports(r, out);
    if (r.score < r.max_score - 1e-6) state.SkipWithError("the model answer did not get full marks");
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(grade_newton_euler)->Name("grade/newton-euler")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// autograder/samples/<assignment>: the sample submissions, as changes or folders.
std::filesystem::path samples_dir(const dynlab::grader::Assignment& a) {
  return std::filesystem::path(dynlab::grader::toolchain().cases_dir).parent_path() / "samples" / a.name;
}

/// The class: 30 folders under dir, cycling through the model answer, the samples and the variants.
std::size_t make_class(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  using namespace dynlab::grader;
  const Assignment& a = find_assignment("newton-euler");
  std::vector<fs::path> pool = {fs::path(toolchain().solutions_dir) / a.name};
  fs::remove_all(dir);
  for (const auto& e : fs::directory_iterator(samples_dir(a))) {
    if (e.path().stem() == "loops-forever") continue;
    if (e.path().extension() == ".change") {  // a mistake stored as its change (autograder/samples)
      pool.push_back(dir / "samples" / e.path().stem());
      write_changed_solution(a, e.path().string(), pool.back().string());
    } else if (e.is_directory()) {
      pool.push_back(e.path());
    }
  }
  for (const Fingerprint& f : fingerprints(a)) {
    pool.push_back(dir / "variants" / f.name);
    write_variant(a, f, pool.back().string());
  }
  for (std::size_t k = 0; k < 30; ++k) {
    const fs::path student = dir / "class" / ("student-" + std::to_string(100 + k));
    fs::create_directories(student);
    fs::copy(pool[k % pool.size()], student, fs::copy_options::recursive);
  }
  return 30;
}

void grade_class(benchmark::State& state) {
  using namespace dynlab::grader;
  namespace fs = std::filesystem;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const fs::path root = fs::temp_directory_path() / "dynlab-bench-class";
  const std::size_t students = make_class(root / "submissions");
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    BatchOptions o;
    o.submissions_dir = (root / "submissions" / "class").string();
    o.out_dir = (root / "out").string();
    o.jobs = 2;
    o.force = true;
    const BatchSummary s = grade_batch(a, sets, o);
    if (s.graded != students) state.SkipWithError("not every student was graded");
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["per_minute"] = static_cast<double>(students * state.iterations()) * 60.0 / seconds;
  fs::remove_all(root);
}
BENCHMARK(grade_class)->Name("grade/class-of-30")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void grade_one_of_the_class(benchmark::State& state) {
  using namespace dynlab::grader;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  for (auto _ : state) {
    const GradeResult r = grade_submission(a, toolchain().solutions_dir + "/newton-euler", sets, {});
    if (r.score < r.max_score - 1e-6) state.SkipWithError("the model answer did not get full marks");
  }
}
BENCHMARK(grade_one_of_the_class)->Name("grade/one-of-the-class")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// The sample that loops in every function, with the default limits (CPU 5 s, wall 10 s, budget
/// 60 s) on the visible and hidden cases: the containment rules (2 s after a timeout, a function
/// not run again after two) must grade it in under 30 s. Its peer: grade/one-of-the-class.
void grade_looping(benchmark::State& state) {
  using namespace dynlab::grader;
  namespace fs = std::filesystem;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const fs::path loops = fs::temp_directory_path() / "dynlab-bench-loops-forever";
  write_changed_solution(a, (samples_dir(a) / "loops-forever.change").string(), loops.string());
  for (auto _ : state) {
    const GradeResult r = grade_submission(a, loops.string(), sets, {});
    if (!r.build.ok) state.SkipWithError("the looping sample did not build");
  }
  state.counters["goal_s"] = 30;
  fs::remove_all(loops);
}
BENCHMARK(grade_looping)->Name("grade/looping-submission")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void render_puma(benchmark::State& state) {
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const dynlab::Model puma(dynlab::load_robot("puma560").robot);
  dynlab::render3d::Scene scene;
  scene.add_robot(puma, *puma.robot().configuration("qn"));
  dynlab::render3d::Renderer renderer;
  renderer.render(scene);  // the first frame compiles the shaders
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(render_puma)->Name("render/puma-1024x768")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

}  // namespace

// main: bench_main.cpp (Google Benchmark after --version).
