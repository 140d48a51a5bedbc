// The case server (issue 20): one sandboxed harness per grading, a fresh fork per case. Each
// case must stay as isolated as when it runs alone (static state, crashes), a function that runs
// out of time costs one full timeout, not one per case, and every function is graded as if it had
// a server of its own (a timeout, an unclean folder, a flood or the budget in one function never
// takes another's cases).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/grade.hpp"
#include "hostile_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace dynlab::grader;

namespace {

CaseSet statics_cases(const std::string& set) {
  return read_cases(toolchain().cases_dir + "/statics/" + set + ".xml");
}

/// The visible statics cases of one function.
std::vector<const Case*> cases_of(const CaseSet& set, const std::string& function) {
  std::vector<const Case*> out;
  for (const Case& c : set.cases)
    if (c.function == function) out.push_back(&c);
  return out;
}

/// A statics submission built in its own work folder (removed with it).
struct Built {
  explicit Built(const std::string& name, const std::string& includes, const std::string& body)
      : source(dynlab::test::statics_submission(name, includes, body)), work("dynlab-case-server-test") {
    result = build_submission(find_assignment("statics"), source, work.path);
  }
  ~Built() { fs::remove_all(source); }
  std::string source;
  ScratchDir work;
  BuildResult result;
};

}  // namespace

TEST_CASE("a submission that keeps static state gets in the case server what each case gets alone", "[case-server]") {
  // Right only on the first call in its process: a case that inherited another's state would fail.
  const Built b("static-state", "", "static int calls = 0; return ++calls == 1 ? right() : Eigen::Vector2d(1234, 5678);");
  REQUIRE(b.result.ok);
  const CaseSet visible = statics_cases("visible");
  const std::vector<const Case*> cases = cases_of(visible, "two_link_tip_torques");
  REQUIRE(cases.size() >= 2);
  const std::vector<CaseOutcome> served = run_cases(b.result.binary, cases, Limits{});
  REQUIRE(served.size() == cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    INFO(cases[k]->id << ": " << served[k].reason);
    REQUIRE(served[k].has_outputs);
    CHECK(served[k].outputs == run_case(b.result.binary, *cases[k], Limits{}));  // alone: its own process
    CaseResult r;
    r.max_score = 1;
    compare_outputs(find_assignment("statics").function("two_link_tip_torques"), cases[k]->expected,
                    served[k].outputs, r);
    CHECK(r.passed);
  }
}

TEST_CASE("a crash in one case of the case server leaves the next case untouched", "[case-server]") {
  // Crashes on the first visible case's inputs only (its l1), right on every other.
  const CaseSet visible = statics_cases("visible");
  const std::vector<const Case*> cases = cases_of(visible, "two_link_tip_torques");
  REQUIRE(cases.size() >= 2);
  const double l1 = cases[0]->inputs.at("l1").get<double>();
  char value[40];
  std::snprintf(value, sizeof value, "%.17g", l1);
  const Built b("crash-once", "#include <cstdlib>\n",
                std::string("if (std::abs(l1 - ") + value + ") < 1e-12) std::abort(); return right();");
  REQUIRE(b.result.ok);
  const std::vector<CaseOutcome> served = run_cases(b.result.binary, cases, Limits{});
  CHECK_THAT(served[0].reason, Catch::Contains("signal 6"));
  int others = 0;
  for (std::size_t k = 1; k < cases.size(); ++k) {
    INFO(cases[k]->id << ": " << served[k].reason);
    if (std::abs(cases[k]->inputs.at("l1").get<double>() - l1) < 1e-12) continue;
    CHECK(served[k].has_outputs);
    ++others;
  }
  CHECK(others >= 1);
}

TEST_CASE("a sleeping submission costs one full timeout per function, and every later case says why",
          "[case-server][waits]") {
  // The sample that sleeps in every function, graded on the visible and hidden cases with a 3 s
  // wall limit: the first case of the first function at 3 s, the first case of each later
  // function at the after-timeout limit, nothing else run; no case passes.
  const Assignment& a = find_assignment("newton-euler");
  const fs::path dir = fs::temp_directory_path() / "dynlab-case-server-sleeps";
  write_changed_solution(a, std::string(DYNLAB_SOURCE_DIR) + "/autograder/samples/newton-euler/sleeps.change",
                         dir.string());
  const std::vector<CaseSet> sets = {read_cases(toolchain().cases_dir + "/newton-euler/visible.xml"),
                                     read_cases(toolchain().cases_dir + "/newton-euler/hidden.xml")};
  GradeOptions options;
  options.limits.wall_seconds = 3;
  const GradeResult g = grade_submission(a, dir.string(), sets, options);
  fs::remove_all(dir);
  REQUIRE(g.build.ok);
  std::map<std::string, int> full_timeouts, not_run, cases;
  for (const CaseResult& r : g.cases) {
    INFO(r.id << ": " << r.reason);
    CHECK_FALSE(r.passed);
    CHECK(r.score == 0);
    ++cases[r.function];
    if (r.timed_out) {
      ++full_timeouts[r.function];
      CHECK_THAT(r.reason, Catch::StartsWith("timed out after"));
    } else {
      ++not_run[r.function];
      CHECK_THAT(r.reason, Catch::StartsWith("not run: earlier cases of this function timed out (") &&
                               Catch::Contains("timed out after"));
    }
  }
  REQUIRE(cases.size() == 3);
  for (const auto& [function, n] : cases) {
    INFO(function);
    CHECK(full_timeouts[function] == 1);
    CHECK(not_run[function] == n - 1);
  }
  CHECK(g.timings.case_runs == 3);  // one case run per function: 3 s + 2 x after_timeout_seconds in all
  CHECK(g.timings.case_servers == 3);  // each timeout ended its server; the next function got a new one
}

TEST_CASE("a grading's functions share one case server", "[case-server]") {
  const Assignment& a = find_assignment("statics");
  const std::vector<CaseSet> sets = {statics_cases("visible"), statics_cases("hidden")};
  const GradeResult g = grade_submission(a, toolchain().solutions_dir + "/statics", sets, GradeOptions{});
  REQUIRE(g.build.ok);
  std::set<std::string> functions;
  for (const CaseResult& r : g.cases) {
    INFO(r.id << ": " << r.reason);
    CHECK(r.passed);
    functions.insert(r.function);
  }
  CHECK(functions.size() == 3);
  CHECK(g.timings.case_runs == static_cast<int>(g.cases.size()));
  CHECK(g.timings.case_servers == 1);
}

TEST_CASE("the time budget is checked as each function starts: the function under way ends, later ones are not run",
          "[case-server]") {
  // Each call of the first function takes 0.3 s; the budget is 0.4 s from the build on. Both of
  // its cases run (a function under way is never cut), then the server stops before the next.
  const Built b("slow-first", "#include <unistd.h>\n", "::usleep(300000); return right();");
  REQUIRE(b.result.ok);
  GradeOptions options;
  options.prebuilt = &b.result;
  options.budget_seconds = 0.4;
  const GradeResult g = grade_submission(find_assignment("statics"), b.source, {statics_cases("visible")}, options);
  int passed = 0, not_run = 0;
  for (const CaseResult& r : g.cases) {
    INFO(r.function << " " << r.id << ": " << r.reason);
    if (r.function == "two_link_tip_torques") {
      CHECK(r.passed);
      passed += r.passed;
    } else {
      CHECK_THAT(r.reason, Catch::StartsWith("not run: the submission's time budget"));
      ++not_run;
    }
  }
  CHECK(passed == 2);
  CHECK(not_run == 2);
  CHECK(g.timings.case_servers == 1);
}

TEST_CASE("a file one case writes is gone in the next, and a thread it leaves is not running", "[case-server]") {
  // Each call writes a file in its folder, in $TMPDIR, in /tmp and in a folder of its own, reads
  // the first back (so the writes do land), and leaves a thread rewriting them. A case that found
  // any of them would answer wrong: with every case served by one process, only the server's reset
  // between cases keeps them apart.
  const Built b("leaves-files", "#include <chrono>\n#include <cstdio>\n#include <cstdlib>\n"
                                "#include <sys/stat.h>\n#include <thread>\n",
                R"(static char in_tmpdir[4096];  // static, no destructor: the thread outlives the call
  std::snprintf(in_tmpdir, sizeof in_tmpdir, "%s/left-by-a-case", std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  static const char* const paths[] = {"left-by-a-case", in_tmpdir, "/tmp/left-by-a-case",
                                      "its-folder/inner/left-by-a-case"};
  const auto write_all = [] {
    ::mkdir("its-folder", 0700);
    ::mkdir("its-folder/inner", 0700);
    for (const char* p : paths)
      if (std::FILE* f = std::fopen(p, "w")) std::fputs("from an earlier case", f), std::fclose(f);
  };
  bool seen = false;
  for (const char* p : paths)
    if (std::FILE* f = std::fopen(p, "r")) seen = true, std::fclose(f);
  write_all();
  std::FILE* back = std::fopen(paths[0], "r");
  if (!back) return Eigen::Vector2d(999, 999);
  std::fclose(back);
  std::thread([write_all] { for (;;) write_all(), std::this_thread::sleep_for(std::chrono::milliseconds(1)); }).detach();
  return seen ? Eigen::Vector2d(1234, 5678) : right();)");
  REQUIRE(b.result.ok);
  const CaseSet visible = statics_cases("visible");
  const std::vector<const Case*> cases = cases_of(visible, "two_link_tip_torques");
  REQUIRE(cases.size() >= 2);
  const std::vector<CaseOutcome> served = run_cases(b.result.binary, cases, Limits{});
  REQUIRE(served.size() == cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    INFO(cases[k]->id << ": " << served[k].reason);
    REQUIRE(served[k].has_outputs);
    CaseResult r;
    r.max_score = 1;
    compare_outputs(find_assignment("statics").function("two_link_tip_torques"), cases[k]->expected,
                    served[k].outputs, r);
    CHECK(r.passed);
  }
}

TEST_CASE("a case that removes what the harness is given stops its function, and the later cases say why",
          "[case-server]") {
  // The first call removes every file of its folder (the staged harness among them); the server
  // cannot put that back, so the next case is not run rather than run from another state.
  const Built b("removes-staged", "#include <filesystem>\n#include <system_error>\n",
                R"(std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(".", ec))
    if (e.is_regular_file(ec)) std::filesystem::remove(e.path(), ec);
  return right();)");
  REQUIRE(b.result.ok);
  // All the visible cases: the function's own, then the other functions', which do not remove
  // anything and run in a server of their own.
  const CaseSet visible = statics_cases("visible");
  const std::vector<const Case*> own = cases_of(visible, "two_link_tip_torques");
  REQUIRE(own.size() >= 2);
  std::vector<const Case*> cases = own;
  for (const Case& c : visible.cases)
    if (c.function != own[0]->function) cases.push_back(&c);
  REQUIRE(cases.size() > own.size());
  const std::vector<CaseOutcome> served = run_cases(b.result.binary, cases, Limits{});
  REQUIRE(served.size() == cases.size());
  INFO(served[0].reason);
  CHECK(served[0].has_outputs);  // the first case itself ran as usual
  for (std::size_t k = 1; k < cases.size(); ++k) {
    INFO(cases[k]->function << " " << cases[k]->id << ": " << served[k].reason);
    CHECK_FALSE(served[k].grader_failed);
    if (k < own.size()) {
      CHECK_FALSE(served[k].has_outputs);
      CHECK_THAT(served[k].reason, Catch::StartsWith("not run: the earlier case " + cases[0]->id + " left its scratch"));
    } else {
      CHECK(served[k].has_outputs);
    }
  }
}

TEST_CASE("a function's last case that leaves its folder unclean does not stop the next function", "[case-server]") {
  // Only the function's last visible case removes the staged files: the server finds that out
  // before the next function's first case, which then starts in a server of its own.
  const CaseSet visible = statics_cases("visible");
  const std::vector<const Case*> own = cases_of(visible, "two_link_tip_torques");
  REQUIRE(own.size() >= 2);
  const double l1 = own.back()->inputs.at("l1").get<double>();
  REQUIRE(std::abs(own.front()->inputs.at("l1").get<double>() - l1) > 1e-9);
  char value[40];
  std::snprintf(value, sizeof value, "%.17g", l1);
  const Built b("removes-last", "#include <cmath>\n#include <filesystem>\n#include <system_error>\n",
                std::string("if (std::abs(l1 - ") + value + R"() < 1e-12) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(".", ec))
      if (e.is_regular_file(ec)) std::filesystem::remove(e.path(), ec);
  }
  return right();)");
  REQUIRE(b.result.ok);
  const std::vector<const Case*> cases = {own.front(), own.back(), &visible.cases.back()};
  REQUIRE(cases[2]->function != own[0]->function);
  const std::vector<CaseOutcome> served = run_cases(b.result.binary, cases, Limits{});
  REQUIRE(served.size() == 3);
  for (const CaseOutcome& o : served) {
    INFO(o.reason);
    CHECK(o.has_outputs);
  }
}
