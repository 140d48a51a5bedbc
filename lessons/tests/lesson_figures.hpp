// What the lessons' figure tests read: each lesson's --figures folder with no other options, and
// the generator's own drawing of a figure. Each is made once per ctest run by the fixture
// lesson-figures (cmake/DynlabTestFixtures.cmake, registered in lessons/CMakeLists.txt) and read
// by the tests tagged [lesson-figures]; run alone, a test makes each once per process.
#pragma once

#include <filesystem>
#include <string>

namespace dynlab::test {

struct FiguresRun {
  int exit_code = -1;
  std::string err;               ///< its stderr
  std::filesystem::path folder;  ///< where it wrote the figures
};

/// `build/bin/<lesson> --figures DIR`: the lesson's worked example drawn, as defined.
const FiguresRun& lesson_default_figures(const std::string& lesson);

/// The run of `build/bin/figures --out DIR --only <every figure the tests read> --format png` (one
/// process draws them all) that holds <figure>.png: the example as the generator draws it.
const FiguresRun& generator_figure(const std::string& figure);

/// The fixture's setup: every lesson's default figures and every generator figure the tests read.
void set_up_lesson_figures();

/// The bytes of <run's folder>/<figure>.png, after checking the run exited 0 (stderr shown if not).
std::string png_of(const FiguresRun& run, const std::string& figure);

}  // namespace dynlab::test
