// Grading a whole class: one folder (or .zip) per student under a submissions folder, each graded
// in its own process (so the grader's per-process state is never shared), N at a time. Every
// student's results.json and report.html go to OUT/<student>/; OUT/gradebook.csv is rewritten
// atomically after each student, so an interrupted run loses nothing already graded and a rerun
// skips every student whose results.json is complete (unless forced). OUT/class-report.html has
// the score histogram, the pass rate per test and the most common failure reasons.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dynlab/grader/grade.hpp"

namespace dynlab::grader {

/// One entry of the submissions folder.
struct Student {
  std::string name;  ///< folder name, or the .zip's stem
  std::string path;  ///< the folder or the .zip
  bool zipped = false;
  std::string refused;  ///< why this entry is not graded (a symbolic link), empty when it is
};

/// The students under dir, sorted by name (hidden entries and other files ignored).
std::vector<Student> list_students(const std::string& dir);

/// What unpack_zip accepts at most.
struct ZipLimits {
  std::size_t entries = 200;
  std::size_t file_bytes = std::size_t(1) << 20;    ///< one entry, unpacked
  std::size_t total_bytes = std::size_t(16) << 20;  ///< all entries, unpacked
};

/// Unpacks zip into dest (created) with libarchive, entry by entry: only regular files and
/// folders with relative paths free of "..", within the limits, each written as a new file with
/// no link followed. Throws std::runtime_error naming the zip and the first offending entry.
void unpack_zip(const std::string& zip, const std::string& dest, const ZipLimits& limits = {});

/// The folder under root holding file (root itself, or the shallowest subfolder with it); empty if none.
std::string find_submission_folder(const std::string& root, const std::string& file);

struct BatchProgress {
  std::size_t done = 0, total = 0, skipped = 0, failed = 0;
  std::string student;   ///< the one just finished
  std::string what;      ///< "12.5 / 50.0", "skipped (already graded)", "error: ..."
  double elapsed = 0;    ///< seconds since the start
  double eta = -1;       ///< seconds still to go, -1 when unknown
};

struct BatchOptions {
  std::string submissions_dir, out_dir;
  int jobs = 1;
  bool force = false;
  GradeOptions grade;
  std::function<void(const BatchProgress&)> progress;  ///< called after each student
  std::function<void(const std::string&)> message;    ///< what the batch does between students
  /// Each student's own cases (their variant of the worked examples), made in the student's
  /// grading process; unset: every student is graded against the sets grade_batch is given.
  std::function<std::vector<CaseSet>(const Student&)> sets_for;
};

struct BatchSummary {
  std::size_t students = 0, graded = 0, skipped = 0, errors = 0;
  double seconds = 0;
  double mistakes_seconds = 0;  ///< of seconds: building and running the known wrong variants once, before grading
  std::size_t mistakes_builds_taken = 0;  ///< the variants' builds taken from the build's kept ones, not compiled
};

/// Grades every student; throws std::runtime_error when the folders cannot be read or written.
BatchSummary grade_batch(const Assignment& assignment, const std::vector<CaseSet>& sets, const BatchOptions& options);

/// True when dir/results.json is a complete Gradescope result (parses, has score and tests).
bool already_graded(const std::string& student_out_dir);

/// Rewrites OUT/gradebook.csv and OUT/class-report.html from the results.json files found.
void write_class_files(const std::vector<Student>& students, const std::string& out_dir, const std::string& title);

}  // namespace dynlab::grader
