#include "dynlab/grader/report.hpp"
#include "dynlab/grader/motion_picture.hpp"
#include "dynlab/grader/render_cache.hpp"
#include "dynlab/grader/robot_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "dynlab/html/page.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

using dynlab::escape_markup;

/// "3.50 / 5.00": points out of a maximum, in dynlab's number policy with `decimals` decimals.
std::string points(double score, double max_score, int decimals = 2) {
  const NumberStyle style = NumberStyle::decimals(decimals);
  return format_number(score, style) + " / " + format_number(max_score, style);
}


std::string case_name(const CaseResult& c) { return c.function + ": " + c.id; }

std::string case_output(const CaseResult& c) {
  std::string s = c.passed || c.manual ? (c.manual ? c.reason : "correct") : c.reason;
  if (!c.note.empty()) s = c.note + " — " + s;
  if (!c.details.empty()) s += "\n" + c.details;
  return s;
}

/// Expected vs actual for the first vector-valued output of a failing case.
/// The lecture's symbol of an output (τ for "tau"), as markup; the key itself when none is known.
std::string symbol_markup(const std::string& assignment, const std::string& function, const std::string& key) {
  try {
    for (const OutputSpec& o : find_assignment(assignment).function(function).outputs)
      if (o.name == key && !o.symbol.empty()) return escape_markup(o.symbol);
  } catch (const std::invalid_argument&) {
  }
  return escape_markup(key);
}

std::string comparison_chart(const std::string& assignment, const CaseResult& c) {
  for (const auto& [key, e] : c.expected.items()) {
    if (key.rfind("trace.", 0) == 0 || !e.is_array() || e.empty() || e[0].is_array()) continue;
    if (!c.actual.contains(key) || !c.actual[key].is_array() || c.actual[key].size() != e.size()) continue;
    plot2d::BarChart chart;
    const std::string symbol = symbol_markup(assignment, c.function, key);
    chart.title = fmt::format("{}: expected and yours", symbol);
    std::vector<double> ev, av;
    for (std::size_t i = 0; i < e.size(); ++i) {
      chart.categories.push_back(fmt::format("{}<sub>{}</sub>", symbol, i + 1));
      ev.push_back(e[i].get<double>());
      const json& a = c.actual[key][i];
      av.push_back(a.is_number() && std::isfinite(a.get<double>()) ? a.get<double>() : 0.0);
    }
    chart.add("expected", ev);
    chart.add("yours", av);
    try {
      return html::image(plot2d::render_figure(chart, plot2d::Format::png, {380, 200}), "expected vs yours");
    } catch (const std::exception&) {
      return "";
    }
  }
  return "";
}

thread_local double render_seconds = 0;  // the robot pictures' wall time on this thread (write_reports)

/// `draw()`, its wall time added to render_seconds.
std::string timed_picture(const std::function<std::string()>& draw) {
  const auto start = std::chrono::steady_clock::now();
  std::string pic = draw();
  render_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return pic;
}

/// The case's motion, the first time the report meets it: visible cases only (a hidden case's
/// inputs stay out of the picture, and its renders out of the report's time).
std::string motion_once(const CaseResult& c, std::vector<json>& shown) {
  if (c.set != "visible" || !has_motion(c)) return "";
  const json motion = {c.inputs["robot"], c.inputs["q0"], c.inputs["q1"], c.inputs["t"]};
  if (std::find(shown.begin(), shown.end(), motion) != shown.end()) return "";
  shown.push_back(motion);
  return timed_picture([&] { return motion_picture(c); });
}

std::string summary_chart(const GradeResult& g) {
  std::map<std::string, std::pair<double, double>> per_function;
  std::vector<std::string> order;
  for (const CaseResult& c : g.cases) {
    if (!per_function.count(c.function)) order.push_back(c.function);
    per_function[c.function].first += c.score;
    per_function[c.function].second += c.max_score;
  }
  plot2d::BarChart chart;
  chart.title = "Score " + points(g.score, g.max_score, 1);
  std::vector<double> got, max;
  for (const std::string& f : order) {
    chart.categories.push_back(escape_markup(f));
    got.push_back(per_function[f].first);
    max.push_back(per_function[f].second);
  }
  chart.add("points", got);
  chart.add("possible", max);
  chart.y.label = "points";
  chart.value_format = "%.1f";
  try {
    return html::image(plot2d::render_figure(chart, plot2d::Format::png, {460, 220}), "score per function");
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

std::string markdown_summary(const GradeResult& g) {
  std::string text = terminal_summary(g, false, HiddenCases::withheld);
  text.erase(0, text.find('\n') + 1);  // its first line (title and score) is the heading above
  for (std::size_t at; (at = text.find("(see the report)")) != std::string::npos;)
    text.replace(at, 16, "(see the tests below)");  // Gradescope shows no report.html
  std::string fence = "```";  // longer than any run of backticks in the text (a compiler message's)
  while (text.find(fence) != std::string::npos) fence += '`';
  return "**" + g.title + ": " + points(g.score, g.max_score) + "**\n\n" + fence + "text\n" + text + fence +
         "\n\nEach test below has its expected and actual values; the first wrong one is named with the "
         "lecture's equation.\n";
}

json gradescope_results(const GradeResult& g) {
  json tests = json::array();
  int number = 1;
  for (const CaseResult& c : g.cases) {
    json t = {{"name", case_name(c) + (c.manual ? " (manual grading)" : "")},
              {"number", std::to_string(number++)},
              {"score", c.score},  // unrounded: the per-test values add up to the total exactly
              {"max_score", c.max_score},
              {"output", case_output(c)},
              {"visibility", c.set == "hidden" ? "after_due_date" : "visible"}};
    // A criterion graded by hand has no status: Gradescope shows it as information, 0 of 0 points.
    if (!c.manual) t["status"] = c.passed ? "passed" : "failed";
    if (!c.passed && !c.tags.empty()) t["tags"] = c.tags;  // the diagnosis ids, for Gradescope's statistics
    tests.push_back(std::move(t));
  }
  const json timings = {{"compile", g.build.compile_seconds}, {"checks", g.build.check_seconds},
                        {"link", g.build.link_seconds},       {"build", g.build.seconds},
                        {"cases", g.timings.cases},           {"case_runs", g.timings.case_runs},
                        {"case_servers", g.timings.case_servers},
                        {"mistakes", g.timings.mistakes},     {"grading", g.timings.total}};
  return {{"score", g.score},    {"output", markdown_summary(g)}, {"output_format", "md"},
          {"tests", tests},      {"visibility", "visible"},       {"extra_data", {{"timings", timings}, {"build_from_cache", g.build.from_cache}}}};
}

namespace {

/// The terminal summary as PrairieLearn shows a grading's output: plain text in a box, without
/// the pointer to report.html, which PrairieLearn never shows.
std::string plain_summary(const GradeResult& g) {
  std::string text = terminal_summary(g, false, HiddenCases::withheld);
  for (std::size_t at; (at = text.find("(see the report)")) != std::string::npos;)
    text.replace(at, 16, "(see the tests below)");
  return text;
}

}  // namespace

json prairielearn_results(const GradeResult& g) {
  json tests = json::array();
  for (const CaseResult& c : g.cases) {
    const bool hidden = c.set == "hidden";
    // PrairieLearn shows every test as soon as it is graded: a hidden case keeps its values to itself.
    const std::string output = !hidden ? case_output(c)
                               : c.passed || c.manual ? "a hidden case"
                                                      : "a hidden case: its values are not shown";
    tests.push_back({{"name", case_name(c) + (c.manual ? " (manual grading, not scored here)" : "")},
                     {"points", c.score},
                     {"max_points", c.max_score},
                     // a hidden case's reason can carry its inputs (a student's exception text)
                     {"message", c.passed && !c.manual ? "correct" : hidden ? "failed" : c.reason},
                     {"output", output}});
  }
  const double fraction = g.max_score > 0 ? std::clamp(g.score / g.max_score, 0.0, 1.0) : 0.0;
  json results = {{"gradable", !g.grader_failed},
                  {"score", fraction},
                  {"message", g.title + ": " + points(g.score, g.max_score)},
                  {"output", plain_summary(g)},
                  {"tests", tests}};
  if (g.grader_failed)
    results["message"] = "The grader could not run some cases; this submission was not graded and does not count. "
                         "Please submit again.";
  return results;
}

std::string html_report(const GradeResult& g) {
  html::Page page(g.title + " — dynlab report");
  page.heading_markup(1, escape_markup(g.title) + " <span class=\"meta\">(" + escape_markup(g.assignment) + ")</span>");
  page.paragraph(points(g.score, g.max_score), "score");
  page.markup(summary_chart(g));
  if (!g.build.ok) {
    page.heading(2, "The submission did not build (" + g.build.stage + ")");
    page.preformatted(g.build.message);
  }
  bool pictured = false;
  std::vector<json> motions;  // the motions drawn so far
  for (const CaseResult& c : g.cases) {
    const char* state = c.manual ? "manual" : c.passed ? "passed" : "failed";
    std::string h = "<div class=\"case " + std::string(state) + "\"><b>" + escape_markup(case_name(c)) + "</b> ";
    h += "<span class=\"meta\">" + points(c.score, c.max_score) + " · " + escape_markup(c.set) + "</span>";
    if (!c.note.empty()) h += "<div class=\"meta\">" + escape_markup(c.note) + "</div>";
    h += "<div>" + escape_markup(c.passed && !c.manual ? "correct" : c.reason) + "</div>";
    if (!c.details.empty()) h += "<pre>" + escape_markup(c.details) + "</pre>";
    h += motion_once(c, motions);
    if (!c.passed && !c.actual.is_null()) {
      h += comparison_chart(g.assignment, c);
      if (!pictured) {
        const std::string pic = timed_picture([&] { return robot_picture(c); });
        if (!pic.empty()) {
          h += pic;
          pictured = true;
        }
      }
    }
    page.markup(h + "</div>\n");
  }
  page.heading(2, "How this was graded");
  page.list(g.protections);
  return page.str();
}

namespace {

/// The line of a failed case's details a student should read first: the Newton-Euler diagnosis
/// when there is one, else the first wrong value.
std::string first_detail(const CaseResult& c) {
  if (c.details.empty()) return "";
  const std::size_t diag = c.details.find("The first wrong value");
  const std::size_t from = diag == std::string::npos ? 0 : c.details.rfind('\n', diag) + 1;
  return c.details.substr(from, c.details.find('\n', from) - from);
}

/// Every distinct "Likely mistake: ..." line of the cases, in order.
std::vector<std::string> likely_mistakes(const GradeResult& g) {
  std::vector<std::string> out;
  for (const CaseResult& c : g.cases) {
    std::istringstream lines(c.details);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("Likely mistake:", 0) == 0 && std::find(out.begin(), out.end(), line) == out.end())
        out.push_back(line);
  }
  return out;
}

}  // namespace

std::string terminal_summary(const GradeResult& g, bool color, HiddenCases hidden_cases) {
  const auto paint = [&](const char* code, const std::string& s) {
    return color ? std::string("\033[") + code + "m" + s + "\033[0m" : s;
  };
  std::string out = fmt::format("{} ({}): {}\n", g.title, g.assignment,
                                paint("1", points(g.score, g.max_score)));
  if (!g.build.ok) out += paint("31", "did not build (" + g.build.stage + "):") + "\n" + g.build.message + "\n";
  for (const std::string& m : likely_mistakes(g)) out += "  " + paint("33", m) + "\n";
  // Per function, its first failed cases in full; the rest are counted (every one is in the report).
  constexpr int shown_per_function = 2;
  std::map<std::string, int> shown, hidden;
  int passed = 0, automatic = 0;
  std::vector<std::string> by_hand;
  for (const CaseResult& c : g.cases) {
    if (c.manual) {
      by_hand.push_back(case_name(c));
      continue;
    }
    ++automatic;
    if (c.passed) {
      ++passed;
      continue;
    }
    if (!g.build.ok) continue;
    if (shown[c.function] >= shown_per_function) {
      ++hidden[c.function];
      continue;
    }
    ++shown[c.function];
    if (hidden_cases == HiddenCases::withheld && c.set == "hidden") {
      out += "  " + paint("31", "✗") + " " + c.function + ": a hidden case failed (its values are shown after the due date)\n";
      continue;
    }
    out += "  " + paint("31", "✗") + " " + case_name(c) + ": " + c.reason + "\n";
    if (const std::string d = first_detail(c); !d.empty()) out += "      " + d + "\n";
  }
  for (const auto& [function, count] : hidden)
    out += fmt::format("  {} {}: {} more failed case{} (see the report)\n", paint("31", "✗"), function, count,
                       count == 1 ? "" : "s");
  for (const std::string& name : by_hand) out += "  ◦ " + name + ": manual grading, by the instructor\n";
  out += fmt::format("  {} of {} {} passed\n", passed, automatic, by_hand.empty() ? "cases" : "automatic checks");
  return out;
}

ReportTimings write_reports(const GradeResult& g, const std::string& out_dir, ResultsFormat format) {
  const auto start = std::chrono::steady_clock::now();
  render_seconds = 0;
  const RenderCounts before = render_counts();
  fs::create_directories(out_dir);
  const std::string html = html_report(g);
  ReportTimings t;
  t.render_seconds = render_seconds;
  t.renders = render_counts().renders - before.renders;
  t.reused = render_counts().reused - before.reused;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json results = format == ResultsFormat::prairielearn ? prairielearn_results(g) : gradescope_results(g);
  if (format == ResultsFormat::gradescope) {
    results["extra_data"]["timings"]["report"] = t.seconds;
    results["extra_data"]["timings"]["render"] = t.render_seconds;
    results["extra_data"]["renders"] = {{"made", t.renders}, {"reused", t.reused}};
  }
  write_file_atomically((fs::path(out_dir) / "results.json").string(), results.dump(2) + "\n");
  write_file_atomically((fs::path(out_dir) / "report.html").string(), html);
  return t;
}

}  // namespace dynlab::grader
