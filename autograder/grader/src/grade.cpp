#include "dynlab/grader/grade.hpp"

#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/confinement.hpp"
#include "dynlab/grader/fingerprints.hpp"

#include <fmt/format.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <filesystem>
#include <sstream>

#include "dynlab/model/robot_file.hpp"
#include "dynlab/grader/submission_files.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

const char* const sign_remark = " (every value has the opposite sign)";

namespace {

/// All numbers of a value, row by row. The harness writes a non-finite output as the text "NaN",
/// "inf" or "-inf" (JSON has no such numbers); an older null reads as NaN.
std::vector<double> numbers(const json& v) {
  std::vector<double> out;
  if (v.is_number()) {
    out.push_back(v.get<double>());
  } else if (v.is_array()) {
    for (const json& e : v) {
      const auto inner = numbers(e);
      out.insert(out.end(), inner.begin(), inner.end());
    }
  } else if (v.is_string()) {
    const std::string t = v.get<std::string>();
    const double inf = std::numeric_limits<double>::infinity();
    out.push_back(t == "inf" ? inf : t == "-inf" ? -inf : std::nan(""));
  } else if (v.is_null()) {
    out.push_back(std::nan(""));
  }
  return out;
}

std::string shape(const json& v) {
  if (v.is_array() && !v.empty() && v[0].is_array()) return fmt::format("{}x{}", v.size(), v[0].size());
  if (v.is_array()) return fmt::format("{} values", v.size());
  return "a number";
}

std::string axis(std::size_t k) { return k < 3 ? std::string(1, char('x' + k)) : std::to_string(k + 1); }

std::string subscript(std::size_t i) {
  static const char* const digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (const char d : std::to_string(i)) out += digits[d - '0'];
  return out;
}

/// The lecture's 1-based name of element k of an output: "v̇ of link 2, z", "τ₂", "M(1,2)".
/// `link` names the link of a per-link output given for one link only (the trace, link by link).
std::string element_name(const OutputSpec& spec, const json& v, std::size_t k, std::size_t link) {
  const bool rows = v.is_array() && !v.empty() && v[0].is_array();
  const std::size_t cols = rows ? v[0].size() : 1;
  const std::size_t r = k / cols, c = k % cols;
  const bool one_word = spec.symbol.find(' ') == std::string::npos;
  switch (spec.layout) {
    case Layout::per_link:
      return rows ? fmt::format("{} of link {}, {}", spec.symbol, r + 1, axis(c))
                  : fmt::format("{} of link {}, {}", spec.symbol, link, axis(k));
    case Layout::per_joint: return (one_word ? spec.symbol : "(" + spec.symbol + ")") + subscript(k + 1);
    case Layout::components: return spec.symbol + " " + axis(k);
    case Layout::scalar: return spec.symbol;
    case Layout::matrix: break;
  }
  return rows ? fmt::format("{}({},{})", spec.symbol, r + 1, c + 1) : fmt::format("{}({})", spec.symbol, k + 1);
}

/// Whether the whole output is the expected one negated (and not all zero): a sign slip.
bool every_sign_flipped(const std::vector<double>& e, const std::vector<double>& a, const OutputSpec& spec) {
  bool some_nonzero = false;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double allowed = spec.abs_tol + spec.rel_tol * std::abs(e[k]);
    if (!within_tolerance(spec, e[k], -a[k])) return false;
    some_nonzero = some_nonzero || std::abs(e[k]) > allowed;
  }
  return some_nonzero;
}

/// One output: empty when within tolerance, else the first wrong element, by its lecture name.
std::string compare_one(const OutputSpec& spec, const json& expected, const json& actual, std::size_t link = 0) {
  const std::string what = spec.symbol.empty() ? spec.name : spec.symbol + " (" + spec.name + ")";
  if (actual.is_null() && !expected.is_null()) return what + ": missing from the result";
  const auto e = numbers(expected), a = numbers(actual);
  if (e.size() != a.size()) return fmt::format("{}: expected {}, got {}", what, shape(expected), shape(actual));
  double scale = 0;
  for (const double x : e) scale = std::max(scale, std::abs(x));
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double allowed = spec.abs_tol + spec.rel_tol * std::abs(e[k]);
    // Rounding noise far below the output's scale and its tolerance reads as 0, not as 3.55e-15.
    const NumberStyle value =
        NumberStyle::significant(6).clipped_relative_to(spec.abs_tol + spec.rel_tol * scale, 1e-2);
    const NumberStyle bound = NumberStyle::significant(3);
    const std::string name = element_name(spec, expected, k, link) + " (" + spec.name + ")";
    if (std::isnan(a[k]))
      return fmt::format("{}: expected {}, got NaN (NaN never passes)", name, format_number(e[k], value));
    if (std::isinf(a[k]))
      return fmt::format("{}: expected {}, got {} (an infinite value never passes)", name,
                         format_number(e[k], value), a[k] > 0 ? "inf" : "-inf");
    if (!within_tolerance(spec, e[k], a[k]))
      return fmt::format("{}: expected {}, got {}{} — error {}, allowed {}", name, format_number(e[k], value),
                         format_number(a[k], value), every_sign_flipped(e, a, spec) ? sign_remark : "",
                         format_number(std::abs(a[k] - e[k]), bound), format_number(allowed, bound));
  }
  return "";
}

const char* const outward_order[] = {"omega", "omega_dot", "v_dot", "v_dot_c", "F", "N"};

/// Newton-Euler feedback: walk the trace in the algorithm's order and name the first wrong
/// (link, quantity), with the lecture equation for it.
/// *tag gets the diagnosis id of the first wrong value ("first-wrong:trace.v_dot:link-2").
std::string first_wrong_in_trace(const json& expected, const json& actual, std::string* tag) {
  const auto spec_of = [](const std::string& q) -> OutputSpec {
    const OutputSpec* o = trace_output(q);
    return o ? *o : OutputSpec{q, 1e-6, 1e-6, "", q, Layout::per_link, "", false};
  };
  if (!actual.contains("trace.omega"))
    return "No trace to compare: outward_pass or inward_pass did not run (not done yet, or an exception).";
  const std::size_t n = expected.at("trace.omega").size();
  const auto check = [&](const std::string& q, std::size_t link) -> std::string {
    const std::string key = "trace." + q;
    if (!actual.contains(key) || actual[key].size() != n)
      return fmt::format("The trace has no {} per link.", q);
    const OutputSpec spec = spec_of(q);
    const std::string wrong = compare_one(spec, expected[key][link], actual[key][link], link + 1);
    if (wrong.empty()) return "";
    *tag = fmt::format("first-wrong:{}:link-{}", key, link + 1);
    return fmt::format("The first wrong value is {}.\n    Check: {}", wrong, spec.equation);
  };
  for (std::size_t link = 0; link < n; ++link)
    for (const char* q : outward_order)
      if (auto w = check(q, link); !w.empty()) return "Outward iterations: " + w;
  for (std::size_t k = n; k-- > 0;)
    for (const char* q : {"f", "n"})
      if (auto w = check(q, k); !w.empty()) return "Inward iterations: " + w;
  return "Every intermediate is right: check how rne combines the passes and returns τ.";
}

}  // namespace

void compare_outputs(const FunctionSpec& function, const json& expected, const json& actual, CaseResult& r) {
  int wrong = 0, total = 0;
  std::string details;
  r.tags.clear();
  for (const OutputSpec& spec : function.outputs) {
    ++total;
    const json a = actual.contains(spec.name) ? actual[spec.name] : json();
    const std::string w = compare_one(spec, expected.at(spec.name), a);
    if (!w.empty()) {
      if (wrong++ == 0) r.tags = {"first-wrong:" + spec.name};
      details += w + "\n    lecture: " + spec.equation + "\n";
    }
  }
  r.passed = wrong == 0;
  r.score = r.max_score * (total == 0 ? 0 : double(total - wrong) / total);
  r.reason = r.passed ? "correct" : fmt::format("{} of {} outputs wrong", wrong, total);
  if (!r.passed && function.name == "rne" && expected.contains("trace.omega")) {
    std::string tag;
    details += first_wrong_in_trace(expected, actual, &tag) + "\n";
    if (!tag.empty()) r.tags.push_back(tag);
  }
  r.details = details;
}

namespace {

/// A hard link to the file in dir (a copy where linking fails: another file system).
void stage(const fs::path& file, const fs::path& dir, unsigned mode) {
  const fs::path dest = dir / file.filename();
  if (::link(file.c_str(), dest.c_str()) == 0) return;
  write_new_file(dir.string(), file.filename().string(), read_file(file.string()), mode);
}

}  // namespace

/// The case's scratch folder holds all the harness may see: its own link to the harness and to
/// each robot model. Inside bubblewrap nothing else of the file system but the system's folders
/// exists; in the plain sandbox Landlock keeps it to the same.
std::string stage_case(const std::string& scratch, const std::string& harness, const std::string& models) {
  stage(harness, scratch, 0755);
  const fs::path dest = fs::path(scratch) / "models";
  fs::create_directory(dest);
  ::chmod(dest.c_str(), 0755);
  for (const auto& entry : fs::directory_iterator(models))
    if (entry.path().extension() == ".xml" && entry.symlink_status().type() == fs::file_type::regular)
      stage(entry.path(), dest, 0644);
  return (fs::path(scratch) / fs::path(harness).filename()).string();
}

std::string models_for(const std::string& harness) {
  // A built submission carries its own copy of the models (build_submission); the trusted
  // solution harness of the build tree reads the shipped ones.
  const fs::path beside = fs::path(harness).parent_path() / "models";
  std::error_code ec;
  return fs::is_directory(beside, ec) ? beside.string() : models_dir();
}

json case_outputs(const RunResult& r, const std::string& channel, const std::string& token, std::string* reason) {
  const auto fail = [&](const std::string& why) -> json {
    if (reason) *reason = why;
    throw std::runtime_error(why);
  };
  // The harness writes one line on fd 3; only a line with this run's token counts.
  json result;
  std::istringstream lines(channel);
  for (std::string line; std::getline(lines, line);) {
    try {
      json j = json::parse(line);
      if (j.value("token", "") == token) result = j;
    } catch (const json::exception&) {
    }
  }
  if (result.is_null()) {
    if (r.timed_out || r.cpu_exceeded || r.signal) return fail(r.describe());
    if (!channel.empty()) return fail("the result channel held something the harness did not write");
    return fail(r.exit_code == 0 ? "ended without a result (exit() called, or the harness was bypassed)"
                                 : r.describe());
  }
  const std::string status = result.value("status", "");
  if (status == "not_done") return fail(result.value("message", "not done yet"));
  if (status == "exception") return fail("threw an exception: " + result.value("message", ""));
  if (status != "ok") return fail("harness error: " + result.value("message", ""));
  if (r.output_truncated) {
    if (reason) *reason = "output truncated";
  }
  return flatten(result["outputs"]);
}

json run_case(const std::string& harness, const Case& c, const Limits& limits, std::string* reason, RunResult* run) {
  const std::string token = random_token();
  const json request = {{"token", token}, {"function", c.function}, {"inputs", c.inputs}};
  const ScratchDir scratch("dynlab-case");
  const std::string staged = stage_case(scratch.path, harness, models_for(harness));
  Limits isolated = limits;
  isolated.isolate = true;
  isolated.own_user = true;
  isolated.environment.push_back("DYNLAB_MODELS_DIR=" + (fs::path(scratch.path) / "models").string());
  const RunResult r = run_sandboxed({staged}, request.dump(), scratch.path, isolated);
  if (run) *run = r;
  return case_outputs(r, r.channel, token, reason);
}

double case_points(const Assignment& a, const std::vector<CaseSet>& sets, const Case& c) {
  double total_weight = 0;
  for (const CaseSet& s : sets)
    for (const Case& k : s.cases)
      if (k.function == c.function) total_weight += k.weight;
  return total_weight > 0 ? a.function(c.function).points * c.weight / total_weight : 0;
}

namespace {

/// Seconds as a whole number, in dynlab's number policy.
std::string whole(double seconds) { return format_number(seconds, NumberStyle::decimals(0)); }

/// Which protections are in force for this grading, one line each (shown in the report).
std::vector<std::string> protections(const GradeOptions& options, bool sealed) {
  const Limits& l = options.limits;
  const bool bwrap = bubblewrap_usable(l.drop_privileges);
  std::vector<std::string> out = {
      fmt::format("CPU {} s, wall {} s, memory {} MiB, files {} MiB, output {} KiB per case; after a "
                  "timeout later functions get {} s, a function's cases stop at its first timeout, and the "
                  "submission stops after {} s in all",
                  whole(l.cpu_seconds), whole(l.wall_seconds), l.memory_bytes >> 20, l.file_bytes >> 20,
                  l.output_bytes >> 10, whole(std::min(l.wall_seconds, after_timeout_seconds)),
                  whole(options.budget_seconds)),
      "one sandboxed process, process group and scratch folder for all cases (0700, removed after it; a new "
      "one for the functions after one that stopped it); each case a fresh fork of the harness as loaded, "
      "before any of the submission's code ran, from the same scratch folder (what an earlier case wrote or "
      "left running is gone)",
      l.drop_privileges ? describe_case_users() : "runs as the grader's user",
      bwrap ? "bubblewrap: no network, private /tmp, only the scratch folder writable, cases and solutions invisible"
      : landlock_abi() > 0
          ? fmt::format("bubblewrap unavailable; Landlock (ABI {}): only the system's folders and the scratch folder "
                        "reachable, no TCP, no signals outside",
                        landlock_abi())
          : std::string(sealed ? "bubblewrap and Landlock unavailable: file permissions alone keep the cases and "
                                 "solutions away (they are closed to other users here)"
                               : "bubblewrap and Landlock unavailable, and the cases or solutions are readable by "
                                 "other users: no case was run"),
      bubblewrap_usable(false) ? "compiled and linked inside bubblewrap, seeing only the exercise's headers, lib and "
                                 "the harness; includes from anywhere else refused"
                               : "compiled without bubblewrap; includes from outside the exercise's headers, lib and "
                                 "the system refused",
      "no system(), fork(), exec*(), syscall(), sockets or file deletion (refused at link time), no code before "
      "main (.preinit_array, ifunc)",
      "seccomp in the harness: running programs, new processes, sockets, ptrace, mounts and namespaces end the case"};
  return out;
}

/// Without bubblewrap and Landlock only file permissions keep a case from the hidden cases, the
/// model answers and the known wrong variants: grade only when other users cannot read them.
bool secrets_closed(const Assignment& a, const Limits& limits) {
  if (!limits.drop_privileges || bubblewrap_usable(true) || landlock_abi() > 0) return true;
  std::vector<std::string> secrets;
  const Toolchain& t = toolchain();
  std::error_code ec;
  for (const std::string& p : {t.cases_dir + "/" + a.name + "/hidden.xml", t.solutions_dir + "/" + a.name,
                               fingerprints_dir() + "/" + a.name})
    if (!p.empty() && p[0] == '/' && fs::exists(p, ec)) secrets.push_back(p);
  if (secrets.empty()) return true;
  if (::geteuid() != 0) return false;  // the cases would run as the grader's user, who reads them
  for (const std::string& p : secrets)
    if (reachable_by_nobody({p})) return false;
  return true;
}

/// What one case server settled of a grading's cases (run_functions).
struct Settled {
  std::size_t cases = 0;      ///< how many, from the first: whole functions
  bool timed_out = false;     ///< one of them ran out of time (the server stopped there)
  bool budget_spent = false;  ///< the server did not start the next function: the budget was spent
};

/// Serves cases (indices into g.cases at `at`; grouped by function) in one case server,
/// retrying the grader's own trouble, and fills the results of those it settled.
Settled run_functions(const std::string& binary, const Assignment& a, const std::vector<const Case*>& cases,
                      const std::vector<std::size_t>& at, const Limits& limits, double budget_seconds, GradeResult& g) {
  ServedCases served;
  for (int attempt = 0;; ++attempt) {
    try {
      served = serve_functions(binary, cases, limits, budget_seconds);
      break;
    } catch (const GraderOverloaded& e) {
      if (attempt < 3) {
        ::usleep(static_cast<useconds_t>(200000 * (attempt + 1)));
        continue;
      }
      Settled failed;  // the first function's cases; the next function tries a server again
      while (failed.cases < cases.size() && cases[failed.cases]->function == cases[0]->function) {
        CaseResult& r = g.cases[at[failed.cases++]];
        r.reason = e.what();
        r.grader_failed = true;
      }
      g.grader_failed = true;
      return failed;
    }
  }
  ++g.timings.case_servers;
  Settled settled{served.outcomes.size(), false, served.budget_spent};
  for (std::size_t k = 0; k < served.outcomes.size(); ++k) {
    CaseResult& r = g.cases[at[k]];
    const CaseOutcome& o = served.outcomes[k];
    g.timings.case_runs += o.ran ? 1 : 0;
    r.timed_out = o.timed_out;
    settled.timed_out = settled.timed_out || o.timed_out;
    r.grader_failed = o.grader_failed;
    g.grader_failed = g.grader_failed || o.grader_failed;
    if (!o.has_outputs) {
      r.reason = o.reason;
      continue;
    }
    r.actual = o.outputs;
    compare_outputs(a.function(cases[k]->function), cases[k]->expected, r.actual, r);
    if (o.reason == "output truncated") r.details += "(output truncated)\n";
  }
  return settled;
}

/// v from index `from` on.
template <typename T>
std::vector<T> tail(const std::vector<T>& v, std::size_t from) {
  return std::vector<T>(v.begin() + static_cast<std::ptrdiff_t>(from), v.end());
}

/// The functions of the case sets in the order their first case comes.
std::vector<std::string> functions_in_order(const std::vector<CaseSet>& sets) {
  std::vector<std::string> out;
  for (const CaseSet& s : sets)
    for (const Case& c : s.cases)
      if (std::find(out.begin(), out.end(), c.function) == out.end()) out.push_back(c.function);
  return out;
}

}  // namespace

GradeResult grade_submission(const Assignment& a, const std::string& submission_dir, const std::vector<CaseSet>& sets,
                             const GradeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  GradeResult g;
  g.assignment = a.name;
  g.title = a.title;
  g.submission = submission_dir;
  const bool sealed = secrets_closed(a, options.limits);
  g.protections = protections(options, sealed);
  const ScratchDir work("dynlab-build");
  g.build = options.prebuilt ? *options.prebuilt : build_submission(a, submission_dir, work.path);
  std::vector<const Case*> flat;
  for (const CaseSet& s : sets) {
    for (const Case& c : s.cases) {
      CaseResult r;
      r.id = c.id;
      r.function = c.function;
      r.set = s.set;
      r.note = c.note;
      r.inputs = c.inputs;
      r.expected = c.expected;
      r.max_score = case_points(a, sets, c);
      if (!g.build.ok) {
        r.reason = "the submission did not build";
      } else if (!sealed) {
        r.reason = "not run: this machine's sandbox cannot keep the hidden cases and model answers from a "
                   "submission (no bubblewrap, no Landlock, and other users can read them)";
        r.grader_failed = g.grader_failed = true;  // the machine's shortcoming, not the student's
      }
      g.cases.push_back(std::move(r));
      flat.push_back(&c);
    }
  }
  // One case server for all functions. A function that runs out of time ends it, and the later
  // functions get after_timeout_seconds per case in a new one (a looping submission must cost
  // seconds, not minutes); the budget is checked at each function's start.
  std::vector<const Case*> cases;  // grouped by function
  std::vector<std::size_t> at;     // their results in g.cases
  for (const std::string& function : functions_in_order(sets))
    for (std::size_t i = 0; i < flat.size(); ++i)
      if (flat[i]->function == function) cases.push_back(flat[i]), at.push_back(i);
  Limits limits = options.limits;
  for (std::size_t done = 0; done < cases.size() && g.build.ok && sealed;) {
    const double cases_start = elapsed(), left = options.budget_seconds - cases_start;
    const Settled s = left > 0 ? run_functions(g.build.binary, a, tail(cases, done), tail(at, done), limits, left, g)
                               : Settled{0, false, true};
    done += s.cases;
    g.timings.cases += elapsed() - cases_start;
    if (s.timed_out) {
      limits.wall_seconds = std::min(limits.wall_seconds, after_timeout_seconds);
      limits.cpu_seconds = std::min(limits.cpu_seconds, after_timeout_seconds);
    }
    if (!s.budget_spent) continue;
    for (; done < cases.size(); ++done)
      g.cases[at[done]].reason = "not run: the submission's time budget (" + whole(options.budget_seconds) + " s) is spent";
  }
  for (const CaseResult& r : g.cases) {
    g.score += r.score;
    g.max_score += r.max_score;
  }
  const double mistakes_start = elapsed();
  add_likely_mistakes(a, sets, options.limits, g, options.fingerprints);  // builds the known wrong variants only if a case failed
  g.timings.mistakes = elapsed() - mistakes_start;
  g.timings.total = elapsed();
  return g;
}

}  // namespace dynlab::grader
