// The instructor edition's appendix "Class answers": per varied worked example, a table with one
// row per roster student (class_answers.hpp computes them; this file lays them out). Long rosters
// run over pages: a table's rows never split and its header repeats.
#include "dynlab/workbook/class_answers.hpp"

#include "chapters.hpp"

namespace dynlab::workbook {

namespace {

/// "Chapter 6" of the chapter whose exercise is `assignment` (the contents' numbering).
std::string chapter_of(const Numbers& n, const std::string& assignment) {
  const std::vector<Chapter> all = chapters(n);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].assignment == assignment) return "Chapter " + std::to_string(i + 1) + ", " + all[i].title;
  return assignment;
}

}  // namespace

void write_class_answers(Writer& w, const std::vector<ClassAnswerTable>& tables, const std::string& letter) {
  Document& d = w.d;
  const std::string dest = "class-answers";
  d.set_header("Appendix " + letter + " · Class answers");
  d.chapter_heading("Appendix " + letter, "Class answers", dest);
  w.pages[dest] = d.page();
  w.outline_parent = d.outline(0, "Appendix " + letter + ": class answers", dest);
  const std::size_t students = tables.empty() ? 0 : tables.front().rows.size();
  d.paragraph("The numbers drawn for each student of the roster (" + std::to_string(students) +
              " students, in its order) from the course secret and their ID, and lib's answers for "
              "them: what that student's lessons, workbook and grader cases work with "
              "(<tt>--student ID</tt>). The lecture's own numbers are in the chapters.");
  int number = 0;
  for (const ClassAnswerTable& t : tables) {
    w.section(chapter_of(w.n, t.assignment));
    std::vector<std::string> header{"Folder", "ID"};
    for (const ClassColumn& c : t.columns) header.push_back(c.label);
    std::vector<std::vector<std::string>> rows;
    for (const ClassAnswerRow& r : t.rows) {
      std::vector<std::string> cells = class_answer_cells(t, r);
      for (std::string& c : cells) c = escape_markup(c);
      rows.push_back(std::move(cells));
    }
    d.table(header, rows, t.widths, "Table " + letter + "." + std::to_string(++number) + "  " + t.title);
  }
}

}  // namespace dynlab::workbook
