// `grade package --gradescope NAME --out autograder.zip`: the zip Gradescope's autograder takes.
// At its root setup.sh (installs the packages, builds the grader, closes the hidden cases to
// everyone but root) and run_autograder (grades /autograder/submission into
// /autograder/results/results.json), both from autograder/gradescope/ with the assignment filled
// in; beside them the sources the grader is built from, with only this assignment's cases and
// known wrong variants, and no tests, samples or build folders. The PrairieLearn package
// (below) holds the same sources and setup.sh.
//   write_gradescope_package("newton-euler", "autograder.zip", source_tree());
#pragma once

#include <string>
#include <vector>

namespace dynlab::grader {

/// The repository this grader was built from (it holds CMakeLists.txt and autograder/gradescope);
/// empty when the grader was relocated (the student bundle) and no sources are at hand.
std::string source_tree();

/// The rooms (top-level folders) the package builds for the assignment, in layer order.
std::vector<std::string> package_rooms(const std::string& assignment);

/// The source files the package holds, relative to source_dir, sorted.
std::vector<std::string> package_sources(const std::string& source_dir, const std::string& assignment);

/// Writes the zip atomically (a failure leaves no half-written file); returns how many files it holds.
/// Throws std::invalid_argument for an unknown assignment, std::runtime_error when writing fails.
std::size_t write_gradescope_package(const std::string& assignment, const std::string& out_zip,
                                     const std::string& source_dir);

/// `grade package --prairielearn NAME --out grader.zip`: PrairieLearn's external grader. At the
/// zip's root a Dockerfile (Debian 12, which runs the same setup.sh at image build), run.sh (the
/// entry point: grades /grade/student into /grade/results/results.json in PrairieLearn's format)
/// and info.json (the question's externalGradingOptions), beside the same sources. Same errors.
std::size_t write_prairielearn_package(const std::string& assignment, const std::string& out_zip,
                                       const std::string& source_dir);

}  // namespace dynlab::grader
