#include "dynlab/grader/grade.hpp"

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

}  // namespace

json run_case(const std::string& harness, const Case& c, const Limits& limits, std::string* reason, RunResult* run) {
  const std::string token = random_token();
  const json request = {{"token", token}, {"function", c.function}, {"inputs", c.inputs}};
  // A built submission carries its own copy of the models (build_submission); the trusted
  // solution harness of the build tree reads the shipped ones.
  const fs::path beside = fs::path(harness).parent_path() / "models";
  std::error_code ec;
  const std::string models = fs::is_directory(beside, ec) ? beside.string() : models_dir();
  const ScratchDir scratch("dynlab-case");
  const std::string staged = stage_case(scratch.path, harness, models);
  Limits isolated = limits;
  isolated.isolate = true;
  isolated.own_user = true;
  isolated.environment.push_back("DYNLAB_MODELS_DIR=" + (fs::path(scratch.path) / "models").string());
  const RunResult r = run_sandboxed({staged}, request.dump(), scratch.path, isolated);
  if (run) *run = r;
  const auto fail = [&](const std::string& why) -> json {
    if (reason) *reason = why;
    throw std::runtime_error(why);
  };
  // The harness writes one line on fd 3; only a line with this run's token counts.
  json result;
  std::istringstream lines(r.channel);
  for (std::string line; std::getline(lines, line);) {
    try {
      json j = json::parse(line);
      if (j.value("token", "") == token) result = j;
    } catch (const json::exception&) {
    }
  }
  if (result.is_null()) {
    if (r.timed_out || r.cpu_exceeded || r.signal) return fail(r.describe());
    if (!r.channel.empty()) return fail("the result channel held something the harness did not write");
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
                  "timeout later cases get {} s, a function that timed out twice is not run again, and the "
                  "submission stops after {} s in all",
                  whole(l.cpu_seconds), whole(l.wall_seconds), l.memory_bytes >> 20, l.file_bytes >> 20,
                  l.output_bytes >> 10, whole(std::min(l.wall_seconds, after_timeout_seconds)),
                  whole(options.budget_seconds)),
      "own process group and scratch folder per case (0700, removed after the case)",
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

/// Why a case is not run, or empty: containment of runaways (issue: a looping submission must
/// cost seconds, not minutes) and the submission's time budget.
std::string skip_reason(const std::map<std::string, int>& timeouts, const std::string& function, double elapsed,
                        double budget) {
  const auto it = timeouts.find(function);
  if (it != timeouts.end() && it->second >= 2) return "not run: earlier cases of this function timed out";
  if (elapsed > budget) return "not run: the submission's time budget (" + whole(budget) + " s) is spent";
  return "";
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
  std::map<std::string, int> timeouts;  // per function
  Limits limits = options.limits;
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
      } else if (std::string skip = skip_reason(timeouts, c.function, elapsed(), options.budget_seconds); !skip.empty()) {
        r.reason = skip;
      } else {
        const double case_start = elapsed();
        run_one(g.build.binary, a, c, limits, r, g);
        g.timings.cases += elapsed() - case_start;
        ++g.timings.case_runs;
        if (r.timed_out) {
          ++timeouts[c.function];
          limits.wall_seconds = std::min(limits.wall_seconds, after_timeout_seconds);
          limits.cpu_seconds = std::min(limits.cpu_seconds, after_timeout_seconds);
        }
      }
      g.score += r.score;
      g.max_score += r.max_score;
      g.cases.push_back(std::move(r));
    }
  }
  const double mistakes_start = elapsed();
  add_likely_mistakes(a, sets, options.limits, g, options.fingerprints);  // builds the known wrong variants only if a case failed
  g.timings.mistakes = elapsed() - mistakes_start;
  g.timings.total = elapsed();
  return g;
}

void run_one(const std::string& binary, const Assignment& a, const Case& c, const Limits& limits, CaseResult& r,
             GradeResult& g) {
  // The grader's own trouble (no fork, no free user) is retried, and never scored as the student's.
  for (int attempt = 0;; ++attempt) {
    std::string why;
    RunResult run;
    try {
      r.actual = run_case(binary, c, limits, &why, &run);
      compare_outputs(a.function(c.function), c.expected, r.actual, r);
      if (why == "output truncated") r.details += "(output truncated)\n";
      return;
    } catch (const GraderOverloaded& e) {
      if (attempt < 3) {
        ::usleep(static_cast<useconds_t>(200000 * (attempt + 1)));
        continue;
      }
      r.reason = e.what();
      r.grader_failed = true;
      g.grader_failed = true;
      return;
    } catch (const Interrupted&) {
      throw;
    } catch (const std::runtime_error& e) {
      r.reason = e.what();
      r.timed_out = run.timed_out || run.cpu_exceeded;
      return;
    }
  }
}

}  // namespace dynlab::grader
