// --student and --course-secret for every room (see the header).
#include "dynlab/cli/student.hpp"

#include <iostream>
#include <stdexcept>
#include <string_view>

#include "dynlab/examples/student_variant.hpp"

namespace dynlab::cli {

namespace {

StudentSelection& selection() {
  static StudentSelection s;
  return s;
}

/// The value of --name in argv ("--name V" or "--name=V"); the last one wins, as in CLI11.
std::string option_value(int argc, char** argv, std::string_view name) {
  std::string value;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == name && i + 1 < argc) value = argv[++i];
    else if (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '=')
      value = std::string(arg.substr(name.size() + 1));
  }
  return value;
}

bool said_development = false;

void say_development(const examples::CourseSecret& s, const std::string& program) {
  if (s.development && !said_development) std::cerr << examples::development_secret_notice(program) << "\n";
  said_development = said_development || s.development;
}

}  // namespace

int select_student(int argc, char** argv, const std::string& program) {
  StudentSelection& s = selection();
  s.id = option_value(argc, argv, "--student");
  s.secret_file = option_value(argc, argv, "--course-secret");
  if (s.id.empty()) return -1;
  try {
    examples::check_student_id(s.id);
    s.secret = examples::course_secret(s.secret_file);
    say_development(s.secret, program);
    examples::select_examples(examples::student_examples(s.secret.key, s.id));
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  }
  return -1;
}

const StudentSelection& selected_student() { return selection(); }

void add_student_options(CLI::App& app) {
  static std::string id, file;  // applied by select_student before the app was made
  app.add_option("--student", id,
                 "a student's ID: their own worked examples (lengths, masses, load, box, point, poses), "
                 "drawn from the course secret; without it, the lecture's numbers");
  app.add_option("--course-secret", file,
                 "the file holding the course secret (else DYNLAB_COURSE_SECRET; without either, --student "
                 "uses a public development secret and says so)");
}

const examples::CourseSecret& course_secret_for_roster(const std::string& program) {
  StudentSelection& s = selection();
  if (s.secret.key.empty()) s.secret = examples::course_secret(s.secret_file);
  say_development(s.secret, program);
  return s.secret;
}

}  // namespace dynlab::cli
