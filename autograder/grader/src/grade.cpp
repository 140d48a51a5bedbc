#include "dynlab/grader/grade.hpp"

#include "dynlab/grader/fingerprints.hpp"

#include <fmt/format.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// All numbers of a value, row by row.
std::vector<double> numbers(const json& v) {
  std::vector<double> out;
  if (v.is_number()) {
    out.push_back(v.get<double>());
  } else if (v.is_array()) {
    for (const json& e : v) {
      const auto inner = numbers(e);
      out.insert(out.end(), inner.begin(), inner.end());
    }
  } else if (v.is_null()) {
    out.push_back(std::nan(""));  // JSON has no NaN: the harness's NaN arrives as null
  }
  return out;
}

std::string shape(const json& v) {
  if (v.is_array() && !v.empty() && v[0].is_array()) return fmt::format("{}x{}", v.size(), v[0].size());
  if (v.is_array()) return fmt::format("{} values", v.size());
  return "a number";
}

std::string element(const json& v, std::size_t k) {
  if (v.is_array() && !v.empty() && v[0].is_array()) {
    const std::size_t cols = v[0].size();
    return fmt::format("[{}][{}]", k / cols, k % cols);
  }
  if (v.is_array()) return fmt::format("[{}]", k);
  return "";
}

/// One output: empty when within tolerance, else what is wrong.
std::string compare_one(const OutputSpec& spec, const json& expected, const json& actual) {
  if (actual.is_null() && !expected.is_null()) return spec.name + ": missing from the result";
  const auto e = numbers(expected), a = numbers(actual);
  if (e.size() != a.size())
    return fmt::format("{}: expected {}, got {}", spec.name, shape(expected), shape(actual));
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double allowed = spec.abs_tol + spec.rel_tol * std::abs(e[k]);
    if (std::isnan(a[k]))
      return fmt::format("{}{}: expected {:.6g}, got NaN (NaN never passes)", spec.name, element(expected, k), e[k]);
    if (!(std::abs(a[k] - e[k]) <= allowed)) {
      std::string hint;
      if (std::abs(a[k] + e[k]) <= allowed && std::abs(e[k]) > allowed) hint = " (the sign is flipped)";
      return fmt::format("{}{}: expected {:.6g}, got {:.6g}{} — error {:.3g}, allowed {:.3g}", spec.name,
                         element(expected, k), e[k], a[k], hint, std::abs(a[k] - e[k]), allowed);
    }
  }
  return "";
}

const char* const outward_order[] = {"omega", "omega_dot", "v_dot", "v_dot_c", "F", "N"};
const char* symbol_of(const std::string& q) {
  if (q == "omega") return "ω";
  if (q == "omega_dot") return "ω̇";
  if (q == "v_dot") return "v̇";
  if (q == "v_dot_c") return "v̇_C";
  if (q == "F") return "F";
  if (q == "N") return "N";
  if (q == "f") return "f";
  if (q == "n") return "n";
  return "τ";
}

/// Newton-Euler feedback: walk the trace in the algorithm's order and name the first wrong
/// (link, quantity), with the lecture equation for it.
std::string first_wrong_in_trace(const json& expected, const json& actual) {
  const Assignment& ne = find_assignment("newton-euler");
  const auto spec_of = [&](const std::string& q) -> OutputSpec {
    for (const char* fn : {"outward_pass", "inward_pass"})
      for (const OutputSpec& o : ne.function(fn).outputs)
        if (o.name == q) return o;
    return {q, 1e-6, 1e-6, ""};
  };
  if (!actual.contains("trace.omega"))
    return "No trace to compare: outward_pass or inward_pass did not run (not done yet, or an exception).";
  const std::size_t n = expected.at("trace.omega").size();
  const auto check = [&](const std::string& q, std::size_t link) -> std::string {
    const std::string key = "trace." + q;
    if (!actual.contains(key) || actual[key].size() != n)
      return fmt::format("The trace has no {} per link.", q);
    const OutputSpec spec = spec_of(q);
    const std::string wrong = compare_one(spec, expected[key][link], actual[key][link]);
    if (wrong.empty()) return "";
    return fmt::format("The first wrong value is {}{} of link {} ({}): {}.\n    Check: {}", symbol_of(q), "",
                       link + 1, q, wrong.substr(wrong.find(':') + 2), spec.equation);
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
  for (const OutputSpec& spec : function.outputs) {
    ++total;
    const json a = actual.contains(spec.name) ? actual[spec.name] : json();
    const std::string w = compare_one(spec, expected.at(spec.name), a);
    if (!w.empty()) {
      ++wrong;
      details += w + "\n    lecture: " + spec.equation + "\n";
    }
  }
  r.passed = wrong == 0;
  r.score = r.max_score * (total == 0 ? 0 : double(total - wrong) / total);
  r.reason = r.passed ? "correct" : fmt::format("{} of {} outputs wrong", wrong, total);
  if (!r.passed && function.name == "rne" && expected.contains("trace.omega"))
    details += first_wrong_in_trace(expected, actual) + "\n";
  r.details = details;
}

json run_case(const std::string& harness, const Case& c, const Limits& limits, std::string* reason, RunResult* run) {
  const std::string token = random_token();
  const json request = {{"token", token}, {"function", c.function}, {"inputs", c.inputs}};
  const std::string scratch = make_scratch_dir("dynlab-case", limits.drop_privileges);
  // Inside bubblewrap the harness sees its own folder and the robot models, read-only, and its
  // scratch folder; not the cases, the solutions or anything else.
  // A built submission carries its own copy of the models (build_submission); the trusted
  // solution harness of the build tree reads the shipped ones.
  const fs::path beside = fs::path(harness).parent_path() / "models";
  std::error_code ec;
  const std::string models = fs::is_directory(beside, ec) ? beside.string() : models_dir();
  Limits isolated = limits;
  isolated.isolate = true;
  isolated.read_only.push_back(fs::path(harness).parent_path().string());
  isolated.read_only.push_back(models);
  isolated.environment.push_back("DYNLAB_MODELS_DIR=" + models);
  RunResult r;
  try {
    r = run_sandboxed({harness}, request.dump(), scratch, isolated);
  } catch (...) {
    remove_tree(scratch);
    throw;
  }
  remove_tree(scratch);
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

GradeResult grade_submission(const Assignment& a, const std::string& submission_dir, const std::vector<CaseSet>& sets,
                             const GradeOptions& options) {
  GradeResult g;
  g.assignment = a.name;
  g.title = a.title;
  g.submission = submission_dir;
  g.protections = {fmt::format("CPU {:.0f} s, wall {:.0f} s, memory {} MiB, files {} MiB, output {} KiB per case",
                               options.limits.cpu_seconds, options.limits.wall_seconds, options.limits.memory_bytes >> 20,
                               options.limits.file_bytes >> 20, options.limits.output_bytes >> 10),
                   "own process group and scratch folder per case",
                   std::string(::geteuid() == 0 && options.limits.drop_privileges
                                   ? "runs as the unprivileged user nobody, process count limited"
                                   : "runs as the grader's user"),
                   std::string(bubblewrap_usable(options.limits.drop_privileges)
                                   ? "bubblewrap: no network, private /tmp, only the scratch folder writable, cases "
                                     "and solutions invisible"
                                   : "bubblewrap unavailable: the network, /tmp and the file system (as far as file "
                                     "permissions allow) are reachable"),
                   std::string(bubblewrap_usable(false)
                                   ? "compiled and linked inside bubblewrap, seeing only the exercise's headers, lib "
                                     "and the harness; includes from anywhere else refused"
                                   : "compiled without bubblewrap; includes from outside the exercise's headers, lib "
                                     "and the system refused"),
                   "no system(), fork(), exec*(), syscall(), sockets or file deletion (refused at link time)"};
  const std::string work = make_scratch_dir("dynlab-build", false);
  g.build = build_submission(a, submission_dir, work);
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
      } else {
        std::string why;
        try {
          r.actual = run_case(g.build.binary, c, options.limits, &why);
          compare_outputs(a.function(c.function), c.expected, r.actual, r);
          if (why == "output truncated") r.details += "(output truncated)\n";
        } catch (const std::runtime_error& e) {
          r.reason = e.what();
        }
      }
      g.score += r.score;
      g.max_score += r.max_score;
      g.cases.push_back(std::move(r));
    }
  }
  add_likely_mistakes(a, sets, options.limits, g, options.fingerprints);  // builds the known wrong variants only if a case failed
  remove_tree(work);
  return g;
}

}  // namespace dynlab::grader
