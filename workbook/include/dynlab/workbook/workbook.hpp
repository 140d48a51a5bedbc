// The Lecture 14 workbook: an A4 PDF (title page, contents with links, bookmarks, one chapter per
// lesson, appendix) in a student or an instructor edition (the latter adds the answers: the
// lecture's, or one student's, and with a roster every student's in an appendix "Class answers").
//
// Example:
//   workbook::Options o;  o.edition = workbook::Edition::instructor;
//   workbook::Figures figs;                       // builds the figures once, reused per edition
//   workbook::write_workbook(o, figs, "workbook-instructor.pdf");
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynlab/workbook/class_answers.hpp"
#include "dynlab/workbook/expected.hpp"

namespace dynlab::document {
struct FigureArt;  // dynlab/document/document.hpp: a figure's size and how to draw it into a page
}

namespace dynlab::workbook {

enum class Edition { student, instructor };

/// "student" or "instructor"; throws std::invalid_argument otherwise.
Edition parse_edition(const std::string& text);
const char* to_string(Edition edition);

/// Bad output path (unwritable folder): the CLI gives exit 2.
class OutputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The lecture's figures, each built once on first use (its numbers computed by lib, its 3D views
/// rendered at print resolution) and kept for the lifetime of this object, so both editions share
/// one build of each: 2D figures are drawn as vectors into every page that shows them, 3D renders
/// are embedded as images.
class Figures {
 public:
  /// Pixels of a 3D render per point of its registry size (1024 × 768 at 1), at least: each render
  /// is made with the pixels of its print width (figures::render_print_width_pt) at the
  /// document's min_dpi, 1320 px for 432 pt at 220 dpi.
  static constexpr double print_scale_3d = 1.25;
  Figures();
  ~Figures();
  Figures(const Figures&) = delete;
  Figures& operator=(const Figures&) = delete;
  /// That figure, built if needed; its `draw` is empty if it could not be built.
  const document::FigureArt& art(const std::string& name);
  /// The registry's caption of that figure.
  std::string caption(const std::string& name) const;
  /// How many figures have been built so far (each at most once).
  int built() const;
  /// What plot2d::layout_problems found in the figures drawn since the last call, each as drawn
  /// on its page (its printed size and scale), "name: problem"; then forgets them.
  std::vector<std::string> take_layout_problems();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct Options {
  Edition edition = Edition::student;
  /// Whose expected answers the instructor edition prints: the stored (lecture's) cases, or one
  /// student's own (workbook --student ID; that student's examples are selected first).
  AnswerKey answers;
  /// The instructor edition's appendix "Class answers" (workbook --roster FILE): a row per
  /// student; empty: no such appendix. The student edition never has it.
  std::vector<RosterStudent> roster;
  std::string course_secret;  ///< the key the roster's sets are drawn with
};

/// Statistics of one written workbook.
struct Result {
  int pages = 0;
  int chapters = 0;  ///< numbered chapters (the appendix not counted)
  double smallest_text_pt = 0;  ///< the smallest font size of any text on its pages, figures' too
  double smallest_render_text_pt = 0;  ///< the smallest of the text inside its 3D figures, as printed
  /// The figures' layout problems as printed on its pages (overlapping labels, labels over data,
  /// text off the figure), "name: problem"; empty when every figure is clean.
  std::vector<std::string> figure_layout_problems;
};

/// Lays out and writes the workbook atomically (temporary file beside `out`, then rename).
/// Throws OutputError if the folder of `out` does not exist or is not writable.
Result write_workbook(const Options& options, Figures& figures, const std::filesystem::path& out);

}  // namespace dynlab::workbook
