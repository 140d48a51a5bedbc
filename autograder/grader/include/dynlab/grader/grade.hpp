// Grading one submission: build it, run every case in its own sandboxed process, compare with the
// reference outputs, and explain each failure (for Newton-Euler: the first wrong link and
// quantity, with the lecture equation).
#pragma once

#include <string>
#include <vector>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/sandbox.hpp"

namespace dynlab::grader {

struct CaseResult {
  std::string id, function, set, note;
  double score = 0, max_score = 0;
  bool passed = false;
  bool manual = false;   ///< graded by hand later (the ethics rubric): neither passed nor failed, 0 of 0 points
  std::string reason;    ///< one line: "not done yet", "crashed (signal 11, ...)", "2 of 3 outputs wrong"
  std::string details;   ///< the element, expected and actual values; the first wrong quantity
  json expected, actual; ///< flattened outputs, for diagrams
  json inputs;
  /// The diagnosis as ids (results.json's tags): "mistake:<variant>" for each known mistake the
  /// outputs match, "first-wrong:<output>" and, for rne, "first-wrong:trace.<quantity>:link-<i>".
  std::vector<std::string> tags;
  bool timed_out = false;      ///< ended at the wall-clock or CPU limit
  bool grader_failed = false;  ///< the grader could not run it (overloaded): not the student's fault
};

/// Where one grading's wall time went (issue 20), in seconds; the build's stages are in
/// GradeResult::build. Carried into results.json as extra_data.timings (report.cpp).
struct GradeTimings {
  double cases = 0;       ///< running the cases in their case servers (bubblewrap's starts included)
  int case_servers = 0;   ///< sandboxed case servers started: one, and one more after each function that stopped one
  int case_runs = 0;      ///< cases run (each a fresh fork in a case server)
  double mistakes = 0;    ///< matching the known wrong variants (and building them, when not shared)
  double total = 0;       ///< grade_submission from start to end
};

struct GradeResult {
  std::string assignment, title, submission;
  BuildResult build;
  std::vector<CaseResult> cases;
  double score = 0, max_score = 0;
  std::vector<std::string> protections;  ///< which sandbox protections were in force
  bool grader_failed = false;            ///< some case could not be run by the grader itself
  GradeTimings timings;
};

/// Once a case timed out, its function's later cases are not run (case_server.hpp) and later
/// functions' cases get at most this many seconds (wall and CPU): the model answers take
/// milliseconds, and a looping submission must not cost minutes.
constexpr double after_timeout_seconds = 2;

class FingerprintCache;

struct GradeOptions {
  Limits limits;  ///< per case
  bool quiet = false;
  /// Known wrong variants, built once and shared by every grading that passes it (tests, one
  /// process grading many submissions); null: built per grading, only when a case failed.
  FingerprintCache* fingerprints = nullptr;
  double budget_seconds = 60;  ///< the whole submission's time, build included; the rest is not run
  /// The submission's build, already made by build_submission from these very files (the
  /// fingerprint tests grade each known variant with its cache's build); null: built here.
  const BuildResult* prebuilt = nullptr;
};

/// The points of each case: each function's points shared by its cases in proportion to weight.
double case_points(const Assignment& assignment, const std::vector<CaseSet>& sets, const Case& c);

/// Grades submission_dir (a folder with the assignment's files) against the case sets.
GradeResult grade_submission(const Assignment& assignment, const std::string& submission_dir,
                             const std::vector<CaseSet>& sets, const GradeOptions& options);

/// Runs one case with a built harness and returns the outputs (flattened), or throws
/// std::runtime_error with the reason (used by make-cases with the solution's harness).
json run_case(const std::string& harness, const Case& c, const Limits& limits, std::string* reason = nullptr,
              RunResult* run = nullptr);

/// The remark on a wrong output that is the expected one with every sign flipped. A diagnosis
/// (a known mistake's fingerprint) replaces it: add_likely_mistakes removes it where one matches.
extern const char* const sign_remark;

/// Compares actual with expected outputs under the function's tolerances; fills the result's
/// score fraction, reason and details. Elements are named as the lecture does, 1-based
/// ("v̇ of link 2, z (v_dot)", "τ₂ (tau)", "M(1,2) (M)").
void compare_outputs(const FunctionSpec& function, const json& expected, const json& actual, CaseResult& result);

}  // namespace dynlab::grader
