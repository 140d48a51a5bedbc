#include "dynlab/grader/ethics_assignment.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "dynlab/util/number_format.hpp"

#ifdef DYNLAB_GRADER_HAVE_ETHICS
#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/errors.hpp"
#include "dynlab/ethics/grading.hpp"
#include "dynlab/ethics/reflection.hpp"
#endif

namespace fs = std::filesystem;

namespace dynlab::grader {

bool ethics_available() {
#ifdef DYNLAB_GRADER_HAVE_ETHICS
  return true;
#else
  return false;
#endif
}

GradeResult grade_ethics(const std::string& submission_dir) {
  GradeResult g;
  g.assignment = "ethics";
  g.title = "Ethics in robotics: a reflection";
  g.submission = submission_dir;
  g.protections = {"the reflection is read as text; nothing of it is run"};
#ifdef DYNLAB_GRADER_HAVE_ETHICS
  std::string file;
  std::error_code ec;
  if (fs::is_regular_file(fs::path(submission_dir) / "reflection.md", ec)) {
    file = (fs::path(submission_dir) / "reflection.md").string();
  } else {
    int found = 0;
    for (const auto& entry : fs::directory_iterator(submission_dir, ec))
      if (entry.path().extension() == ".md" && entry.is_regular_file()) {
        file = entry.path().string();
        ++found;
      }
    if (found != 1) file.clear();
  }
  if (file.empty()) {
    g.build.stage = "files";
    g.build.message = "the submission needs exactly one reflection (.md) file, or reflection.md";
    return g;
  }
  try {
    const ethics::Catalogue catalogue = ethics::load_catalogue();
    const ethics::LoadedReflection loaded = ethics::load_reflection(catalogue, file);
    const ethics::GradeReport report = ethics::grade(catalogue, *loaded.scenario, loaded.reflection);
    g.build.ok = true;
    g.title += ": " + report.title;
    for (const ethics::CheckResult& check : report.checks) {
      CaseResult c;
      c.id = check.name;
      c.function = check.category;
      c.set = "visible";
      c.manual = !check.passed.has_value();
      // A rubric criterion waits for the instructor: shown, worth nothing here, never "failed".
      c.max_score = c.manual ? 0 : check.max;
      c.score = c.manual ? 0 : check.points;
      c.passed = check.passed.value_or(false);
      c.reason = c.manual ? fmt::format("manual grading ({} points, by the instructor): {}",
                                        format_number(check.max, NumberStyle::shortest()), check.message)
                          : c.passed ? "correct" : check.message;
      if (check.passed.has_value() && c.passed) c.note = check.message;
      g.score += c.score;
      g.max_score += c.max_score;
      g.cases.push_back(std::move(c));
    }
  } catch (const std::exception& e) {
    g.build.ok = false;
    g.build.stage = "files";
    g.build.message = e.what();
  }
#else
  g.build.stage = "files";
  g.build.message = "this grader was built without the ethics module";
#endif
  return g;
}

}  // namespace dynlab::grader
