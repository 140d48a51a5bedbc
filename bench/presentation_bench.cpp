// Timings of the presentation layer's long jobs (Google Benchmark, real time; run by bench/run
// with --benchmark_filter or directly):
//   grade/newton-euler  — grading the model answer end to end: compile + link + 18 sandboxed cases
//                         + report (issue goal: under 3 s on a 2-core machine)
//   grade/looping-submission — the sample that loops in every function, default limits: the
//                         sandbox's containment must grade it in under 30 s (issues 13, 20)
//   grade/sleeping-submission — the sample that sleeps in every function (no CPU limit ends it,
//                         only the wall clock): also under 30 s (issue 20)
//   grade/cases-server-vs-process — the model answer's cases, one sandboxed process per case
//                         against one case server for them all (a fresh fork per case), same
//                         build, interleaved: server_vs_process is their ratio (issue 20)
//   grade/slowest-model-case — every assignment's model answer on all its cases through the case
//                         server: the slowest case, the evidence for the default wall limit
//   sandbox/case-process — one case's process under the sandbox (bubblewrap, own user, limits)
//                         running /bin/true: what each case run costs before the harness works
//   render/puma-1024x768 — one 4x-MSAA frame of the Puma 560 after the first (frames per second)
//   motion/frame-1024x768 — a frame of the jtraj animation (render + APNG) over its still render
//   grade/class-of-30    — `grade --batch --jobs 2` on a class of 30 newton-euler submissions (the
//                         model answer, the samples that build, crash or are refused, and every
//                         known wrong variant, in turn; not the endless loop, whose CPU limit alone
//                         would set the time); its peer, grade/one-of-the-class, grades the model
//                         answer alone in the same process: the ratio is batch time per student
//                         against one student graded alone (issue 9: submissions per minute;
//                         issue 20: 40 per minute). Its counters are where a student's time goes,
//                         seconds per student summed over the class's results.json timings
//                         (extra_data.timings): compile, checks (nm, readelf), link, cases (the
//                         sandboxed case runs), mistakes (matching known variants), report (of
//                         which render: the 3D picture); share_* are each stage's part of the sum;
//                         renders_made / renders_reused: the report's pictures per student
//                         rendered and found already made by another student's grading. Its
//                         second peer, in the same process just before and after the class: the
//                         bare compile of the model answer (the grader's compile command, no
//                         sandbox; bare_compile_s, the median of six), so per_student_in_bare_compiles
//                         (wall seconds per student over one bare compile) compares runs on a
//                         faster or slower, busier or quieter machine; variants_kept: the known
//                         mistakes' builds taken from the build (build/variant-builds), not compiled.
// After the run, bench_main.cpp prints each goal with met or MISSED and the load average.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/batch.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/render3d/render3d.hpp"
#ifdef DYNLAB_BENCH_HAVE_FIGURES
#include "dynlab/figures/motion.hpp"
#include "dynlab/render3d/apng.hpp"
#endif
#include "dynlab/util/files.hpp"
#include "goals.hpp"

namespace {

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

/// The stages of extra_data.timings, in the order a grading runs them.
constexpr const char* stages[] = {"compile", "checks", "link", "cases", "mistakes", "report", "render"};

/// A grading's stage times as counters: seconds (`<stage>_s`) and, but for render (part of
/// report), shares of their sum (`share_<stage>`); `per` divides the sums (students graded).
void stage_counters(benchmark::State& state, const std::map<std::string, double>& sums, double per) {
  double all = 0;
  for (const char* s : stages)
    if (std::string(s) != "render" && sums.count(s)) all += sums.at(s);
  for (const char* s : stages) {
    const double v = sums.count(s) ? sums.at(s) : 0;
    state.counters[std::string(s) + "_s"] = v / per;
    if (std::string(s) != "render" && all > 0) state.counters["share_" + std::string(s)] = v / all;
  }
  if (sums.count("case_runs")) state.counters["case_runs"] = sums.at("case_runs") / per;
  // The report's pictures per student: rendered, and found already made (issue 20's cache).
  for (const char* r : {"renders_made", "renders_reused"})
    if (sums.count(r)) state.counters[r] = sums.at(r) / per;
}

/// Adds results.json's extra_data.timings to sums.
void add_timings(const dynlab::grader::json& results, std::map<std::string, double>& sums) {
  if (!results.contains("extra_data") || !results["extra_data"].contains("timings")) return;
  for (const auto& [stage, seconds] : results["extra_data"]["timings"].items())
    if (seconds.is_number()) sums[stage] += seconds.get<double>();
  if (results["extra_data"].contains("renders"))
    for (const char* r : {"made", "reused"})
      sums[std::string("renders_") + r] += results["extra_data"]["renders"].value(r, 0.0);
}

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
    if (e.path().stem() == "loops-forever" || e.path().stem() == "sleeps") continue;  // the limits would set the time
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

/// Seconds of one bare compile of the assignment's model answer: the grader's own compile command
/// (compile_command: its flags, headers and precompiled header), run directly, with no sandbox,
/// objects into dir. A grading's peer that the machine's speed and load move as they move it.
double bare_compile_seconds(const dynlab::grader::Assignment& a, const std::string& dir) {
  using namespace dynlab::grader;
  const std::string source = toolchain().solutions_dir + "/" + a.name + "/" + a.files().front();
  const std::vector<std::string> cmd = compile_command(a, source, dir + "/bare.o", dir + "/bare.d", false);
  std::vector<char*> argv;
  for (const std::string& arg : cmd) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  int status = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0 || ::waitpid(pid, &status, 0) != pid ||
      !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The median of `runs` bare compiles (bare_compile_seconds), appended to `all`; false if one failed.
bool bare_compiles(const dynlab::grader::Assignment& a, int runs, std::vector<double>& all) {
  const dynlab::grader::ScratchDir dir("dynlab-bench-bare");
  for (int k = 0; k < runs; ++k) {
    const double s = bare_compile_seconds(a, dir.path);
    if (s < 0) return false;
    all.push_back(s);
  }
  return true;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void grade_class(benchmark::State& state) {
  using namespace dynlab::grader;
  namespace fs = std::filesystem;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const fs::path root = fs::temp_directory_path() / "dynlab-bench-class";
  const std::size_t students = make_class(root / "submissions");
  double seconds = 0, once = 0, taken = 0;
  std::map<std::string, double> sums;
  // The peer: bare compiles of the model answer just before and just after the class, in the
  // same process and conditions; the class's time per student is reported in these units too.
  constexpr int bare_runs = 3;
  std::vector<double> bare;
  if (!bare_compiles(a, bare_runs, bare)) state.SkipWithError("the bare compile of the model answer failed");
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
    once += s.mistakes_seconds;
    taken += static_cast<double>(s.mistakes_builds_taken);
    for (const auto& e : fs::directory_iterator(o.out_dir))
      if (fs::exists(e.path() / "results.json"))
        add_timings(json::parse(dynlab::read_file((e.path() / "results.json").string())), sums);
  }
  if (!bare_compiles(a, bare_runs, bare)) state.SkipWithError("the bare compile of the model answer failed");
  const double graded = static_cast<double>(students * state.iterations());
  const double per_minute = graded * 60.0 / seconds;
  state.counters["per_minute"] = per_minute;
  // Before the students: the known wrong variants, built (those the build has not kept) and run
  // once for the class; variants_kept: how many of their builds were the build's own.
  state.counters["variants_once_s"] = once / static_cast<double>(state.iterations());
  state.counters["variants_kept"] = taken / static_cast<double>(state.iterations());
  stage_counters(state, sums, graded);
  // The class in bare compiles: wall seconds per student (two at a time) over one bare compile.
  const double bare_s = median(bare), per_student_s = seconds / graded, in_bare = per_student_s / bare_s;
  const double goal_in_bare = 60.0 / 40.0 / bare_s;  // 40 per minute, in this run's bare compiles
  state.counters["bare_compile_s"] = bare_s;
  state.counters["per_student_s"] = per_student_s;
  state.counters["per_student_in_bare_compiles"] = in_bare;
  char measured[32], ratio[32], goal[40];
  std::snprintf(measured, sizeof measured, "%.1f /min", per_minute);
  dynlab::bench::record_goal("grade/class-of-30 --jobs 2", measured, ">= 40 /min", per_minute >= 40);
  std::snprintf(ratio, sizeof ratio, "%.2f", in_bare);
  std::snprintf(goal, sizeof goal, "<= %.2f (40/min)", goal_in_bare);
  dynlab::bench::record_goal("  per student / bare compile", ratio, goal, in_bare <= goal_in_bare);
  fs::remove_all(root);
}
BENCHMARK(grade_class)->Name("grade/class-of-30")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void grade_one_of_the_class(benchmark::State& state) {
  using namespace dynlab::grader;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const std::string out = (std::filesystem::temp_directory_path() / "dynlab-bench-one-of-the-class").string();
  std::map<std::string, double> sums;
  for (auto _ : state) {
    const GradeResult r = grade_submission(a, toolchain().solutions_dir + "/newton-euler", sets, {});
    write_reports(r, out);
    add_timings(dynlab::grader::json::parse(dynlab::read_file(out + "/results.json")), sums);
    if (r.score < r.max_score - 1e-6) state.SkipWithError("the model answer did not get full marks");
  }
  stage_counters(state, sums, static_cast<double>(state.iterations()));
  std::filesystem::remove_all(out);
}
BENCHMARK(grade_one_of_the_class)->Name("grade/one-of-the-class")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// A runaway sample (autograder/samples/newton-euler/<name>.change) graded on the visible and
/// hidden cases with the default limits; records its goal, under 30 s.
void grade_runaway(benchmark::State& state, const std::string& name) {
  using namespace dynlab::grader;
  namespace fs = std::filesystem;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const fs::path dir = fs::temp_directory_path() / ("dynlab-bench-" + name);
  write_changed_solution(a, (samples_dir(a) / (name + ".change")).string(), dir.string());
  double seconds = 0;
  int timed_out = 0, not_run = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const GradeResult r = grade_submission(a, dir.string(), sets, {});
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.build.ok) state.SkipWithError(("the " + name + " sample did not build").c_str());
    timed_out = not_run = 0;
    for (const CaseResult& c : r.cases) timed_out += c.timed_out ? 1 : 0;
    for (const CaseResult& c : r.cases) not_run += c.reason.rfind("not run:", 0) == 0 ? 1 : 0;
  }
  state.counters["goal_s"] = 30;
  state.counters["timed_out_cases"] = timed_out;  // full timeouts: one per function (the case server stops it)
  state.counters["not_run_cases"] = not_run;
  dynlab::bench::record_goal("grade/" + name, seconds_text(seconds), "< 30 s", seconds < 30);
  fs::remove_all(dir);
}

/// The sample that loops in every function, with the default limits (Limits, GradeOptions) on the
/// visible and hidden cases: the containment rules (after_timeout_seconds after a timeout, a
/// function stopped at its first) must grade it in under 30 s. Its peer: grade/one-of-the-class.
void grade_looping(benchmark::State& state) {
  grade_runaway(state, "loops-forever");
}
BENCHMARK(grade_looping)->Name("grade/looping-submission")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

/// The sample that sleeps in every function: it uses no CPU, so only the wall-clock limit and the
/// containment rules end its cases; under 30 s as the looping one. Its peer: grade/one-of-the-class.
void grade_sleeping(benchmark::State& state) { grade_runaway(state, "sleeps"); }
BENCHMARK(grade_sleeping)->Name("grade/sleeping-submission")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

/// One case's process under the sandbox as a case runs (bubblewrap where it works, a user of its
/// own, the case's limits), running /bin/true: the cost of each case run before any harness code.
void case_process(benchmark::State& state) {
  using namespace dynlab::grader;
  Limits limits;
  limits.isolate = true;
  limits.own_user = true;
  for (auto _ : state) {
    const ScratchDir scratch("dynlab-bench-case");
    const RunResult r = run_sandboxed({"/bin/true"}, "", scratch.path, limits);
    if (r.exit_code != 0) state.SkipWithError(("/bin/true " + r.describe()).c_str());
  }
  state.counters["bubblewrap"] = bubblewrap_usable(limits.drop_privileges) ? 1 : 0;
}
BENCHMARK(case_process)->Name("sandbox/case-process")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(30);

/// The model answer's visible and hidden cases, run with one build in two ways, interleaved in
/// each iteration: a fresh sandboxed process per case (run_case, as the grader ran every case
/// before the case server) and one case server for all of them (run_cases, as it grades now).
/// Counters: seconds of each per iteration and server_vs_process, their ratio (issue 20).
void cases_server_vs_process(benchmark::State& state) {
  using namespace dynlab::grader;
  const Assignment& a = find_assignment("newton-euler");
  const std::vector<CaseSet> sets = all_newton_euler_cases();
  const ScratchDir work("dynlab-bench-server");
  const BuildResult b = build_submission(a, toolchain().solutions_dir + "/newton-euler", work.path);
  if (!b.ok) {
    state.SkipWithError("the model answer did not build");
    return;
  }
  std::map<std::string, std::vector<const Case*>> by_function;
  for (const CaseSet& s : sets)
    for (const Case& c : s.cases) by_function[c.function].push_back(&c);
  std::vector<const Case*> grouped;  // by function, as grading serves them
  for (const auto& [function, cases] : by_function) grouped.insert(grouped.end(), cases.begin(), cases.end());
  const std::size_t n = grouped.size();
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const auto each_process = [&] {
    const auto t = std::chrono::steady_clock::now();
    for (const Case* c : grouped) benchmark::DoNotOptimize(run_case(b.binary, *c, Limits{}));
    return since(t);
  };
  const auto one_server = [&] {
    const auto t = std::chrono::steady_clock::now();
    for (const CaseOutcome& o : run_cases(b.binary, grouped, Limits{}))
      if (!o.has_outputs) state.SkipWithError(("a model answer's case failed: " + o.reason).c_str());
    return since(t);
  };
  double per_process = 0, served = 0;
  bool server_first = false;
  for (auto _ : state) {  // the order alternates, so neither way always runs on a warmer machine
    if (server_first) served += one_server();
    per_process += each_process();
    if (!server_first) served += one_server();
    server_first = !server_first;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["cases"] = static_cast<double>(n);
  state.counters["process_per_case_s"] = per_process / it;
  state.counters["one_server_s"] = served / it;
  state.counters["server_vs_process"] = served / per_process;
}
BENCHMARK(cases_server_vs_process)->Name("grade/cases-server-vs-process")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

/// Every assignment's model answer on all its cases (visible and hidden), through the case server
/// as grading runs them: the slowest case's own run (fork to end) is the evidence for the default
/// per-case wall limit (issue 20). Counters: that case's seconds, the default wall limit, and
/// margin = wall limit / slowest case (README: the limit is at least 20 times the slowest case).
void slowest_model_case(benchmark::State& state) {
  using namespace dynlab::grader;
  namespace fs = std::filesystem;
  double slowest = 0;
  std::size_t n = 0;
  std::string which;
  for (auto _ : state) {
    for (const Assignment& a : assignments()) {
      std::map<std::string, std::vector<const Case*>> by_function;
      std::vector<CaseSet> sets;
      for (const char* set : {"visible", "hidden"}) {
        const fs::path file = fs::path(toolchain().cases_dir) / a.name / (std::string(set) + ".xml");
        if (fs::exists(file)) sets.push_back(read_cases(file.string()));
      }
      if (sets.empty()) continue;
      const ScratchDir work("dynlab-bench-slowest");
      const BuildResult b = build_submission(a, toolchain().solutions_dir + "/" + a.name, work.path);
      if (!b.ok) {
        state.SkipWithError((a.name + ": the model answer did not build").c_str());
        return;
      }
      for (const CaseSet& s : sets)
        for (const Case& c : s.cases) by_function[c.function].push_back(&c);
      for (const auto& [function, cases] : by_function) {
        const std::vector<CaseOutcome> served = run_cases(b.binary, cases, Limits{});
        for (std::size_t k = 0; k < cases.size(); ++k, ++n) {
          if (!served[k].has_outputs) state.SkipWithError((a.name + ": a model answer's case failed: " + served[k].reason).c_str());
          if (served[k].seconds > slowest) slowest = served[k].seconds, which = a.name + " " + cases[k]->id;
        }
      }
    }
  }
  state.counters["cases"] = static_cast<double>(n) / static_cast<double>(state.iterations());
  state.counters["slowest_case_s"] = slowest;
  state.counters["wall_default_s"] = Limits{}.wall_seconds;
  state.counters["margin"] = Limits{}.wall_seconds / slowest;
  state.SetLabel("slowest: " + which);
}
BENCHMARK(slowest_model_case)->Name("grade/slowest-model-case")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void render_puma(benchmark::State& state) {
  const dynlab::Model puma(dynlab::load_robot("puma560").robot);
  dynlab::render3d::Scene scene;
  scene.add_robot(puma, *puma.robot().configuration("qn"));
  dynlab::render3d::Renderer renderer;
  renderer.render(scene);  // the first frame compiles the shaders
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(render_puma)->Name("render/puma-1024x768")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

#ifdef DYNLAB_BENCH_HAVE_FIGURES
/// One frame of the jtraj animation (render + APNG encoding, the figures' `animate` step) against
/// its peer, the still render of the same pose and view, alternated in the same loop so that the
/// machine's load weighs on both alike. The goal is the renderer's 12 fps at 1024x768: encoding
/// may not slow a frame by more than the still's own time allows, frame / still <= 1.25 (a still
/// at 12 fps leaves the animation at >= 9.6 fps); reported as the frame rate that ratio gives at
/// the still's measured rate.
void motion_frame(benchmark::State& state) {
  dynlab::figures::Context ctx;
  const dynlab::figures::MotionClip clip = dynlab::figures::motion_clip(ctx, "jtraj-motion");
  const dynlab::render3d::RenderOptions view = dynlab::figures::motion_view(ctx, clip);
  const auto rows = static_cast<int>(clip.q.rows());
  dynlab::figures::render_motion_pose(ctx, clip, view, clip.q.row(0).transpose());  // shaders
  dynlab::render3d::ApngWriter apng(view.width, view.height, rows);
  double still_s = 0, frame_s = 0;
  int i = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const dynlab::VecX q = clip.q.row(i % rows).transpose();
    const auto t0 = clock::now();
    benchmark::DoNotOptimize(dynlab::figures::render_motion_pose(ctx, clip, view, q));  // the peer
    const auto t1 = clock::now();
    if (i < rows) apng.add(dynlab::figures::render_motion_pose(ctx, clip, view, q), 0.04);
    const auto t2 = clock::now();
    still_s += std::chrono::duration<double>(t1 - t0).count();
    frame_s += std::chrono::duration<double>(t2 - t1).count();
    ++i;
  }
  const double ratio = frame_s / still_s, still_fps = i / still_s;
  state.counters["still_ms"] = 1e3 * still_s / i;
  state.counters["frame_ms"] = 1e3 * frame_s / i;
  state.counters["frame_over_still"] = ratio;
  char measured[64];
  std::snprintf(measured, sizeof measured, "%.2f (still %.1f fps, frame %.1f fps)", ratio, still_fps,
                still_fps / ratio);
  dynlab::bench::record_goal("motion/frame-1024x768 over its still", measured, "<= 1.25", ratio <= 1.25);
}
BENCHMARK(motion_frame)->Name("motion/frame-1024x768")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(51);
#endif

}  // namespace

// main: bench_main.cpp (Google Benchmark after --version).
