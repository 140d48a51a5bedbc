// make-cases: generates every assignment's cases from the fixed seed and computes their reference
// outputs with the solutions' harness; --check compares with the stored files instead of writing.
// --student ID writes that student's own cases (their worked examples, their seed) into --out.
#include <filesystem>
#include <iostream>

#include "dynlab/cli/cli.hpp"
#include "dynlab/cli/student.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/case_generator.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;
using namespace dynlab;
using namespace dynlab::grader;

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "make-cases"); code >= 0) return code;
  CLI::App app("make-cases: writes autograder/cases/<assignment>/{visible,hidden}.xml from a fixed seed, with\n"
               "reference outputs computed by the solutions. --check fails if the stored files differ.",
               "make-cases");
  std::string out, only;
  unsigned seed = default_seed;
  bool check = false;
  app.add_option("--out", out, "the cases folder (default: the source tree's autograder/cases)");
  app.add_option("--assignment", only, "only this assignment");
  app.add_option("--seed", seed, "random seed")->capture_default_str();
  app.add_flag("--check", check, "compare with the stored files; exit 1 if any differs");
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("make-cases", [&] {
    if (const cli::StudentSelection& student = cli::selected_student(); !student.id.empty()) {
      if (out.empty()) throw cli::UsageError("--student writes a student's own cases: give --out DIR (the shipped cases are the lecture's)");
      if (app.count("--seed") == 0) seed = examples::student_seed(student.secret.key, student.id);
    }
    const std::string dir = out.empty() ? toolchain().cases_dir : out;
    if (!only.empty()) {
      try {
        find_assignment(only);  // an unknown name would write nothing and say nothing
      } catch (const std::invalid_argument& e) {
        throw cli::UsageError(e.what());
      }
    }
    // Every file is checked before the first is written (a link, a FIFO, a read-only file).
    for (const Assignment& a : assignments())
      for (const char* set : {"visible", "hidden"})
        if (!check && (only.empty() || a.name == only))
          check_writable_target((fs::path(dir) / a.name / (std::string(set) + ".xml")).string());
    int differ = 0;
    for (const Assignment& a : assignments()) {
      if (!only.empty() && a.name != only) continue;
      const std::string harness = toolchain().bin_dir + "/harness-" + a.name + "-solution";
      if (!fs::exists(harness)) throw std::runtime_error("no solution harness " + harness + " (build it first)");
      for (CaseSet& set : generate_case_inputs(a.name, seed)) {
        fill_references(set, harness);
        const fs::path path = fs::path(dir) / a.name / (set.set + ".xml");
        const std::string xml = cases_to_xml(set);
        if (check) {
          std::string stored;
          try {
            stored = read_file(path.string());
          } catch (const std::runtime_error&) {
          }
          if (stored != xml) {
            std::cerr << "make-cases: " << path.string() << " differs from what make-cases generates\n";
            ++differ;
          }
          continue;
        }
        fs::create_directories(path.parent_path());
        write_file_atomically(path.string(), xml);
        std::cout << path.string() << ": " << set.cases.size() << " cases\n";
      }
    }
    return differ ? 1 : 0;
  });
}
