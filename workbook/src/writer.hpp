// The workbook's writer: one edition laid out on a document, chapter by chapter. A chapter is
// its title, learning goals, body (theory and worked examples, which also queue the chapter's
// paper questions), programming exercise and "check yourself" list; write_chapter() puts these
// in the same order in every chapter.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dynlab/document/document.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/workbook/expected.hpp"
#include "dynlab/workbook/workbook.hpp"
#include "numbers.hpp"

namespace dynlab::workbook {

using document::Document;
using document::FigureArt;
using document::MathItem;
using document::Rgb;

struct Writer;

/// One chapter of the workbook.
struct Chapter {
  std::string title;
  std::vector<std::string> goals;
  std::string opening;  ///< the first section's title ("Theory")
  /// Theory, worked examples, paper questions (queued for the "Check yourself" box), in order.
  std::vector<void (*)(Writer& w, Document& d, const Numbers& n)> parts;
  std::string assignment;          ///< the grader's assignment ("": none)
  std::vector<std::string> check;  ///< the "Check yourself" box
};

struct Writer {
  Document& d;
  Figures& figs;
  Edition edition;
  const Numbers& n;
  std::map<std::string, int>&
      pages;  ///< dest -> page (filled by the dry pass, read by the real one)
  AnswerKey answers{};  ///< whose expected answers the instructor edition prints
  int chapter = 0, fig = 0, eq = 0, question = 0, sections = 0;
  int outline_parent = 0;

  struct Question {
    std::string text, answer;
    int lines;
  };
  std::vector<Question> questions{};  ///< written by check_yourself, the last kept with its box
  std::map<std::string, std::string> equations{};  ///< label -> number, of this chapter

  bool instructor() const { return edition == Edition::instructor; }
  /// Heading, running header, bookmark and contents entry ("ch<number>") of the next chapter.
  void begin_chapter(const std::string& title);
  void section(const std::string& title);
  /// The next equation number of the chapter ("6.2"); a `label` names it for equation().
  std::string next_eq(const std::string& label = "");
  /// The number of the chapter's equation labelled `label` (throws std::out_of_range if none).
  std::string equation(const std::string& label) const { return equations.at(label); }
  std::string next_fig() {
    return "Figure " + std::to_string(chapter) + "." + std::to_string(++fig);
  }
  void figure(const std::string& label, const std::string& name, double width_fraction = 0.8);
  /// A paper question, written with the chapter's "Check yourself" box.
  void paper_question(const std::string& q, const std::string& answer, int lines = 4);
  /// The assignment's functions; the instructor edition adds the grader's own reference outputs
  /// for each function's first visible case, then the grading notes.
  void exercises(const std::string& assignment);
  void check_yourself(const std::vector<std::string>& items);

 private:
  void write_questions(double keep_last);
  void expected_outputs(const std::string& assignment);
};

/// Writes one chapter: heading, goals, body, exercises, paper questions, check yourself.
void write_chapter(Writer& w, const Chapter& c);

/// The shaded boxes' fills.
inline constexpr Rgb goals_fill{0.92, 0.95, 1.0}, answer_fill{0.93, 0.98, 0.92},
    check_fill{1.0, 0.97, 0.88}, scenario_fill{0.96, 0.96, 0.96}, missing_fill{1.0, 0.93, 0.93};

/// Plain text into the blocks' Pango markup: the support layer's one escape.
using dynlab::escape_markup;

}  // namespace dynlab::workbook
