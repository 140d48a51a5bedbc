// The class's files after a batch: gradebook.csv (one row per student, one column per test) and
// class-report.html (score distribution, pass rate per test, failures grouped by diagnosis, and
// every student's score with a link to their report).
#include "dynlab/grader/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "dynlab/html/page.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// A chart as an embedded PNG, or a line saying why it could not be drawn.
void add_image(html::Page& page, const plot2d::Figure& figure, plot2d::Size size, const std::string& alt) {
  try {
    page.image(plot2d::render_figure(figure, plot2d::Format::png, size), alt);
  } catch (const std::exception& e) {
    page.paragraph("(" + alt + ": " + e.what() + ")");
  }
}

/// A CSV field as spreadsheets need it: quoted when it holds a comma, quote or line break, and a
/// leading = + - @ (or tab, CR) defused with an apostrophe so that no cell becomes a formula.
std::string csv_field(const std::string& s) {
  std::string text = s;
  if (!text.empty() && std::string("=+-@\t\r").find(text[0]) != std::string::npos) text = "'" + text;
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A score in dynlab's number policy: `decimals` decimals (3 in the class's CSV).
std::string number(double v, int decimals = 3) { return format_number(v, NumberStyle::decimals(decimals)); }

/// The text of `out` after `prefix` up to the first of `stops`, or empty when prefix is absent.
std::string after(const std::string& out, const std::string& prefix, const std::string& stops) {
  const std::size_t at = out.find(prefix);
  if (at == std::string::npos) return "";
  const std::size_t from = at + prefix.size();
  const std::size_t to = out.find_first_of(stops, from);
  return out.substr(from, to == std::string::npos ? std::string::npos : to - from);
}

/// What went wrong in one failed test, as the grader diagnosed it: a likely mistake (its
/// sentence), the first wrong quantity, a crash, a timeout, an exception, or not done yet.
std::string diagnosis(const json& test) {
  const std::string out = test.value("output", "");
  if (const std::string m = after(out, "Likely mistake: Your results match a solution ", ":\n"); !m.empty())
    return "likely mistake: " + m;
  if (out.find("timed out") != std::string::npos || out.find("CPU time") != std::string::npos) return "timeout";
  if (out.find("crashed") != std::string::npos) return "crash";
  if (out.find("not done yet") != std::string::npos) return "not done yet";
  if (out.find("threw an exception") != std::string::npos) return "exception";
  const std::string name = test.value("name", "");
  const std::string in_function = " in " + name.substr(0, name.find(':'));
  if (const std::string w = after(out, "The first wrong value is ", ",("); !w.empty())
    return "first wrong value: " + w + in_function;
  const std::size_t line = out.find('\n');
  if (line != std::string::npos)
    if (const std::string w = out.substr(line + 1, out.find(':', line) - line - 1); !w.empty())
      return "first wrong value: " + w.substr(0, w.find(',')) + in_function;
  return "wrong values";
}

/// A horizontal bar for a share (0..1), drawn by the browser: <meter> with the count beside it.
html::Cell share_cell(int count, int of) {
  return html::Cell::raw(fmt::format("<meter min=\"0\" max=\"{}\" value=\"{}\"></meter> {} / {}", of, count,
                                     count, of));
}

struct ClassTally {
  std::vector<std::string> columns;                      // the tests, in the first result's order
  std::map<std::string, std::pair<int, int>> pass_rate;  // test -> passed, graded
  std::map<std::string, std::set<std::string>> by_diagnosis;  // diagnosis -> students
  std::map<std::string, std::string> score_of;                // student -> "score / max"
  std::vector<double> percents;
  std::string rows;
  int graded = 0;
};

void tally_student(const Student& s, const json& r, ClassTally& t) {
  ++t.graded;
  if (t.columns.empty())
    for (const json& test : r["tests"])
      if (test.contains("status")) t.columns.push_back(test.value("name", ""));
  double max = 0;
  std::map<std::string, double> scores;
  int failed = 0;
  const std::string output = r.value("output", "");
  const bool built = output.find("did not build") == std::string::npos;
  if (!built) t.by_diagnosis["compile error (" + after(output, "did not build (", ")") + ")"].insert(s.name);
  for (const json& test : r["tests"]) {
    if (!test.contains("status")) continue;  // graded by hand: neither passed nor failed yet
    const std::string name = test.value("name", "");
    scores[name] = test.value("score", 0.0);
    max += test.value("max_score", 0.0);
    const bool passed = test.value("status", "") == "passed";
    t.pass_rate[name].first += passed;
    t.pass_rate[name].second += 1;
    if (passed) continue;
    ++failed;
    if (built) t.by_diagnosis[diagnosis(test)].insert(s.name);
  }
  const double score = r.value("score", 0.0);
  t.percents.push_back(max > 0 ? 100 * score / max : 0);
  t.score_of[s.name] = number(score, 2) + " / " + number(max, 2);
  const std::string status = !built ? "did not build" : failed == 0 ? "all passed" : fmt::format("{} failed", failed);
  std::string row = csv_field(s.name) + "," + number(score) + "," + number(max);
  for (const std::string& c : t.columns) row += "," + (scores.count(c) ? number(scores[c]) : std::string());
  t.rows += row + "," + csv_field(status) + "\n";
}

void add_distribution(html::Page& page, const ClassTally& t) {
  plot2d::Histogram hist;
  hist.values = t.percents;
  hist.min = 0;
  hist.max = 100;
  hist.bin_width = 10;
  hist.title = "Scores";
  hist.x.label = "score (% of the maximum)";
  hist.y.label = "students";
  hist.show_counts = true;
  page.heading(2, "Score distribution");
  add_image(page, hist, {460, 240}, "score histogram");
}

void add_pass_rates(html::Page& page, const ClassTally& t) {
  page.heading(2, "Pass rate per test");
  html::Table tests({"test", "students who passed"});
  for (const std::string& c : t.columns) {
    const auto& [passed, graded] = t.pass_rate.at(c);
    tests.row({html::Cell::text(c), share_cell(passed, graded)});
  }
  page.table(tests);
}

void add_diagnoses(html::Page& page, const ClassTally& t) {
  if (t.by_diagnosis.empty()) return;
  std::vector<std::pair<std::string, std::set<std::string>>> common(t.by_diagnosis.begin(), t.by_diagnosis.end());
  std::stable_sort(common.begin(), common.end(),
                   [](const auto& x, const auto& y) { return x.second.size() > y.second.size(); });
  page.heading(2, "What went wrong, by diagnosis");
  // The picture: students per kind of failure (the kind is the diagnosis up to its colon).
  std::map<std::string, std::set<std::string>> by_kind;
  for (const auto& [what, who] : common)
    by_kind[what.substr(0, std::min(what.find(':'), what.find(" (")))].insert(who.begin(), who.end());
  plot2d::BarChart kinds;
  kinds.title = "Students per kind of failure";
  std::vector<double> counts;
  for (const auto& [kind, who] : by_kind) {
    kinds.categories.push_back(escape_markup(kind));
    counts.push_back(static_cast<double>(who.size()));
  }
  kinds.add("students", counts);
  kinds.y.label = "students";
  kinds.value_format = "%.0f";
  add_image(page, kinds, {620, 240}, "students per kind of failure");
  html::Table why({"diagnosis", "students", "who"});
  for (const auto& [what, who] : common) {
    std::string names;
    for (const std::string& n : who)
      names += (names.empty() ? "" : ", ") + ("<a href=\"" + escape_markup(n) + "/report.html\">" + escape_markup(n) + "</a>");
    why.row({html::Cell::text(what), share_cell(static_cast<int>(who.size()), t.graded), html::Cell::raw(names)});
  }
  page.table(why);
}

}  // namespace

void write_class_files(const std::vector<Student>& students, const std::string& out_dir, const std::string& title) {
  ClassTally t;
  for (const Student& s : students) {
    const fs::path dir = fs::path(out_dir) / s.name;
    if (!already_graded(dir.string())) {
      std::error_code ec;
      const std::string status = fs::exists(dir / "error.txt", ec) ? "error" : "not graded";
      t.rows += csv_field(s.name) + ",,," + std::string(t.columns.size(), ',') + status + "\n";
      continue;
    }
    tally_student(s, json::parse(read_file((dir / "results.json").string())), t);
  }
  std::string header = "student,score,max";
  for (const std::string& c : t.columns) header += "," + csv_field(c);
  write_file_atomically((fs::path(out_dir) / "gradebook.csv").string(), header + ",status\n" + t.rows);

  html::Page page(title + " — class report");
  page.heading(1, title + " — class report");
  page.paragraph(fmt::format("{} of {} students graded.", t.graded, students.size()));
  if (!t.percents.empty()) {
    add_distribution(page, t);
    add_pass_rates(page, t);
    add_diagnoses(page, t);
  }
  page.heading(2, "Students");
  html::Table list({"student", "score", "report"});
  for (const Student& s : students)
    list.row({html::Cell::text(s.name), html::Cell::text(t.score_of.count(s.name) ? t.score_of.at(s.name) : "not graded", "n"),
              html::Cell::raw("<a href=\"" + escape_markup(s.name) + "/report.html\">report</a>")});
  page.table(list);
  write_file_atomically((fs::path(out_dir) / "class-report.html").string(), page.str());
}

}  // namespace dynlab::grader
