// workbook: writes the Lecture 14 workbook as an A4 PDF (student or instructor edition, or both).
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dynlab/cli/cli.hpp"
#include "dynlab/cli/student.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/grader/roster.hpp"
#include "dynlab/util/number_format.hpp"
#include "dynlab/workbook/workbook.hpp"

int main(int argc, char** argv) {
  using namespace dynlab;
  // --student ID: the student's own worked examples, selected before any number is computed.
  if (const int code = cli::select_student(argc, argv, "workbook"); code >= 0) return code;
  CLI::App app{"Writes the Lecture 14 workbook (A4 PDF): chapters, worked examples computed by lib, "
               "figures, exercises; the instructor edition adds the answers."};
  std::string out, edition = "student", both, roster;
  bool quiet = false, json = false;
  app.add_option("--out", out, "the PDF to write");
  app.add_option("--edition", edition, "student or instructor")->capture_default_str();
  app.add_option("--both", both, "write workbook-student.pdf and workbook-instructor.pdf into DIR");
  app.add_flag("--quiet", quiet, "no summary line");
  app.add_flag("--json", json,
               "the summary as one JSON object: {\"workbooks\": [{path, edition, pages, chapters, smallest_text_pt, "
               "smallest_render_text_pt, figure_layout_problems, seconds}]}; the sizes are the smallest text as "
               "printed (pt), figures included, and inside the 3D figures; the problems are the figures' "
               "overlapping or covering labels as printed");
  app.add_option("--roster", roster,
                 "a class roster CSV (folder,student_id; as grade --batch --roster): the instructor edition "
                 "adds an appendix of every student's own numbers and lib's answers for them");
  cli::add_student_options(app);
  if (const int rc = cli::parse(app, argc, argv); rc >= 0) return rc;
  return cli::guarded("workbook", [&]() {
    try {
      if (out.empty() && both.empty()) throw cli::UsageError("give --out FILE or --both DIR");
      const workbook::Edition ed = workbook::parse_edition(edition);
      if (!roster.empty() && ed != workbook::Edition::instructor && both.empty())
        throw cli::UsageError("--roster adds the class answers to the instructor edition: give --edition instructor or --both");
      workbook::Options base;
      // --student: the instructor edition's expected answers are that student's own cases.
      if (const cli::StudentSelection& s = cli::selected_student(); !s.id.empty())
        base.answers = {s.id, examples::student_seed(s.secret.key, s.id)};
      if (!roster.empty()) {
        const grader::Roster r = grader::read_roster(roster);  // bad rows: file:line:column, exit 2
        for (const std::string& folder : r.folders) base.roster.push_back({folder, r.id_of.at(folder)});
        if (base.roster.empty()) throw cli::UsageError(roster + ": the roster lists no students");
        base.course_secret = cli::course_secret_for_roster("workbook").key;
      }
      workbook::Figures figures;
      nlohmann::json written = nlohmann::json::array();
      auto one = [&](workbook::Edition e, const std::filesystem::path& path) {
        const auto start = std::chrono::steady_clock::now();
        workbook::Options o = base;
        o.edition = e;
        const auto r = workbook::write_workbook(o, figures, path);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        written.push_back({{"path", path.string()}, {"edition", workbook::to_string(e)},
                           {"pages", r.pages}, {"chapters", r.chapters}, {"smallest_text_pt", r.smallest_text_pt},
                           {"smallest_render_text_pt", r.smallest_render_text_pt},
                           {"figure_layout_problems", r.figure_layout_problems}, {"seconds", s}});
        if (!quiet && !json)
          std::cout << path.string() << ": " << r.pages << " pages, " << workbook::to_string(e)
                    << " edition, " << format_number(s, NumberStyle::decimals(1)) << " s\n";
      };
      if (!out.empty()) one(ed, out);
      if (!both.empty()) {
        one(workbook::Edition::student, std::filesystem::path(both) / "workbook-student.pdf");
        one(workbook::Edition::instructor, std::filesystem::path(both) / "workbook-instructor.pdf");
      }
      if (json) std::cout << nlohmann::json{{"workbooks", written}}.dump(2) << "\n";
    } catch (const workbook::OutputError& e) {
      throw cli::UsageError(e.what());
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
    return 0;
  });
}
