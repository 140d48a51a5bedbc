#include "writer.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "dynlab/document/plain_math.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/workbook/expected.hpp"

namespace dynlab::workbook {

namespace {

/// The cases file from the source tree's top ("autograder/cases/..."), or as given.
std::string short_path(const std::string& path) {
  const auto at = path.find("autograder/");
  return at == std::string::npos ? path : path.substr(at);
}

/// The grader's tolerances of an assignment's outputs, as "|a − e| ≤ abs + rel |e|" (each
/// distinct pair once).
std::string tolerances(const grader::Assignment& a) {
  std::vector<std::pair<double, double>> seen;
  std::string out;
  for (const auto& f : a.functions)
    for (const auto& o : f.outputs) {
      const std::pair<double, double> t{o.abs_tol, o.rel_tol};
      if (std::find(seen.begin(), seen.end(), t) != seen.end()) continue;
      seen.push_back(t);
      out += (out.empty() ? "" : ", or ") + std::string("|a − e| ≤ ") + par(t.first) + " + " + par(t.second) +
             " |e|";
    }
  return out;
}

const grader::Assignment* find_assignment(const std::string& name) {
  try {
    return &grader::find_assignment(name);
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace

void Writer::begin_chapter(const std::string& title) {
  write_questions(0);
  ++chapter;
  fig = eq = question = 0;
  equations.clear();
  const std::string dest = "ch" + std::to_string(chapter);
  d.set_header("Chapter " + std::to_string(chapter) + " · " + title);
  d.chapter_heading("Chapter " + std::to_string(chapter), title, dest);
  pages[dest] = d.page();
  outline_parent = d.outline(0, std::to_string(chapter) + ". " + title, dest, true);
}

std::string Writer::next_eq(const std::string& label) {
  const std::string number = std::to_string(chapter) + "." + std::to_string(++eq);
  if (!label.empty()) equations[label] = number;
  return number;
}

void Writer::section(const std::string& title) {
  const std::string dest = "s" + std::to_string(++sections);
  d.section(title, dest);
  if (outline_parent) d.outline(outline_parent, title, dest);
}

void Writer::figure(const std::string& label, const std::string& name, double width_fraction) {
  d.figure(figs.art(name), "<b>" + label + "</b>  " + document::plain_math_markup(figs.caption(name)),
           width_fraction);
}

void Writer::paper_question(const std::string& q, const std::string& answer, int lines) {
  questions.push_back({q, answer, lines});
}

/// Each question stays on one page with its answer space (or answer); the last one also with
/// the `keep_last` points that follow it.
void Writer::write_questions(double keep_last) {
  for (std::size_t i = 0; i < questions.size(); ++i) {
    const Question& q = questions[i];
    const std::string id = std::to_string(chapter) + "." + std::to_string(++question);
    const std::string text = "<b>Q" + id + "</b>  " + q.text;
    double need = d.paragraph_height(text);
    need += instructor() ? d.box_height("Answer Q" + id, {q.answer})
                         : q.lines * Document::answer_line_step + 10;
    if (i + 1 == questions.size()) need += keep_last;
    d.ensure(need);
    d.paragraph(text);
    if (instructor())
      d.box("Answer Q" + id, {q.answer}, answer_fill);
    else
      d.answer_lines(q.lines);
  }
  questions.clear();
}

void Writer::exercises(const std::string& assignment) {
  section("Programming exercises");
  const grader::Assignment* a = find_assignment(assignment);
  if (!a) {
    d.paragraph("<i>(This lesson has no programming assignment.)</i>");
    return;
  }
  d.paragraph("Assignment <b>" + escape_markup(a->name) + "</b> — " + escape_markup(a->title) +
              ". Implement the functions below in <tt>exercises/" + escape_markup(a->name) + "/" +
              escape_markup(a->stem) +
              ".cpp</tt> (the declarations are in the matching <tt>.hpp</tt>), "
              "then run the grader:");
  // The same command as README.md and the student bundle's README (student_bundle_test checks).
  d.code("build/bin/grade --assignment " + a->name);
  std::vector<std::vector<std::string>> rows;
  for (const auto& f : a->functions) {
    std::string outs;
    for (const auto& o : f.outputs)
      outs += (outs.empty() ? "" : "; ") + ("<tt>" + escape_markup(o.name) + "</tt>: ") +
              document::plain_math_markup(o.equation);
    rows.push_back({"<tt>" + escape_markup(f.name) + "</tt>", num(f.points, 0), outs});
  }
  d.table({"Function", "Points", "Outputs and the lecture equation"}, rows, {0.28, 0.1, 0.62});
  if (!instructor()) return;
  expected_outputs(a->name);
  const std::string source =
      answers.student.empty()
          ? "<tt>" + escape_markup(short_path(visible_cases_path(a->name))) +
                "</tt>, written by <tt>make-cases</tt> from the model answers"
          : "student " + escape_markup(answers.student) + "'s own, as <tt>make-cases --student " +
                escape_markup(answers.student) + "</tt> writes them from the model answers";
  d.box("Grading notes",
        {"The expected outputs above are the grader's own references for its first visible case "
         "of each function (" + source + ").",
         "The grader compares every output with " + tolerances(*a) +
             " on its own cases (not only the lecture's examples); points are shared by the cases "
             "in proportion to their weights. Check that the student's code does not "
             "special-case the examples above."},
        answer_fill);
}

/// Per function, the grader's own reference outputs for its first visible case (expected_answers:
/// read from the cases the grader uses, not recomputed).
void Writer::expected_outputs(const std::string& assignment) {
  for (const ExpectedAnswer& e : expected_answers(assignment, answers)) {
    std::vector<std::string> lines;
    lines.push_back("Case <tt>" + escape_markup(e.case_id) + "</tt>" +
                    (e.note.empty() ? "" : " — " + escape_markup(typeset_minus(e.note))) + ".");
    std::string inputs;
    for (const CaseValue& v : e.inputs) {
      const bool shown = v.values.size() <= 9;
      inputs += (inputs.empty() ? "" : "; ") + escape_markup(v.name) + " = " +
                (shown ? escape_markup(v.text)
                       : std::to_string(v.rows) + "×" + std::to_string(v.cols) +
                             " matrix (in the cases file)");
    }
    lines.push_back("<i>Inputs:</i> " + inputs + ".");
    for (const CaseValue& v : e.outputs)
      lines.push_back("<i>Expected</i> " + escape_markup(v.name) + " = " + escape_markup(v.text));
    d.box("Expected outputs of " + e.function + " (the grader's reference)", lines, answer_fill);
  }
}

void Writer::check_yourself(const std::vector<std::string>& items) {
  write_questions(d.box_height("Check yourself", items));
  d.box("Check yourself", items, check_fill);
}

void write_chapter(Writer& w, const Chapter& c) {
  w.begin_chapter(c.title);
  w.d.box("Learning goals", c.goals, goals_fill);
  w.section(c.opening);
  for (const auto& part : c.parts) part(w, w.d, w.n);
  if (!c.assignment.empty()) w.exercises(c.assignment);
  w.section("Paper questions");
  w.check_yourself(c.check);
}

}  // namespace dynlab::workbook
