#include "dynlab/ethics/export.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "arm_figure.hpp"
#include "checks.hpp"
#include "dynlab/document/document.hpp"
#include "dynlab/document/markup.hpp"
#include "dynlab/document/pdf_output.hpp"
#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/plot2d/figure.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::ethics {


namespace {

std::string stated(const Reflection& r, const std::string& id) {
  const auto v = r.safety.find(id);
  return v == r.safety.end() ? "" : trim(v->second);
}

const CheckResult* check_named(const GradeReport& report, const std::string& name) {
  for (const CheckResult& c : report.checks)
    if (c.name == name) return &c;
  return nullptr;
}

/// "✓", "✗" or "–" (not stated / not checked).
std::string verdict(const GradeReport& report, const SafetyField& field, const std::string& value) {
  const CheckResult* c = check_named(report, "safety " + field.key);
  if (!c || value.empty()) return "–";
  return c->passed.value_or(false) ? "✓" : "✗";
}

std::vector<std::string> paragraphs(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    const bool item = t.rfind("- ", 0) == 0 || t.rfind("* ", 0) == 0 || t.rfind("### ", 0) == 0;
    if (t.empty() || item) {
      if (!trim(current).empty()) out.push_back(trim(current));
      current.clear();
      if (t.empty()) continue;
    }
    current += (current.empty() ? "" : " ") + t;
    if (t.rfind("### ", 0) == 0) {
      out.push_back(current);
      current.clear();
    }
  }
  if (!trim(current).empty()) out.push_back(trim(current));
  return out;
}

std::string principle_list(const Catalogue& c, const Scenario& s) {
  std::string out;
  for (const Reference& p : s.principles)
    out += (out.empty() ? "" : ", ") + c.vocabulary.principle(p.id).title +
           (p.required ? " (required)" : "");
  return out;
}

std::string area_list(const Catalogue& c, const Scenario& s) {
  std::string out;
  for (const Reference& r : s.impacts)
    out += (out.empty() ? "" : ", ") + Vocabulary::find(c.vocabulary.areas, r.id)->title;
  for (const std::string& d : s.dilemmas)
    out += (out.empty() ? "" : "; dilemma: ") + Vocabulary::find(c.vocabulary.dilemmas, d)->title;
  return out;
}

/// The stated force as the figure's label: "300" -> "300 N".
std::string force_label(const std::string& value) {
  const auto f = parse_stated_force(value);
  if (!f || std::isinf(*f) || value.find('N') != std::string::npos) return value;
  return value + " N";
}

}  // namespace

std::vector<unsigned char> arm_figure_png(const Catalogue& catalogue,
                                          const SafetyExercise& exercise,
                                          const std::string& stated_force, double width,
                                          double height) {
  const plot2d::Diagram d = detail::arm_diagram(catalogue, exercise, stated_force);
  return plot2d::render_figure(d, plot2d::Format::png, {width, height});
}

std::string export_markdown(const Catalogue& catalogue, const Scenario& scenario,
                            const Reflection& reflection, const GradeReport& report,
                            const std::string& figure_file) {
  std::string s;
  s += "# " + scenario.title + "\n\n";
  s += fmt::format("*Ethics reflection, scenario `{}`*{}\n\n", scenario.id,
                   reflection.student.empty() ? "" : "  \n*Student: " + reflection.student + "*");
  s += "> " + scenario.situation + "\n\n";
  s += "Impact areas: " + area_list(catalogue, scenario) + ".  \n";
  s += "Principles: " + principle_list(catalogue, scenario) + ".";
  if (const std::string related = related_line(catalogue, scenario); !related.empty())
    s += "  \n" + related;
  s += "\n\n";
  if (scenario.safety) {
    s += "## Safety computation\n\n";
    bool in_list = false;
    for (const std::string& line : split_list(describe_safety(catalogue, *scenario.safety), '\n')) {
      const bool item =
          line.size() > 2 && std::isdigit(static_cast<unsigned char>(line[0])) && line[1] == '.';
      if (item != in_list) s += "\n";
      s += item ? line + "\n" : line + "  \n";  // a hard line break outside the list
      in_list = item;
    }
    s += "\n";
    s += "| quantity | stated | check |\n|---|---|---|\n";
    for (const SafetyField& f : safety_fields()) {
      const std::string v = stated(reflection, f.id);
      s += fmt::format("| {} | {} | {} |\n", f.key, v.empty() ? "—" : v, verdict(report, f, v));
    }
    if (!trim(reflection.safety_notes).empty()) s += "\n" + reflection.safety_notes + "\n";
    if (!figure_file.empty())
      s += fmt::format("\n![The arm at the exercise's pose with the force along u]({})\n",
                       figure_file);
    s += "\n";
  }
  for (std::size_t i = 0; i < scenario.questions.size(); ++i) {
    s += fmt::format("## Q{}: {}\n\n", i + 1, scenario.questions[i]);
    s += reflection.answered(i) ? trim(reflection.answers[i]) + "\n\n" : "*(no answer)*\n\n";
  }
  s += fmt::format("## Automatic checks: {} of {} points\n\n", format_points(report.automatic_points()),
                   format_points(report.automatic_max()));
  s += "| check | points | |\n|---|---|---|\n";
  for (const CheckResult& c : report.checks) {
    if (!c.passed.has_value()) continue;
    std::string message = c.message;
    for (std::size_t p = 0; (p = message.find('|', p)) != std::string::npos; p += 2)
      message.replace(p, 1, "\\|");
    s += fmt::format("| {} {} | {}/{} | {} |\n", *c.passed ? "✓" : "✗", c.name, format_points(c.points),
                     format_points(c.max), message);
  }
  s += fmt::format("\nThe remaining {} points are graded by the instructor with the rubric.\n",
                   format_points(report.manual_max()));
  return s;
}

namespace {

using document::Rgb;
using document::TextStyle;

/// The reflection's type: DejaVu Sans `face` ("", "Bold", "Italic") at `size` points, lines a
/// quarter of the size apart. A colon does not hold a paragraph back here (the safety list numbers
/// its lines beside them).
TextStyle type(double size, const std::string& face = "", Rgb colour = {0.1, 0.1, 0.1}) {
  TextStyle s;
  s.font = "DejaVu Sans " + (face.empty() ? "" : face + " ") + format_number(size, NumberStyle::shortest());
  s.colour = colour;
  s.leading = size * 0.25;
  s.space_after = 0;
  s.keep_lines = 1;
  s.colon_leads_in = false;
  return s;
}

/// The reflection PDF's styles and its document, with the one way it sets a paragraph.
struct ReflectionPdf {
  document::Document& pdf;
  const TextStyle kicker = type(8, "Bold", {0.0, 0.45, 0.70});
  const TextStyle title = type(17, "Bold");
  const TextStyle meta = type(8.5, "", {0.4, 0.4, 0.4});
  const TextStyle body = type(9.8);
  const TextStyle small = type(8.2, "", {0.25, 0.25, 0.25});
  const TextStyle tiny = type(7, "", {0.42, 0.42, 0.42});
  const TextStyle heading = type(12, "Bold", {0.0, 0.30, 0.50});
  const TextStyle question = type(10.2, "Bold", {0.12, 0.12, 0.12});

  /// `markup` in `style` with `after` points below it, at `indent`, `width` wide (0: the rest of
  /// the column); returns the top of its first line.
  double text(const std::string& markup, TextStyle style, double after, double indent = 0,
              double width = 0) {
    style.space_after = after;
    style.indent = indent;
    style.width = width;
    return pdf.paragraph(markup, style);
  }
  double measure(const std::string& markup, TextStyle style, double width = 0) {
    style.width = width;
    return pdf.measure(markup, style);
  }
};

/// Title, scenario line, and the situation in a tinted box with the principles below it.
void write_opening(ReflectionPdf& w, const Catalogue& catalogue, const Scenario& scenario,
                   const Reflection& reflection) {
  document::Document& pdf = w.pdf;
  w.text("ETHICS IN ROBOTICS · REFLECTION", w.kicker, 3);
  w.text(escape_markup(scenario.title), w.title, 4);
  std::string who = "Scenario <tt>" + escape_markup(scenario.id) + "</tt>";
  if (!reflection.student.empty()) who += "  ·  " + escape_markup(reflection.student);
  who += "  ·  Impact areas: " + escape_markup(area_list(catalogue, scenario));
  w.text(who, w.meta, 10);
  const double pad = 8, inner = pdf.width() - 2 * pad;
  std::string notes = "<b>Principles:</b> " + escape_markup(principle_list(catalogue, scenario));
  if (const std::string related = related_line(catalogue, scenario); !related.empty())
    notes += "\n" + escape_markup(related);
  const double h = w.measure(escape_markup(scenario.situation), w.small, inner);
  const double nh = w.measure(notes, w.small, inner);
  const double box = h + 0.6 * pad + nh + 2 * pad;
  pdf.ensure(box);
  const double top = pdf.y();
  cairo_t* cr = pdf.cr();
  cairo_set_source_rgb(cr, 0.94, 0.955, 0.97);
  cairo_rectangle(cr, pdf.left(), top, pdf.width(), box);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.0, 0.45, 0.70);
  cairo_rectangle(cr, pdf.left(), top, 2.2, box);
  cairo_fill(cr);
  pdf.skip(pad);
  w.text(escape_markup(scenario.situation), w.small, pad * 0.6, pad, inner);
  w.text(notes, w.small, 0, pad, inner);
  pdf.skip(std::max(0.0, top + box - pdf.y()) + 12);
}

/// The values the student stated, with the automatic check's verdict, as a striped table.
void write_stated_values(ReflectionPdf& w, const Reflection& reflection, const GradeReport& report) {
  document::Document& pdf = w.pdf;
  const double row = 16;
  const auto n_rows = static_cast<double>(safety_fields().size());
  pdf.ensure(row * (n_rows + 1) + 20);
  const double y0 = pdf.y();
  cairo_t* cr = pdf.cr();
  const TextStyle head = type(8.2, "Bold", w.small.colour);
  pdf.place("stated in the reflection", head, pdf.left() + 5, y0 + 3, 200);
  pdf.place("check", head, pdf.left() + pdf.width() * 0.62, y0 + 3, 100);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, 0.6);
  cairo_move_to(cr, pdf.left(), y0 + row);
  cairo_line_to(cr, pdf.left() + pdf.width(), y0 + row);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < safety_fields().size(); ++i) {
    const SafetyField& f = safety_fields()[i];
    const std::string v = stated(reflection, f.id);
    const double y = y0 + row * static_cast<double>(i + 1);
    if (i % 2 == 1) {
      cairo_set_source_rgb(cr, 0.955, 0.955, 0.955);
      cairo_rectangle(cr, pdf.left(), y, pdf.width(), row);
      cairo_fill(cr);
    }
    const std::string mark = verdict(report, f, v);
    const CheckResult* c = check_named(report, "safety " + f.key);
    const Rgb colour = mark == "✓"   ? Rgb{0.0, 0.55, 0.40}
                       : mark == "✗" ? Rgb{0.80, 0.33, 0.0}
                                     : Rgb{0.5, 0.5, 0.5};
    pdf.place(escape_markup(f.key), w.small, pdf.left() + 5, y + 3, pdf.width() * 0.36);
    pdf.place(escape_markup(v.empty() ? "—" : v), type(8.2, "Bold", w.small.colour),
              pdf.left() + pdf.width() * 0.38, y + 3, pdf.width() * 0.22);
    const std::string why =
        !c || v.empty()
            ? std::string("not stated")
            : (c->passed.value_or(false) ? "agrees with dynlab" : "does not agree with dynlab");
    pdf.place("<b>" + mark + "</b>  " + escape_markup(why), type(8.2, "", colour),
              pdf.left() + pdf.width() * 0.62, y + 3, pdf.width() * 0.38);
  }
  pdf.skip(row * (n_rows + 1) + 6);
}

/// The safety exercise: the task beside the arm figure, the stated values, the student's notes.
void write_safety(ReflectionPdf& w, const Catalogue& catalogue, const SafetyExercise& e,
                  const Reflection& reflection, const GradeReport& report) {
  document::Document& pdf = w.pdf;
  pdf.ensure(330);
  w.text("Safety computation", w.heading, 6);
  // The task on the left, the figure on the right.
  const double fig_w = 225, fig_h = 200, gap = 14;
  const double col = pdf.width() - fig_w - gap;
  const double top = pdf.y();
  const plot2d::Diagram d =
      detail::arm_diagram(catalogue, e, force_label(stated(reflection, "force_along")));
  plot2d::draw_into(pdf.cr(), {pdf.left() + col + gap, top, fig_w, fig_h}, d);
  for (const std::string& line : split_list(describe_safety(catalogue, e), '\n')) {
    if (line.rfind("Thresholds:", 0) == 0) continue;
    const bool item =
        line.size() > 2 && std::isdigit(static_cast<unsigned char>(line[0])) && line[1] == '.';
    const double at = w.text(escape_markup(item ? line.substr(3) : line), w.small, 2.5,
                             item ? 12 : 0, item ? col - 12 : col);
    if (item) pdf.place(escape_markup(line.substr(0, 2)), w.small, pdf.left(), at, 12);
  }
  pdf.skip(std::max(0.0, top + fig_h - pdf.y()) + 8);
  write_stated_values(w, reflection, report);
  for (const std::string& p : paragraphs(reflection.safety_notes))
    w.text(document::markdown_inline(p), w.small, 4);
  pdf.skip(2);
  w.text(escape_markup("The reference numbers are not shown. Thresholds: " +
                       catalogue.thresholds.caveat + " Source: " + catalogue.thresholds.source),
         w.tiny, 14);
}

/// Each question with the student's answer (Markdown paragraphs, ### headings, - items).
void write_answers(ReflectionPdf& w, const Scenario& scenario, const Reflection& reflection) {
  for (std::size_t i = 0; i < scenario.questions.size(); ++i) {
    w.pdf.ensure(60);
    w.text(fmt::format("Q{}  {}", i + 1, escape_markup(scenario.questions[i])), w.question, 5);
    if (!reflection.answered(i)) {
      w.text("(no answer)", type(9.8, "Italic", {0.5, 0.5, 0.5}), 10);
      continue;
    }
    for (const std::string& p : paragraphs(reflection.answers[i])) {
      if (p.rfind("### ", 0) == 0)
        w.text(document::markdown_inline(p.substr(4)), type(9.8, "Bold"), 3);
      else if (p.rfind("- ", 0) == 0 || p.rfind("* ", 0) == 0)
        w.text("•  " + document::markdown_inline(p.substr(2)), w.body, 3, 8);
      else
        w.text(document::markdown_inline(p), w.body, 5);
    }
    w.pdf.skip(6);
  }
}

/// The automatic checks, compactly, and what the instructor grades.
void write_checks(ReflectionPdf& w, const Catalogue& catalogue, const GradeReport& report) {
  w.pdf.ensure(80);
  w.pdf.skip(4);
  w.text(fmt::format("Automatic checks: {} of {} points", format_points(report.automatic_points()),
                     format_points(report.automatic_max())),
         w.heading, 4);
  for (const CheckResult& c : report.checks) {
    if (!c.passed.has_value()) continue;
    const std::string color = *c.passed ? "#009E73" : "#D55E00";
    w.text(fmt::format("<span foreground=\"{}\"><b>{}</b></span>  <b>{}</b>  {}/{}  —  {}", color,
                       *c.passed ? "✓" : "✗", escape_markup(c.name), format_points(c.points),
                       format_points(c.max), escape_markup(c.message)),
           w.small, 2);
  }
  w.pdf.skip(4);
  std::vector<std::string> criteria;
  for (const RubricCriterion& c : catalogue.rubric.criteria) criteria.push_back(lower(c.title));
  w.text(escape_markup(fmt::format(
             "The remaining {} points are graded by the instructor with the rubric: {}.",
             format_points(report.manual_max()), fmt::join(criteria, "; "))),
         w.tiny, 0);
}

}  // namespace

std::string export_pdf(const Catalogue& catalogue, const Scenario& scenario,
                       const Reflection& reflection, const GradeReport& report) {
  document::PdfOutput out =
      document::PdfOutput::memory({scenario.title, "", "dynlab ethics-reflection", ""});
  {
    document::PageStyle page;
    page.margin_left = page.margin_right = page.margin_top = 56;
    page.margin_bottom = 60;
    page.footer = "dynlab · ethics reflection · " + scenario.id;
    document::Document pdf(out.surface(), page);
    pdf.new_page();
    ReflectionPdf w{pdf};
    write_opening(w, catalogue, scenario, reflection);
    if (scenario.safety) write_safety(w, catalogue, *scenario.safety, reflection, report);
    write_answers(w, scenario, reflection);
    write_checks(w, catalogue, report);
  }
  return out.finish();
}

ExportedFiles export_reflection(const Catalogue& catalogue, const Scenario& scenario,
                                const Reflection& reflection, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) throw std::runtime_error("cannot create the folder " + dir);
  ExportedFiles files;
  std::string figure_name = scenario.safety ? scenario.id + "-arm.png" : "";
  files.markdown = (fs::path(dir) / (scenario.id + ".md")).string();
  files.pdf = (fs::path(dir) / (scenario.id + ".pdf")).string();
  if (scenario.safety) files.figure = (fs::path(dir) / figure_name).string();
  // All three are checked before the first is written: a refusal leaves no partial export.
  for (const std::string& path : {files.markdown, files.pdf, files.figure})
    if (!path.empty()) check_writable_target(path);
  const GradeReport report = grade(catalogue, scenario, reflection);
  if (scenario.safety) {
    const auto png =
        arm_figure_png(catalogue, *scenario.safety, force_label(stated(reflection, "force_along")));
    write_file_atomically(files.figure, std::string(png.begin(), png.end()));
  }
  write_file_atomically(files.markdown,
                        export_markdown(catalogue, scenario, reflection, report, figure_name));
  write_file_atomically(files.pdf, export_pdf(catalogue, scenario, reflection, report));
  return files;
}

}  // namespace dynlab::ethics
