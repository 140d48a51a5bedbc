// What the grader writes: results.json in Gradescope's format, a self-contained report.html with
// its diagrams embedded, and a short terminal summary.
#pragma once

#include <string>

#include "dynlab/grader/grade.hpp"

namespace dynlab::grader {

/// Gradescope's results.json: top-level score, output, tests[] with name, number, score,
/// max_score, status, output, visibility (visible cases "visible", hidden ones "after_due_date").
json gradescope_results(const GradeResult& result);

/// PrairieLearn's external-grader results.json: gradable, score in [0, 1], message, output (the
/// terminal summary) and tests[] with name, points, max_points, message, output. A hidden case
/// shows its reason but not its values (PrairieLearn has no "after the due date").
json prairielearn_results(const GradeResult& result);

/// results.json's top-level output (output_format "md"): the score and the terminal summary,
/// so a student on Gradescope reads the feedback a local grading prints.
std::string markdown_summary(const GradeResult& result);

/// The HTML report: summary chart, the build's messages, each case with its feedback; failing
/// cases with an expected-vs-actual chart and, where a robot is involved, the robot at that pose.
std::string html_report(const GradeResult& result);

/// Whose eyes a summary is for. The instructor's terminal may show every case; a summary a student
/// reads at once (Gradescope's and PrairieLearn's top-level output) names a failed hidden case
/// without its reason or values, which Gradescope shows only after the due date.
enum class HiddenCases { shown, withheld };

/// A few lines for the terminal: score, build problems, each failing case in one line.
std::string terminal_summary(const GradeResult& result, bool color, HiddenCases hidden_cases = HiddenCases::shown);

/// Where write_reports' wall time went (issue 20), seconds: all of it, and the pictures' share
/// (the 3D render of a failed case's pose, the motion's animation); and how many pictures this
/// report rendered rather than found already made (render_cache.hpp).
struct ReportTimings {
  double seconds = 0, render_seconds = 0;
  long renders = 0, reused = 0;
};

/// Which course system reads results.json.
enum class ResultsFormat { gradescope, prairielearn };

/// Writes results.json and report.html into out_dir (created), atomically. In Gradescope's format
/// results.json carries the grading's stage times and these in extra_data.timings (Gradescope
/// keeps extra_data; PrairieLearn's format has no such field).
ReportTimings write_reports(const GradeResult& result, const std::string& out_dir,
                            ResultsFormat format = ResultsFormat::gradescope);

}  // namespace dynlab::grader
