// One function's cases through the harness's case server (see case_server.hpp and the protocol
// in harness/case_server.cpp).
#include "dynlab/grader/case_server.hpp"

#include <signal.h>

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
    if ((tag == "#case" || tag == "#end" || tag == "#unclean") && token == marker_token) {
      std::size_t k = 0;
      Marker m;
      long micros = 0;
      fields >> k;
      if (tag == "#unclean") {
        report.unclean = k;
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

std::string request_frames(const std::vector<const Case*>& cases, const std::vector<std::string>& tokens,
                           const std::string& marker_token, const Limits& per_case, bool private_tmp) {
  std::string in = marker_token + "\n" + std::to_string(static_cast<long>(per_case.wall_seconds * 1000)) + "\n" +
                   (private_tmp ? "1\n" : "0\n");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string request =
        json{{"token", tokens[k]}, {"function", cases[k]->function}, {"inputs", cases[k]->inputs}}.dump();
    in += std::to_string(request.size()) + "\n" + request;
  }
  return in;
}

}  // namespace

double server_wall_seconds(const Limits& per_case, std::size_t n) {
  return per_case.wall_seconds + 2 + double(n) * std::min(per_case.wall_seconds, after_timeout_seconds);
}

std::vector<CaseOutcome> run_function_cases(const std::string& harness, const std::vector<const Case*>& cases,
                                            const Limits& per_case) {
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
  const RunResult run = run_sandboxed(
      {staged, "--cases"}, request_frames(cases, tokens, marker_token, per_case, private_tmp), scratch.path, server);
  const ServerReport report = read_channel(run.channel, marker_token);
  std::vector<CaseOutcome> out(cases.size());
  std::string stopped;  // why the function's later cases are not run
  for (std::size_t k = 0; k < cases.size(); ++k) {
    CaseOutcome& o = out[k];
    const auto end = report.ends.find(k);
    if (!stopped.empty()) {
      o.reason = stopped;
      continue;
    }
    if (end == report.ends.end() && k > 0 && report.unclean == k) {
      o.reason = "not run: the earlier case " + cases[k - 1]->id +
                 " left its scratch folder in a state the case server could not undo (it changed the files the "
                 "harness is given, or nested folders too deep to remove), so this case could not start as the "
                 "first did";
      stopped = o.reason;
      continue;
    }
    if (end == report.ends.end()) {  // the server itself ended before this case did
      o.ran = true;
      if (report.finished) {
        o.reason = "could not run: grader overloaded (the case server could not start the case)";
        o.grader_failed = true;
        stopped = o.reason;
        continue;
      }
      o.reason = run.timed_out ? fmt::format("timed out (the function's {} s ran out)", static_cast<int>(server.wall_seconds))
                               : run.describe();
      o.timed_out = run.timed_out || run.cpu_exceeded;
      stopped = "not run: the earlier case " + cases[k]->id + " ended the function's process (" + o.reason + ")";
      continue;
    }
    o.ran = true;
    const RunResult r = case_run(end->second, run);
    o.seconds = r.seconds;
    o.timed_out = r.timed_out || r.cpu_exceeded;
    try {
      o.outputs = case_outputs(r, report.result_lines, tokens[k], &o.reason);
      o.has_outputs = true;
    } catch (const std::runtime_error& e) {
      o.reason = e.what();
    }
    if (o.timed_out)
      stopped = "not run: earlier cases of this function timed out (" + cases[k]->id + ": " + r.describe() + ")";
  }
  return out;
}

}  // namespace dynlab::grader
