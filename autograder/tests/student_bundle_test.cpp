// The student bundle holds what students need and never the solutions, the variants' changes or
// the hidden cases; the grader inside it works from where it is unpacked, its README's commands
// work there as written (and are the README's and the workbook's), and it names a known mistake as
// the course grader does.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/report.hpp"
#include "run_support.hpp"
#include "shell_output.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

using dynlab::test::shell_output;

namespace {

const std::string archive = std::string(DYNLAB_BINARY_DIR) + "/dynlab-student.tar.gz";


std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh folder with the bundle unpacked in it; removed at the end of the test.
struct Unpacked {
  std::string dir;
  explicit Unpacked(const std::string& name) : dir("/tmp/dynlab-bundle-test-" + name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    REQUIRE(std::system(("tar -xzf " + archive + " -C " + dir).c_str()) == 0);
  }
  ~Unpacked() { fs::remove_all(dir); }
  std::string root() const { return dir + "/dynlab-student"; }
};

/// The lines of the first ```sh block of a Markdown file.
std::vector<std::string> commands_of(const std::string& markdown) {
  std::vector<std::string> lines;
  const auto start = markdown.find("```sh\n");
  if (start == std::string::npos) return lines;
  std::istringstream block(markdown.substr(start + 6, markdown.find("```", start + 6) - start - 6));
  for (std::string line; std::getline(block, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

json results_of(const std::string& out) {
  const auto brace = out.find('{');
  REQUIRE(brace != std::string::npos);
  return json::parse(out.substr(brace));
}

/// The "mistake:<variant>" tags of the failed tests, and every "Likely mistake" sentence.
std::set<std::string> diagnoses(const json& results) {
  std::set<std::string> out;
  for (const json& t : results.at("tests")) {
    for (const json& tag : t.value("tags", json::array()))
      if (tag.get<std::string>().rfind("mistake:", 0) == 0) out.insert(tag.get<std::string>());
    const std::string text = t.value("output", std::string());
    for (auto at = text.find("Likely mistake: "); at != std::string::npos; at = text.find("Likely mistake: ", at + 1))
      out.insert(text.substr(at, text.find('\n', at) - at));
  }
  return out;
}

}  // namespace

TEST_CASE("the student bundle has exercises, visible cases, the grader and the scenarios, never answers",
          "[autograder][bundle]") {
  REQUIRE(fs::exists(archive));
  const std::string listing = shell_output("tar -tzf " + archive);
  for (const char* must : {"dynlab-student/build/bin/grade", "dynlab-student/build/bin/lesson-newton-euler",
                           "dynlab-student/build/bin/ethics-reflection",
                           "dynlab-student/build/share/dynlab/ethics/scenarios/handover.xml",
                           "dynlab-student/build/share/dynlab/ethics/data/rubric.xml",
                           "dynlab-student/build/share/dynlab/variant-outputs/statics.json",
                           "dynlab-student/build/share/dynlab/forbidden-calls.txt",
                           "dynlab-student/exercises/newton-euler/newton_euler.cpp",
                           "dynlab-student/exercises/newton-euler/newton_euler.hpp",
                           "dynlab-student/build/share/dynlab/cases/newton-euler/visible.xml",
                           "dynlab-student/build/share/dynlab/models/puma560.xml"}) {
    INFO(must);
    CHECK_THAT(listing, Catch::Contains(must));
  }
  CHECK_THAT(listing, Catch::Contains("dynlab-student/workbook-student.pdf"));
  CHECK_THAT(listing, !Catch::Contains("instructor"));
  CHECK_THAT(listing, !Catch::Contains("hidden.xml"));
  CHECK_THAT(listing, !Catch::Contains("solutions/"));
  CHECK_THAT(listing, !Catch::Contains(".change"));  // a variant's change is half the answer
  CHECK_THAT(listing, !Catch::Contains("fingerprints"));
  CHECK_THAT(listing, !Catch::Contains("harness-newton-euler-solution"));
  // No model answer hides inside an exercise file.
  const std::string stub = shell_output("tar -xzOf " + archive + " dynlab-student/exercises/newton-euler/newton_euler.cpp");
  CHECK_THAT(stub, Catch::Contains("NotDoneYet") && !Catch::Contains("Model answer"));
  // The workbook in it is the student edition: no answers.
  const std::string text = shell_output("tar -xzOf " + archive + " dynlab-student/workbook-student.pdf | pdftotext - -");
  CHECK_THAT(text, Catch::Contains("Newton-Euler") && !Catch::Contains("Expected outputs"));
}

TEST_CASE("the bundle's variant outputs hold the visible cases only, and no variant's source",
          "[autograder][bundle]") {
  const Unpacked u("outputs");
  const fs::path share = fs::path(u.root()) / "build/share/dynlab";
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(share / "variant-outputs")) {
    ++files;
    const std::string name = entry.path().stem().string();
    INFO(name);
    const json file = json::parse(slurp(entry.path().string()));
    CHECK(file.at("assignment") == name);
    CHECK(file.at("messages").size() == file.at("variants").size());
    CHECK(file.dump().find("+++") == std::string::npos);  // no diff, no change file's text
    const std::string visible = slurp((share / "cases" / name / "visible.xml").string());
    const std::string hidden = slurp(std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/" + name + "/hidden.xml");
    REQUIRE(file.at("outputs").size() > 0);
    for (const json& o : file.at("outputs")) {
      // A case is its function and id: two functions may share an id ("puma560-random").
      const std::string id = "<case id=\"" + o.at("case").get<std::string>() + "\" function=\"" +
                             o.at("function").get<std::string>() + "\"";
      INFO(id);
      CHECK(visible.find(id) != std::string::npos);
      if (!hidden.empty()) CHECK(hidden.find(id) == std::string::npos);
    }
  }
  std::size_t assignments = 0;  // one file for each assignment with known mistakes
  for (const auto& d : fs::directory_iterator(std::string(DYNLAB_SOURCE_DIR) + "/autograder/fingerprints"))
    assignments += d.is_directory();
  CHECK(files == assignments);
}

TEST_CASE("the bundle's README commands work there literally, and are README.md's and the workbook's",
          "[autograder][bundle]") {
  const Unpacked u("readme");
  const std::vector<std::string> commands = commands_of(slurp(u.root() + "/README.md"));
  REQUIRE(commands.size() >= 3);
  const std::string readme = slurp(std::string(DYNLAB_SOURCE_DIR) + "/README.md");
  const std::vector<std::string> ours = commands_of(readme.substr(readme.find("## Students")));
  CHECK(ours == commands);  // one set of commands
  const std::string workbook = shell_output("pdftotext " + u.root() + "/workbook-student.pdf -");
  CHECK_THAT(workbook, Catch::Contains("build/bin/grade --assignment newton-euler"));
  CHECK_THAT(workbook, !Catch::Contains("--target grade") && !Catch::Contains("--target exercises"));
  CHECK_THAT(readme, !Catch::Contains("--target grade") && !Catch::Contains("--target exercises"));
  bool graded = false, scenarios = false;
  for (const std::string& command : commands) {
    INFO(command);
    const std::string out = shell_output("cd " + u.root() + " && " + command + " </dev/null 2>&1; echo \"exit=$?\"");
    INFO(out);
    CHECK_THAT(out, Catch::EndsWith("exit=0\n"));
    graded = graded || out.find("not done yet") != std::string::npos;
    scenarios = scenarios || out.find("handover") != std::string::npos;
  }
  CHECK(graded);     // the grade command graded the stubs
  CHECK(scenarios);  // ethics-reflection found its scenarios
  CHECK(fs::exists(u.root() + "/grade-out/newton-euler/report.html"));
}

TEST_CASE("the bundled grader grades the unpacked stubs as not done yet", "[autograder][bundle]") {
  const Unpacked u("stubs");
  const std::string out = shell_output("cd " + u.root() + " && build/bin/grade --assignment statics --json 2>&1");
  INFO(out);
  const json j = results_of(out);
  CHECK(j["score"].get<double>() == 0);
  REQUIRE(j["tests"].size() > 0);
  CHECK_THAT(j["tests"][0]["output"].get<std::string>(), Catch::Contains("not done yet"));
}

// The bundle's own grader binary, from the README's command, on statics' mistakes. Every known
// mistake of every assignment is graded with the unpacked bundle's data, on the variants' one
// build, in fingerprints_test.cpp.
TEST_CASE("a known mistake graded from the unpacked bundle gets the course grader's diagnosis",
          "[autograder][bundle]") {
  using namespace dynlab::grader;
  const Unpacked u("mistakes");
  const std::string name = "statics";
  const Assignment& a = find_assignment(name);
  // The course grader, as `grade --submission` grades (its default limits, its results.json): each
  // variant on its build from build/variant-builds (grade --keep-variant-builds), the known
  // mistakes run afresh here on each failed case from those builds, never from the outputs the
  // bundle ships. The bundle's grader below compiles each variant itself.
  FingerprintCache course_mistakes(a, GradeOptions{}.limits);
  course_mistakes.use_builds(std::string(DYNLAB_BINARY_DIR) + "/variant-builds/" + name);
  const CaseSet visible = read_cases(toolchain().cases_dir + "/" + name + "/visible.xml");
  const auto variants = fingerprints(a);
  REQUIRE(variants.size() >= 2);
  // Two of them, the first and the last: the bundle's grader compiles each without the course's
  // precompiled header (about 2.5 s of CPU). That every variant gets the course's diagnosis from
  // the bundle's data is the fingerprints test's; this one is about the bundle's own grader.
  for (const auto* f_ptr : {&variants.front(), &variants.back()}) {
    const auto& f = *f_ptr;
    INFO(f.name);
    const std::string submission = u.dir + "/" + f.name;
    write_changed_solution(a, f.change, submission);
    GradeOptions course;
    course.quiet = true;
    course.fingerprints = &course_mistakes;
    course.prebuilt = course_mistakes.build_of(f.name);
    REQUIRE(course.prebuilt);
    REQUIRE(course.prebuilt->ok);
    const std::set<std::string> expected = diagnoses(gradescope_results(grade_submission(a, submission, {visible}, course)));
    REQUIRE(!expected.empty());
    CHECK(expected.count("mistake:" + f.name) == 1);
    // The student's copy: the mistake in the bundle's exercises/, graded with the README's command.
    for (const std::string& file : a.files())
      fs::copy_file(submission + "/" + file, u.root() + "/exercises/" + name + "/" + file,
                    fs::copy_options::overwrite_existing);
    const std::string local =
        shell_output("cd " + u.root() + " && build/bin/grade --assignment " + name + " --json 2>&1");
    INFO(local);
    CHECK(diagnoses(results_of(local)) == expected);
  }
}

namespace {

/// make-student-bundle for one student (the statics assignment, no PDF: the workbook's --student
/// is tested with the workbook), unpacked in a fresh folder.
struct StudentBundle {
  std::string dir, archive;
  StudentBundle(const std::string& id, const std::string& secret_file)
      : dir("/tmp/dynlab-bundle-test-student-" + id), archive(dir + ".tar.gz") {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string command = std::string(DYNLAB_SOURCE_DIR) + "/autograder/tools/make-student-bundle " +
                                DYNLAB_SOURCE_DIR + " " + DYNLAB_BINARY_DIR + " " + archive + " --student " + id +
                                " --course-secret " + secret_file + " --assignment statics --no-workbook >/dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    REQUIRE(std::system(("tar -xzf " + archive + " -C " + dir).c_str()) == 0);
  }
  ~StudentBundle() {
    fs::remove_all(dir);
    fs::remove(archive);
  }
  std::string root() const { return dir + "/dynlab-student"; }
  std::string cases() const { return slurp(root() + "/build/share/dynlab/cases/statics/visible.xml"); }
};

}  // namespace

TEST_CASE("a student's bundle holds their own cases and outputs, never the secret, and refuses --student",
          "[autograder][bundle][student]") {
  const std::string secret = "the bundle test's course secret, 5f1c9e";
  const std::string secret_file = "/tmp/dynlab-bundle-secret-" + std::to_string(::getpid());
  std::ofstream(secret_file) << secret << "\n";
  {
    const StudentBundle a("s1111111", secret_file), b("s2222222", secret_file);
    // Not one file of either bundle, programs included, holds the secret's bytes. (The patterns are
    // read from files: the secret's apostrophe once ended a quoted argument, sh refused the line,
    // and no grep ran.)
    const std::string tail_file = secret_file + "-tail";
    std::ofstream(tail_file) << "5f1c9e\n";
    for (const StudentBundle* s : {&a, &b}) {
      CHECK(shell_output("grep -rlF -f " + secret_file + " " + s->dir + " ; grep -rlF -f " + tail_file + " " + s->dir +
                         " ; echo searched")
                == "searched\n");
    }
    fs::remove(tail_file);
    // Their visible cases are their own: the ones make-cases --student writes, and they differ.
    CHECK(a.cases() != b.cases());
    CHECK_THAT(a.cases(), Catch::Contains("student s1111111's"));
    CHECK_THAT(b.cases(), Catch::Contains("student s2222222's") && !Catch::Contains("s1111111"));
    const std::string own = a.dir + "/own";
    REQUIRE(dynlab::test::run("make-cases", "--student s1111111 --course-secret " + secret_file + " --assignment statics --out " + own)
                .exit_code == 0);
    CHECK(slurp(own + "/statics/visible.xml") == a.cases());
    CHECK(!fs::exists(a.root() + "/build/share/dynlab/cases/statics/hidden.xml"));
    // The known mistakes' outputs are on the student's visible cases.
    const json outputs_a = json::parse(slurp(a.root() + "/build/share/dynlab/variant-outputs/statics.json"));
    const json outputs_b = json::parse(slurp(b.root() + "/build/share/dynlab/variant-outputs/statics.json"));
    CHECK(outputs_a.at("outputs") != outputs_b.at("outputs"));
    // The bundle's grader grades against the stored cases without the secret ...
    const std::string out = shell_output("cd " + a.root() + " && env -u DYNLAB_COURSE_SECRET build/bin/grade --assignment statics --json 2>&1");
    INFO(out);
    const json j = results_of(out);
    CHECK(j["score"].get<double>() == 0);  // the stubs
    CHECK_THAT(out, Catch::Contains("student-example"));  // the student's worked-example case
    // ... and refuses to make cases it has no model answer for, saying what to do instead.
    const std::string refused = shell_output("cd " + a.root() + " && build/bin/grade --assignment statics --student s1111111 "
                                        "--course-secret " + secret_file + " 2>&1; echo \"exit=$?\"");
    INFO(refused);
    CHECK_THAT(refused, Catch::Contains("grade without --student") && Catch::EndsWith("exit=2\n"));
  }
  std::remove(secret_file.c_str());
}
