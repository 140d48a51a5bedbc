// The workbook: both passes (page numbers, then the PDF) over the same chapters.
#include "dynlab/workbook/workbook.hpp"

#include <unistd.h>

#include <system_error>

#include "chapters/chapters.hpp"
#include "dynlab/document/pdf_output.hpp"
#include "dynlab/util/files.hpp"
#include "front_matter.hpp"

namespace dynlab::workbook {

namespace fs = std::filesystem;

Edition parse_edition(const std::string& text) {
  if (text == "student") return Edition::student;
  if (text == "instructor") return Edition::instructor;
  throw std::invalid_argument("unknown edition '" + text + "' (known: student, instructor)");
}

const char* to_string(Edition edition) {
  return edition == Edition::student ? "student" : "instructor";
}

std::vector<Chapter> chapters(const Numbers& n) {
  return {rigid_body_chapter(n),   inertia_tensors_chapter(n),
          newton_euler_chapter(n), equations_of_motion_chapter(n),
          lagrange_chapter(n),     statics_chapter(n),
          toolbox_dynamics_chapter(n),
          trajectory_torques_chapter(n),
          ethics_chapter(n)};
}

namespace {

/// Writes the whole workbook; returns its number of chapters. `class_tables`: the instructor
/// edition's roster tables (none: no such appendix).
int render(Writer& w, const std::vector<ClassAnswerTable>& class_tables) {
  title_page(w);
  const std::vector<Chapter> all = chapters(w.n);
  std::vector<TocEntry> toc;
  for (std::size_t i = 0; i < all.size(); ++i)
    toc.push_back({std::to_string(i + 1) + ". " + all[i].title, "ch" + std::to_string(i + 1)});
  toc.push_back({"Appendix: model parameters and notation", "appendix"});
  const bool with_class = w.instructor() && !class_tables.empty();
  if (with_class) toc.push_back({"Appendix B: class answers", "class-answers"});
  contents_page(w, toc);
  for (const Chapter& c : all) write_chapter(w, c);
  write_appendix(w);
  w.d.flush_floats();
  if (with_class) {
    write_class_answers(w, class_tables, "B");
    w.d.flush_floats();
  }
  return static_cast<int>(all.size());
}

std::string edition_label(Edition e) {
  return e == Edition::student ? "Student edition" : "Instructor edition";
}

/// One pass over the workbook on `surface`; returns its page and chapter counts.
Result lay_out(cairo_surface_t* surface, bool dry, const Options& options, Figures& figures,
               const std::vector<ClassAnswerTable>& class_tables, std::map<std::string, int>& pages) {
  document::PageStyle page;
  page.header_right = "dynlab workbook · Lecture 14 · " + edition_label(options.edition);
  Document d(surface, page, dry);
  Writer w{d, figures, options.edition, numbers(), pages};
  w.answers = options.answers;
  Result r;
  r.chapters = render(w, class_tables);
  r.pages = d.page();
  r.smallest_text_pt = d.smallest_text();
  r.smallest_render_text_pt = d.smallest_raster_text();
  return r;
}

void check_folder(const fs::path& out) {
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw OutputError("output folder '" + folder.string() + "' does not exist");
  if (access(folder.c_str(), W_OK) != 0)
    throw OutputError("output folder '" + folder.string() + "' is not writable");
}

}  // namespace

Result write_workbook(const Options& options, Figures& figures, const fs::path& out) {
  check_folder(out);
  try {  // before the work (the class answers, both passes): a refusal costs nothing
    check_writable_target(out.string());
  } catch (const WriteError& e) {
    throw OutputError(e.what());
  }
  const std::vector<ClassAnswerTable> class_tables =
      options.edition == Edition::instructor && !options.roster.empty()
          ? class_answers(options.roster, options.course_secret)
          : std::vector<ClassAnswerTable>{};
  std::map<std::string, int> pages;
  {  // pass 1: page numbers for the contents
    document::PdfOutput dry = document::PdfOutput::discard();
    lay_out(dry.surface(), true, options, figures, class_tables, pages);
    dry.finish();
  }
  Result result;
  try {
    // The support layer's one atomic write (it checks the target again: never onto a device, FIFO,
    // link or read-only file); Cairo writes the PDF by name into its temporary file.
    write_file_atomically_with(out.string(), [&](const std::string& tmp) {
      const std::string label = edition_label(options.edition);
      document::PdfOutput pdf = [&] {
        try {
          return document::PdfOutput::file(
              tmp, {"Lecture 14 workbook: manipulator dynamics and ethics (" + label + ")",
                    "dynlab", "dynlab workbook", "Manipulator dynamics and ethics in robotics"});
        } catch (const std::runtime_error&) {
          throw OutputError("cannot write '" + out.string() + "'");
        }
      }();
      std::map<std::string, int> pages2 = pages;
      figures.take_layout_problems();  // only what this edition's pages draw
      result = lay_out(pdf.surface(), false, options, figures, class_tables, pages2);
      result.figure_layout_problems = figures.take_layout_problems();
      try {
        pdf.finish();
      } catch (const std::runtime_error& e) {
        throw OutputError(e.what());
      }
    });
  } catch (const WriteError& e) {
    throw OutputError(e.what());
  }
  return result;
}

}  // namespace dynlab::workbook
