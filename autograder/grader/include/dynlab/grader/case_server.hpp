// Running one function's cases through the harness's case server (harness/case_server.cpp): one
// sandboxed process per function (bubblewrap, the case user and the loader paid once), a fresh fork
// of the pristine harness per case (no state carried from case to case). Each case keeps its own
// wall-clock and CPU limits and its own token; the server stops at the first case that runs out of
// time, and the function's later cases are reported as not run, with that diagnosis.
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

/// Runs `cases` (all of one function) with the built harness, one outcome per case in order.
/// Throws GraderOverloaded when the sandbox could not start, Interrupted on a stop request.
std::vector<CaseOutcome> run_function_cases(const std::string& harness, const std::vector<const Case*>& cases,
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
