// grade: the autograder's command line.
//   grade --list
//   grade --assignment newton-euler                       # your exercises/, visible cases
//   grade --assignment newton-euler --submission DIR      # a submission, visible + hidden cases
//   grade --assignment newton-euler --solution            # the model answer
//   grade --batch SUBMISSIONS --assignment newton-euler --out DIR [--jobs N] [--force]
//   grade --assignment statics --submission DIR --student ID [--course-secret FILE]  # their own variant
//   grade --batch SUBMISSIONS --assignment statics --out DIR --own-variants [--roster FILE]
//   grade package --gradescope newton-euler --out autograder.zip  # for Gradescope's fleet
//   grade package --prairielearn newton-euler --out grader.zip    # PrairieLearn's external grader
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "dynlab/cli/cli.hpp"
#include "dynlab/cli/student.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/grader/batch.hpp"
#include "dynlab/grader/build_cache.hpp"
#include "dynlab/grader/confinement.hpp"
#include "dynlab/grader/ethics_assignment.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/gradescope_package.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/grader/roster.hpp"
#include "dynlab/grader/student_cases.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace fs = std::filesystem;
using namespace dynlab;
using namespace dynlab::grader;

namespace {

struct Args {
  bool list = false, solution = false, json_out = false, quiet = false;
  std::string assignment, submission, out, cases, batch;
  double cpu = dynlab::grader::Limits{}.cpu_seconds, wall = dynlab::grader::Limits{}.wall_seconds,
         budget = dynlab::grader::GradeOptions{}.budget_seconds;  // the grader's defaults, defined once
  int jobs = 1;
  bool force = false;
  std::string gradescope, prairielearn;  ///< with the package subcommand: the assignment to package, for which system
  std::string results_format = "gradescope";  ///< results.json for Gradescope or PrairieLearn
  std::string write_variant_outputs, variant_outputs;  ///< the known mistakes' outputs: written once, then read
  std::string keep_variant_builds;  ///< with --write-variant-outputs: where the variants' builds stay
  std::string variant_builds;       ///< with --write-variant-outputs: the builds a --keep-variant-builds kept
  std::string roster;         ///< with --batch: folder -> student ID (implies own_variants)
  bool own_variants = false;  ///< with --batch: each student against their own variant
  std::string build_cache;    ///< where builds are kept and taken again for the same files
};

/// --out of a grading run, before any work: a new path or a folder, whose results.json and
/// report.html (the grader's outputs) may be replaced. Any other file is not ours: refused.
void check_out_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out, ec)) && !fs::is_directory(fs::status(out, ec)))
    throw cli::UsageError(fmt::format("--out {}: it is a file, not a folder: the grader writes results.json and "
                                      "report.html into a folder and replaces no other file",
                                      out));
  fs::create_directories(out, ec);
  if (ec) throw cli::UsageError(fmt::format("--out {}: cannot create the folder: {}", out, ec.message()));
  for (const char* name : {"results.json", "report.html"}) {
    try {
      check_writable_target((fs::path(out) / name).string());
    } catch (const WriteError& e) {
      throw cli::UsageError(std::string("--out: ") + e.what());
    }
  }
}

/// --out of `grade package`: a new path or a zip (a file starting "PK\3\4"), never another file.
void check_out_zip(const std::string& out) {
  try {
    check_writable_target(out);
  } catch (const WriteError& e) {
    throw cli::UsageError(std::string("--out: ") + e.what());
  }
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  std::string head;
  try {
    head = read_file(out).substr(0, 4);
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(std::string("--out: ") + e.what());
  }
  if (head != std::string("PK\3\4", 4))
    throw cli::UsageError(fmt::format("--out {}: it exists and is not a zip; the package replaces only a zip", out));
}

/// grade package --gradescope NAME --out FILE, or --prairielearn NAME
int run_package(const Args& args) {
  if (args.gradescope.empty() == args.prairielearn.empty())
    throw cli::UsageError("package needs --gradescope NAME or --prairielearn NAME (grade --list shows them)");
  const bool gradescope = !args.gradescope.empty();
  const std::string& assignment = gradescope ? args.gradescope : args.prairielearn;
  const std::string out = !args.out.empty() ? args.out : gradescope ? "autograder.zip" : "prairielearn-grader.zip";
  check_out_zip(out);
  std::size_t files = 0;
  try {
    files = gradescope ? write_gradescope_package(assignment, out, source_tree())
                       : write_prairielearn_package(assignment, out, source_tree());
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  if (args.quiet) return 0;
  if (gradescope)
    std::cout << fmt::format("{}: {} files for Gradescope's {} autograder (base image Ubuntu 24.04 or newer).\n"
                             "  Upload it as the assignment's autograder; setup.sh builds the grader there.\n",
                             out, files, assignment);
  else
    std::cout << fmt::format("{}: {} files for PrairieLearn's external grader of {} (a Debian 12 image).\n"
                             "  Unzip it, `docker build` the folder, push the image and name it in the question's\n"
                             "  info.json (the zip's info.json has the externalGradingOptions).\n",
                             out, files, assignment);
  return 0;
}

/// --variant-builds DIR: the known mistakes' builds a --keep-variant-builds kept, every one of them, or
/// a usage error naming the first missing one (a missing build would silently diagnose nothing).
void use_kept_builds(const Assignment& a, const std::string& dir, FingerprintCache& variants) {
  variants.use_builds(dir);
  for (const Fingerprint& f : fingerprints(a))
    if (const BuildResult* b = variants.build_of(f.name); !b || !b->ok)
      throw cli::UsageError(fmt::format("--variant-builds {}: no build of the known mistake {} there (grade "
                                        "--write-variant-outputs --keep-variant-builds DIR makes them)",
                                        dir, f.name));
}

std::vector<CaseSet> load_sets(const Assignment& a, const std::string& which) {
  std::vector<CaseSet> sets;
  for (const char* set : {"visible", "hidden"}) {
    if (which != "all" && which != set) continue;
    const fs::path path = fs::path(toolchain().cases_dir) / a.name / (std::string(set) + ".xml");
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      if (std::string(set) == "hidden" && which == "all") continue;  // the student bundle has none
      throw std::runtime_error("no " + std::string(set) + " cases at " + path.string());
    }
    sets.push_back(read_cases(path.string()));
  }
  return sets;
}

/// The cases of the student --student selected: their variant, their seed, the model answer's references.
std::vector<CaseSet> own_sets(const Assignment& a, const std::string& which, const std::string& id,
                              const examples::CourseSecret& secret) {
  examples::select_examples(examples::student_examples(secret.key, id));
  return student_case_sets(a, which, examples::student_seed(secret.key, id));
}

/// With --own-variants or --roster: each student's ID (the roster's, else the folder's name) and
/// their own cases, made in the student's own grading process.
void grade_own_variants(const Args& args, const Assignment& a, const std::string& which, BatchOptions& o) {
  if (args.roster.empty() && !args.own_variants) return;
  auto roster = std::make_shared<Roster>();
  if (!args.roster.empty()) *roster = read_roster(args.roster);
  const examples::CourseSecret secret = cli::course_secret_for_roster("grade");
  const bool by_roster = !args.roster.empty();
  o.sets_for = [&a, which, secret, roster, by_roster](const Student& s) {
    const auto found = roster->id_of.find(s.name);
    if (by_roster && found == roster->id_of.end())
      throw std::runtime_error("'" + s.name + "' is not in the roster: no student ID to grade it against");
    return own_sets(a, which, by_roster ? found->second : s.name, secret);
  };
}

std::string clock(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

int run_batch(const Args& args, const Assignment& a) {
  if (args.out.empty()) throw cli::UsageError("--batch needs --out DIR");
  check_out_folder(args.out);
  if (!fs::is_directory(args.batch)) throw cli::UsageError("no folder " + args.batch);
  if (args.jobs < 1) throw cli::UsageError("--jobs takes a positive number");
  const std::string which = args.cases.empty() ? "all" : args.cases;
  if (which != "visible" && which != "hidden" && which != "all")
    throw cli::UsageError("--cases takes visible, hidden or all");
  BatchOptions o;
  o.submissions_dir = args.batch;
  o.out_dir = args.out;
  o.jobs = args.jobs;
  o.force = args.force;
  o.grade.limits.cpu_seconds = args.cpu;
  o.grade.limits.wall_seconds = args.wall;
  o.grade.budget_seconds = args.budget;
  grade_own_variants(args, a, which, o);
  const bool tty = ::isatty(1) != 0;
  o.message = [&](const std::string& what) {
    if (!args.quiet) std::cout << what << "..." << std::endl;
  };
  o.progress = [&](const BatchProgress& p) {
    if (args.quiet) return;
    if (!tty) {
      std::cout << fmt::format("[{}/{}] {}: {}", p.done, p.total, p.student, p.what) << std::endl;
      return;
    }
    const int width = 30;
    const int filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
    std::cout << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] "
              << fmt::format("{}/{} ({} skipped, {} errors)  {}  ETA {}  last: {} {}", p.done, p.total, p.skipped,
                             p.failed, clock(p.elapsed), p.eta < 0 ? std::string("?") : clock(p.eta), p.student,
                             p.what.substr(0, 40))
              << std::flush;
    if (p.done == p.total) std::cout << "\n";
  };
  // Known mistakes' outputs from --write-variant-outputs: the class is diagnosed from them, and the
  // batch builds no variant (as a single grading does with the same option).
  FingerprintCache known(a, o.grade.limits);
  if (!args.variant_outputs.empty()) {
    known.load(args.variant_outputs);
    o.grade.fingerprints = &known;
  }
  const BatchSummary s = grade_batch(a, load_sets(a, which), o);
  if (!args.quiet)
    std::cout << fmt::format("{} students: {} graded, {} already graded before, {} errors in {} s\n"
                             "  gradebook: {}   class report: {}\n",
                             s.students, s.graded, s.skipped, s.errors, format_number(s.seconds, NumberStyle::decimals(1)),
                             (fs::path(args.out) / "gradebook.csv").string(),
                             (fs::path(args.out) / "class-report.html").string());
  if (!args.quiet && s.mistakes_seconds > 0)
    std::cout << fmt::format("  the known mistakes: {} of {} builds taken from the build's own, run once in {} s\n",
                             s.mistakes_builds_taken, fingerprints(a).size(),
                             format_number(s.mistakes_seconds, NumberStyle::decimals(1)));
  return s.errors ? 1 : 0;
}

ResultsFormat results_format(const Args& args) {
  return args.results_format == "prairielearn" ? ResultsFormat::prairielearn : ResultsFormat::gradescope;
}

/// The ethics assignment: a reflection graded by the ethics module (automatic checks + rubric).
int run_ethics(const Args& args) {
  if (args.submission.empty()) throw cli::UsageError("--assignment ethics needs --submission DIR (the folder of the reflection)");
  if (!fs::is_directory(args.submission)) throw cli::UsageError("no folder " + args.submission);
  const std::string out = args.out.empty() ? "grade-out/ethics" : args.out;
  check_out_folder(out);
  const GradeResult result = grade_ethics(args.submission);
  write_reports(result, out, results_format(args));
  if (args.json_out)
    std::cout << (results_format(args) == ResultsFormat::prairielearn ? prairielearn_results(result) : gradescope_results(result)).dump(2) << "\n";
  else if (!args.quiet)
    std::cout << terminal_summary(result, cli::use_color()) << "  report: " << (fs::path(out) / "report.html").string() << "\n";
  return 0;
}

int run(const Args& args) {
  if (args.list) {
    for (const Assignment& a : assignments()) {
      std::cout << a.name << "  —  " << a.title << "  (exercises/" << a.name << "/" << a.stem << ".cpp: ";
      for (std::size_t i = 0; i < a.functions.size(); ++i) std::cout << (i ? ", " : "") << a.functions[i].name;
      std::cout << ")\n";
    }
    if (ethics_available())
      std::cout << "ethics  —  a reflection on a scenario (ethics-reflection writes it: one .md file)\n";
    return 0;
  }
  if (args.assignment.empty()) throw cli::UsageError("give --assignment NAME (grade --list shows them)");
  try {  // --build-cache, else DYNLAB_GRADER_BUILD_CACHE: refused before any work when not a folder of ours
    if (!args.build_cache.empty()) set_build_cache_dir(args.build_cache);
    build_cache_dir();
  } catch (const std::runtime_error& e) {
    throw cli::UsageError(e.what());
  }
  if (args.assignment == "ethics" && ethics_available()) return run_ethics(args);
  const Assignment* a;
  try {
    a = &find_assignment(args.assignment);
  } catch (const std::invalid_argument& e) {
    throw cli::UsageError(e.what());
  }
  const cli::StudentSelection& student = cli::selected_student();
  if (!args.batch.empty() && !student.id.empty())
    throw cli::UsageError("--batch grades a class: --own-variants or --roster give each student their ID, not --student");
  if (args.batch.empty() && (args.own_variants || !args.roster.empty()))
    throw cli::UsageError("--own-variants and --roster go with --batch");
  if (!args.variant_builds.empty() && args.write_variant_outputs.empty())
    throw cli::UsageError("--variant-builds goes with --write-variant-outputs");
  if (!args.batch.empty()) {
    if (args.solution || !args.submission.empty()) throw cli::UsageError("--batch grades a folder of submissions: no --submission/--solution");
    return run_batch(args, *a);
  }
  if (args.solution && !args.submission.empty()) throw cli::UsageError("give --solution or --submission, not both");
  std::string submission = args.submission;
  if (!submission.empty()) {  // the files may sit in a subfolder (an unpacked zip, Gradescope's upload)
    const std::string found = find_submission_folder(submission, a->files().front());
    if (!found.empty()) submission = found;
  }
  if (args.solution) submission = toolchain().solutions_dir + "/" + a->name;
  const bool student_mode = submission.empty();
  if (student_mode) submission = toolchain().exercises_dir + "/" + a->name;
  if (!fs::is_directory(submission)) throw cli::UsageError("no folder " + submission);
  const std::string which = !args.cases.empty() ? args.cases : student_mode ? "visible" : "all";
  if (which != "visible" && which != "hidden" && which != "all")
    throw cli::UsageError("--cases takes visible, hidden or all");
  const std::vector<CaseSet> sets =
      student.id.empty() ? load_sets(*a, which) : own_sets(*a, which, student.id, student.secret);
  GradeOptions options;
  options.limits.cpu_seconds = args.cpu;
  options.limits.wall_seconds = args.wall;
  options.budget_seconds = args.budget;
  FingerprintCache variants(*a, options.limits);
  if (!args.write_variant_outputs.empty()) {  // an image's setup: build and run the known mistakes once
    if (!args.keep_variant_builds.empty() && !args.variant_builds.empty())
      throw cli::UsageError("--keep-variant-builds makes the builds that --variant-builds takes: give one");
    if (!args.keep_variant_builds.empty()) variants.keep_builds(args.keep_variant_builds);
    if (!args.variant_builds.empty()) use_kept_builds(*a, args.variant_builds, variants);
    variants.save(sets, args.write_variant_outputs);
    if (!args.quiet)
      std::cout << fmt::format("{}: the outputs of {} known mistakes on the cases ({}) are in {}\n", a->name,
                               fingerprints(*a).size(), which, args.write_variant_outputs);
    return 0;
  }
  // The student bundle has no variants' changes (they would give the answer away), only what the
  // known mistakes output on the visible cases: enough to name a mistake locally.
  const std::string known = !args.variant_outputs.empty() ? args.variant_outputs
                            : fingerprints(*a).empty()    ? bundled_variant_outputs(*a)
                                                          : std::string();
  if (!known.empty()) {
    variants.load(known);
    options.fingerprints = &variants;
  }
  const std::string out = args.out.empty() ? "grade-out/" + a->name : args.out;
  check_out_folder(out);  // before the build and the cases, not after them
  const GradeResult result = grade_submission(*a, fs::absolute(submission).string(), sets, options);
  write_reports(result, out, results_format(args));
  if (args.json_out) {
    std::cout << (results_format(args) == ResultsFormat::prairielearn ? prairielearn_results(result) : gradescope_results(result)).dump(2) << "\n";
  } else if (!args.quiet) {
    std::cout << terminal_summary(result, cli::use_color());
    std::cout << "  report: " << (fs::path(out) / "report.html").string() << "   results: "
              << (fs::path(out) / "results.json").string() << "\n";
  }
  if (result.grader_failed) {  // the grader's trouble, not the student's: say so, and fail
    std::cerr << "grade: some cases could not be run by the grader (see their reasons); this is not the "
                 "submission's result: grade it again where they can\n";
    return 3;
  }
  return 0;
}

/// A limit in seconds: a finite number in (0, max].
CLI::Validator seconds_up_to(double max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "takes a number of seconds, not '" + text + "'";
        } catch (const std::exception&) {
          return "takes a number of seconds, not '" + text + "'";
        }
        if (!std::isfinite(v) || v <= 0 || v > max)
          return fmt::format("takes seconds in (0, {}], not {}", max, text);
        return "";
      },
      fmt::format("SECONDS in (0, {}]", max));
}

/// SIGINT/SIGTERM: the sandboxes in flight were ended and the scratch folders removed.
int interrupted() {
  std::cerr << "grade: interrupted; what was graded is kept, nothing half-written is left\n";
  return 128 + stop_signal();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "grade"); code >= 0) return code;
  CLI::App app("grade: builds a submission against the harness, runs every case in its own sandboxed process,\n"
               "and writes results.json (Gradescope's format) and report.html. Without --submission it grades\n"
               "your own exercises/<assignment>/ against the visible cases.",
               "grade");
  Args a;
  app.add_flag("--list", a.list, "list the assignments and the functions each asks for");
  app.add_option("--assignment", a.assignment, "the assignment (its folder's name, e.g. newton-euler)");
  app.add_option("--submission", a.submission, "a folder with the submission's files (default: exercises/<assignment>)");
  app.add_flag("--solution", a.solution, "grade the model answer in solutions/<assignment>");
  app.add_option("--cases", a.cases, "visible, hidden or all (default: visible for your own work, all for --submission)");
  app.add_option("--out", a.out, "where results.json and report.html go (default grade-out/<assignment>)");
  app.add_option("--cpu", a.cpu, "CPU seconds per case")->capture_default_str()->check(seconds_up_to(600));
  app.add_option("--wall", a.wall,
                 "wall-clock seconds per case (the default is far above every model answer's slowest case; a "
                 "function stops at its first timeout)")->capture_default_str()->check(seconds_up_to(600));
  app.add_option("--budget", a.budget, "seconds for a whole submission (build included); cases after it are not run")
      ->capture_default_str()
      ->check(seconds_up_to(3600));
  app.add_option("--results-format", a.results_format,
                 "results.json for gradescope or prairielearn (PrairieLearn's external grader: score in 0-1, "
                 "tests with points and max_points)")
      ->capture_default_str()
      ->check(CLI::IsMember({"gradescope", "prairielearn"}));
  app.add_flag("--json", a.json_out, "print results.json instead of the summary");
  app.add_option("--batch", a.batch, "grade a class: a folder with one folder or .zip per student (needs --out)");
  app.add_option("--jobs", a.jobs, "with --batch: students graded in parallel")->capture_default_str();
  app.add_flag("--force", a.force, "with --batch: regrade students already graded");
  cli::add_student_options(app);
  app.add_flag("--own-variants", a.own_variants,
               "with --batch: grade each student against their own variant, the student ID being their folder's name");
  app.add_option("--roster", a.roster,
                 "with --batch: a CSV, folder,student_id, naming each folder's student ID (implies --own-variants)");
  app.add_flag("--quiet", a.quiet, "print nothing; only write the files");
  app.add_option("--write-variant-outputs", a.write_variant_outputs,
                 "build the known mistakes, run them on the cases and write their outputs to FILE (no grading)");
  app.add_option("--keep-variant-builds", a.keep_variant_builds,
                 "with --write-variant-outputs: keep the known mistakes' builds in DIR (a new folder), for the tests");
  app.add_option("--variant-builds", a.variant_builds,
                 "with --write-variant-outputs: run the known mistakes' builds that --keep-variant-builds kept in "
                 "DIR instead of building them (a student's bundle: their own cases, no compile)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--variant-outputs", a.variant_outputs,
                 "the known mistakes' outputs from --write-variant-outputs: a failing submission is diagnosed "
                 "without building them")
      ->check(CLI::ExistingFile);
  app.add_option("--build-cache", a.build_cache,
                 "keep each submission's build in DIR and take it again for the very same files (a regrade with "
                 "--force compiles nothing twice); also DYNLAB_GRADER_BUILD_CACHE");
  CLI::App* package = app.add_subcommand(
      "package", "write a course system's grader: for Gradescope the zip its autograder takes (setup.sh, "
                 "run_autograder), for PrairieLearn an external grader (Dockerfile, run.sh, info.json), each with "
                 "the grader's sources");
  package->add_option("--gradescope", a.gradescope, "the assignment to package for Gradescope (e.g. newton-euler)");
  package->add_option("--prairielearn", a.prairielearn, "the assignment to package for PrairieLearn");
  package->add_option("--out", a.out, "the zip to write (default autograder.zip, or prairielearn-grader.zip)");
  package->add_flag("--quiet", a.quiet, "print nothing");
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  install_stop_handlers();
  return cli::guarded("grade", [&] {
    try {
      return package->parsed() ? run_package(a) : run(a);
    } catch (const Interrupted&) {
      return interrupted();
    }
  });
}
