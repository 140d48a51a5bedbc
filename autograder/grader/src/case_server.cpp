// A grading's cases through the harness's case server (see case_server.hpp and the protocol in
// harness/case_server.cpp).
#include "dynlab/grader/case_server.hpp"

#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <sstream>

#include "dynlab/grader/grade.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// How the server says case k ended ("#case <token> k how value microseconds").
struct Marker {
  std::string how;
  int value = 0;
  double seconds = 0;
};

struct ServerReport {
  std::map<std::size_t, Marker> ends;
  bool finished = false;    ///< the server's "#end" line came
  std::optional<std::size_t> unclean;  ///< the case the server did not start: the state was not restored
  std::optional<std::size_t> spent;    ///< the function's first case it did not start: the budget was spent
  std::string result_lines;  ///< the channel without the server's markers
};

/// Splits the channel into the server's markers (only those with its token count: a case cannot
/// know it) and everything else (the cases' result lines).
ServerReport read_channel(const std::string& channel, const std::string& marker_token) {
  ServerReport report;
  std::istringstream lines(channel);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string tag, token;
    fields >> tag >> token;
    if ((tag == "#case" || tag == "#end" || tag == "#unclean" || tag == "#spent") && token == marker_token) {
      std::size_t k = 0;
      Marker m;
      long micros = 0;
      fields >> k;
      if (tag == "#unclean" || tag == "#spent") {
        (tag == "#unclean" ? report.unclean : report.spent) = k;
        continue;
      }
      if (tag == "#end") {
        report.finished = true;
        continue;
      }
      if (fields >> m.how >> m.value >> micros) {
        m.seconds = double(micros) / 1e6;
        report.ends[k] = m;
      }
      continue;
    }
    report.result_lines += line + "\n";
  }
  return report;
}

/// The run of one case as run_case would have seen it.
RunResult case_run(const Marker& m, const RunResult& server) {
  RunResult r;
  r.seconds = m.seconds;
  r.output_truncated = server.output_truncated;
  if (m.how == "timeout") {
    r.timed_out = true;
  } else if (m.how == "signal") {
    r.signal = m.value;
    // The server kills only at the wall limit: SIGKILL otherwise is the hard CPU limit.
    r.cpu_exceeded = m.value == SIGXCPU || m.value == SIGKILL;
  } else {
    r.exit_code = m.value;
  }
  return r;
}

/// The budget as the server reads it: whole milliseconds, at least 1 (0 means none).
unsigned long budget_millis(double budget_seconds) {
  if (!(budget_seconds > 0)) return 0;
  return static_cast<unsigned long>(std::clamp(budget_seconds * 1000, 1.0, 1e11));
}

std::string request_frames(const std::vector<const Case*>& cases, const std::vector<std::string>& tokens,
                           const std::string& marker_token, const Limits& per_case, bool private_tmp,
                           double budget_seconds) {
  std::string in = marker_token + "\n" + std::to_string(static_cast<long>(per_case.wall_seconds * 1000)) + "\n" +
                   (private_tmp ? "1\n" : "0\n") + std::to_string(budget_millis(budget_seconds)) + "\n";
  for (std::size_t k = 0; k < cases.size(); ++k) {
    if (k > 0 && cases[k]->function != cases[k - 1]->function) in += "0\n";  // the next function begins
    const std::string request =
        json{{"token", tokens[k]}, {"function", cases[k]->function}, {"inputs", cases[k]->inputs}}.dump();
    in += std::to_string(request.size()) + "\n" + request;
  }
  return in;
}

/// How many of cases, from the first, are the first function's.
std::size_t first_function_size(const std::vector<const Case*>& cases) {
  std::size_t n = 0;
  while (n < cases.size() && cases[n]->function == cases[0]->function) ++n;
  return n;
}

/// One case's outcome from its run (case_run of its end marker).
CaseOutcome ended_case(const RunResult& r, const ServerReport& report, const std::string& token) {
  CaseOutcome o;
  o.ran = true;
  o.seconds = r.seconds;
  o.timed_out = r.timed_out || r.cpu_exceeded;
  try {
    o.outputs = case_outputs(r, report.result_lines, token, &o.reason);
    o.has_outputs = true;
  } catch (const std::runtime_error& e) {
    o.reason = e.what();
  }
  return o;
}

/// The outcomes the server's report gives, case by case, up to the end of the function that
/// stopped it (or the function it did not start).
ServedCases outcomes_of(const std::vector<const Case*>& cases, const std::vector<std::string>& tokens,
                        const ServerReport& report, const RunResult& run, double server_wall) {
  ServedCases served;
  std::string stopped;  // why the stopped function's later cases are not run
  const std::string* stopped_function = nullptr;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string& function = cases[k]->function;
    if (stopped_function && function != *stopped_function) break;  // the next function: a new server's
    if (report.spent == k) {
      served.budget_spent = true;
      break;
    }
    CaseOutcome o;
    const auto end = report.ends.find(k);
    if (stopped_function) {
      o.reason = stopped;
    } else if (end == report.ends.end() && k > 0 && report.unclean == k) {
      if (cases[k - 1]->function != function) break;  // the function before left it: this one starts afresh
      o.reason = "not run: the earlier case " + cases[k - 1]->id +
                 " left its scratch folder in a state the case server could not undo (it changed the files the "
                 "harness is given, or nested folders too deep to remove), so this case could not start as the "
                 "first did";
      stopped = o.reason;
      stopped_function = &function;
    } else if (end == report.ends.end()) {  // the server itself ended before this case did
      o.ran = true;
      if (report.finished) {
        o.reason = "could not run: grader overloaded (the case server could not start the case)";
        o.grader_failed = true;
        stopped = o.reason;
      } else {
        o.reason = run.timed_out ? fmt::format("timed out (the case server's {} s ran out)", static_cast<int>(server_wall))
                                 : run.describe();
        o.timed_out = run.timed_out || run.cpu_exceeded;
        stopped = "not run: the earlier case " + cases[k]->id + " ended the case server (" + o.reason + ")";
      }
      stopped_function = &function;
    } else {
      const RunResult r = case_run(end->second, run);
      o = ended_case(r, report, tokens[k]);
      if (o.timed_out) {
        stopped = "not run: earlier cases of this function timed out (" + cases[k]->id + ": " + r.describe() + ")";
        stopped_function = &function;
      }
    }
    served.outcomes.push_back(std::move(o));
  }
  return served;
}

}  // namespace

double server_wall_seconds(const Limits& per_case, std::size_t n) {
  return per_case.wall_seconds + 2 + double(n) * std::min(per_case.wall_seconds, after_timeout_seconds);
}

ServedCases serve_functions(const std::string& harness, const std::vector<const Case*>& cases, const Limits& per_case,
                            double budget_seconds) {
  std::vector<std::string> tokens;
  for (std::size_t k = 0; k < cases.size(); ++k) tokens.push_back(random_token());
  const std::string marker_token = random_token();
  const ScratchDir scratch("dynlab-cases");
  const std::string staged = stage_case(scratch.path, harness, models_for(harness));
  Limits server = per_case;
  server.isolate = true;
  server.own_user = true;
  server.wall_seconds = server_wall_seconds(per_case, cases.size());
  server.environment.push_back("DYNLAB_MODELS_DIR=" + (fs::path(scratch.path) / "models").string());
  // Inside bubblewrap the server has a pid namespace and a /tmp of its own, which it empties
  // between cases; in the plain sandbox TMPDIR is the scratch folder.
  const bool private_tmp = bubblewrap_usable(server.drop_privileges);
  const RunResult run =
      run_sandboxed({staged, "--cases"}, request_frames(cases, tokens, marker_token, per_case, private_tmp, budget_seconds),
                    scratch.path, server);
  const std::size_t first = first_function_size(cases);
  if ((run.output_truncated || run.channel_truncated) && first < cases.size())  // whose output was it?
    return serve_functions(harness, std::vector<const Case*>(cases.begin(), cases.begin() + first), per_case,
                           budget_seconds);
  return outcomes_of(cases, tokens, read_channel(run.channel, marker_token), run, server.wall_seconds);
}

std::vector<CaseOutcome> run_cases(const std::string& harness, const std::vector<const Case*>& cases,
                                   const Limits& per_case) {
  std::vector<CaseOutcome> out;
  while (out.size() < cases.size()) {  // each server settles at least its first case
    const ServedCases s = serve_functions(harness, std::vector<const Case*>(cases.begin() + out.size(), cases.end()), per_case);
    out.insert(out.end(), s.outcomes.begin(), s.outcomes.end());
  }
  return out;
}

}  // namespace dynlab::grader
