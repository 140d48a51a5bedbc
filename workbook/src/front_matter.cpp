// The workbook's front matter: the title page and the contents page (entries are links).
#include "front_matter.hpp"

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::workbook {

namespace {

void title_band(Writer& w) {
  Document& d = w.d;
  cairo_t* cr = d.cr();
  cairo_set_source_rgb(cr, 0.12, 0.27, 0.50);
  cairo_rectangle(cr, 0, 0, Document::page_w, 250);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 1, 1, 1);
  d.show(d.layout("WPI · Lecture 14", "DejaVu Sans 14", d.width()).get(), d.left(), 110);
  d.show(
      d.layout("<b>Manipulator Dynamics\nand Ethics in Robotics</b>", "DejaVu Sans 28", d.width())
          .get(),
      d.left(), 140);
}

}  // namespace

void title_page(Writer& w) {
  Document& d = w.d;
  d.new_page(true);
  cairo_t* cr = d.cr();
  cairo_save(cr);
  title_band(w);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  // --student: whose numbers these are (the chapters say it per example; the cover says it once).
  const std::string& student = examples::selected_examples().student;
  d.show(d.layout(std::string("The dynlab workbook — <b>") + (w.instructor() ? "Instructor" : "Student") +
                      " edition</b>" + (student.empty() ? "" : " for student " + escape_markup(student)),
                  "DejaVu Sans 16", d.width())
             .get(),
         d.left(), 290);
  d.show(d.layout(
              "Rigid-body acceleration · inertia tensors · the iterative Newton-Euler formulation "
              "· the "
              "equations of motion · the Lagrangian formulation · static forces · ethics in "
              "robotics.\n\n"
              "Every number in this workbook is computed by dynlab's library while the workbook is "
              "built; "
              "the figures come from the same code. Programming exercises are graded with "
              "<tt>build/bin/grade</tt>." +
                  std::string(w.instructor()
                                  ? "\n\nThis edition contains the answers to the paper questions, "
                                    "the expected outputs of the programming exercises and grading "
                                    "notes. Do not hand it out to students."
                                  : "\n\nWrite your answers in the ruled spaces."),
              Document::body_font, d.width())
             .get(),
         d.left(), 340);
  d.show(d.layout("Name: ______________________________   Date: ______________",
                  Document::body_font, d.width())
             .get(),
         d.left(), 720);
  cairo_restore(cr);
}

namespace {

/// One line of the contents: the title, a dotted leader and the page number, all a link.
void contents_entry(Writer& w, const TocEntry& e) {
  Document& d = w.d;
  const auto p = w.pages.find(e.dest);
  const std::string page = p == w.pages.end() ? "" : std::to_string(p->second);
  const std::string font = "DejaVu Sans 11.5";
  d.begin_link(e.dest);
  const document::LayoutPtr t = d.layout(escape_markup(e.title), font, d.width() - 40);
  const document::LayoutPtr n = d.layout(page, font, 0);
  d.show(t.get(), d.left(), d.y());
  d.show(n.get(), d.right() - Document::width_of(n.get()), d.y());
  cairo_save(d.cr());
  cairo_set_source_rgb(d.cr(), 0.6, 0.6, 0.6);
  const double dash[] = {0.8, 3};
  cairo_set_dash(d.cr(), dash, 2, 0);
  cairo_set_line_width(d.cr(), 0.8);
  const document::LayoutPtr tight = d.layout(escape_markup(e.title), font, 0);
  cairo_move_to(d.cr(), d.left() + Document::width_of(tight.get()) + 6, d.y() + 11);
  cairo_line_to(d.cr(), d.right() - Document::width_of(n.get()) - 6, d.y() + 11);
  cairo_stroke(d.cr());
  cairo_restore(d.cr());
  d.end_link();
  d.skip(Document::height_of(t.get()) + 9);
}

}  // namespace

void contents_page(Writer& w, const std::vector<TocEntry>& entries) {
  Document& d = w.d;
  d.set_header("Contents");
  d.new_page();
  d.skip(30);
  const document::LayoutPtr h = d.layout("<b>Contents</b>", "DejaVu Sans 22", d.width());
  d.show(h.get(), d.left(), d.y());
  d.skip(Document::height_of(h.get()) + 20);
  for (const auto& e : entries) contents_entry(w, e);
  d.skip(16);
  d.paragraph("Entries are links; the PDF's bookmarks list every section.", Document::sans_font);
}

}  // namespace dynlab::workbook
