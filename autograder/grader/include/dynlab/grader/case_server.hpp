// Running a grading's cases through the harness's case server (harness/case_server.cpp): one
// sandboxed process for all of them (bubblewrap, the case user and the loader paid once), a fresh
// fork of the pristine harness per case (no state carried from case to case). Each case keeps its
// own wall-clock and CPU limits and its own token; the server stops at the first case that runs out
// of time, and that function's later cases are reported as not run, with that diagnosis. The
// functions after it are served by a new server, so each function is graded as if it had a server
// of its own.
#pragma once

#include <string>
#include <vector>

#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/sandbox.hpp"

namespace dynlab::grader {

/// How one case of a function ended.
struct CaseOutcome {
  bool ran = false;            ///< the server started it
  bool has_outputs = false;    ///< it returned outputs (flattened in `outputs`)
  json outputs;
  std::string reason;          ///< why there are no outputs; "output truncated" beside outputs
  bool timed_out = false;      ///< it ran out of wall-clock or CPU time
  bool grader_failed = false;  ///< the grader could not run it (not the student's failure)
  double seconds = 0;          ///< the case's own run, fork to end
};

/// The wall-clock limit of the whole server process for n cases: the case limit once (a
/// timeout stops the server), plus a margin per case; it only ends a server that misbehaves.
double server_wall_seconds(const Limits& per_case, std::size_t n);

/// What one case server did with cases grouped by function: the outcomes of the first
/// outcomes.size() cases, which end with a whole function's.
struct ServedCases {
  std::vector<CaseOutcome> outcomes;
  bool budget_spent = false;  ///< it stopped before the next function's first case: the budget was spent
};

/// Serves `cases` (grouped by function, in order) in one case server until a function stops it
/// (a timeout, a case that left its folder unclean, a server that ended early) or, at a function's
/// start, once budget_seconds (0: none) have passed: the outcomes up to the end of the function it
/// was in, and the later functions' cases are the caller's to serve in a new server. When the output
/// limit cut the server's output, only the first function's outcomes are kept, served again alone,
/// so that no function reads as cut because another flooded. Throws GraderOverloaded when the
/// sandbox could not start, Interrupted on a stop request.
ServedCases serve_functions(const std::string& harness, const std::vector<const Case*>& cases, const Limits& per_case,
                            double budget_seconds = 0);

/// Every one of `cases` (grouped by function, in order), one outcome per case in order: as many
/// case servers as the functions that stop one need (serve_functions), usually one.
std::vector<CaseOutcome> run_cases(const std::string& harness, const std::vector<const Case*>& cases,
                                   const Limits& per_case);

// Shared with run_case (grade.cpp).

/// Stages the harness and the robot models into a case's scratch folder; returns the harness's path there.
std::string stage_case(const std::string& scratch, const std::string& harness, const std::string& models);
/// The models the harness reads: its own copy beside a built submission, else the shipped ones.
std::string models_for(const std::string& harness);
/// A case's outputs (flattened) from a run and its result channel (the line with `token`), or
/// throws std::runtime_error with the reason (also put in *reason).
json case_outputs(const RunResult& run, const std::string& channel, const std::string& token, std::string* reason);

}  // namespace dynlab::grader
