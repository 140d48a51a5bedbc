// grade --batch: a small class made from the samples (one as a .zip), the gradebook, resuming,
// --force, an interrupted run, and the class report.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "dynlab/grader/fingerprints.hpp"
#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;

namespace {

const std::string source = DYNLAB_SOURCE_DIR;
const std::string fast = " --assignment newton-euler --cases visible --wall 0.5";
// The known mistakes' outputs on the visible cases, written by the build (grade
// --write-variant-outputs): a run given them builds no variant. The first batch below builds them
// itself, once for the class; the runs that test resuming, --force and interruption read them.
const std::string known = " --variant-outputs " + std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/newton-euler.visible.json";

fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("dynlab-batch-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void add_student(const fs::path& cls, const std::string& student, const std::string& from) {
  fs::create_directories(cls / student);
  fs::copy_file(fs::path(from) / "newton_euler.cpp", cls / student / "newton_euler.cpp");
}

/// The class: the model answer, four samples, one sample as a .zip, and one known wrong variant.
fs::path make_class(const std::string& name) {
  const fs::path cls = fresh(name);
  const std::string samples = std::string(DYNLAB_BINARY_DIR) + "/samples/newton-euler/";
  add_student(cls, "alice", source + "/solutions/newton-euler");
  add_student(cls, "bob", samples + "typical-mistakes");
  add_student(cls, "carol", samples + "does-not-compile");
  add_student(cls, "dave", samples + "crashes");
  add_student(cls, "erin", samples + "loops-forever");
  const auto& a = dynlab::grader::find_assignment("newton-euler");
  for (const auto& f : dynlab::grader::fingerprints(a))
    if (f.name == "gravity-sign") dynlab::grader::write_variant(a, f, (cls / "gina").string());
  const std::string cmd = "cd " + samples + "calls-lib-rne && /usr/bin/zip -q " + (cls / "frank.zip").string() +
                          " newton_euler.cpp";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return cls;
}

std::map<std::string, std::vector<std::string>> gradebook(const fs::path& out) {
  std::ifstream in(out / "gradebook.csv");
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string f;
    for (std::istringstream s(line); std::getline(s, f, ',');) fields.push_back(f);
    if (!fields.empty()) rows[fields[0]] = fields;
  }
  return rows;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("grade --batch grades a class, resumes, and --force regrades", "[batch]") {
  const fs::path cls = make_class("class");
  const fs::path out = fresh("out");
  const std::string args = "--batch " + cls.string() + fast + " --out " + out.string();
  auto r = run("grade", args + " --jobs 2");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(count(r.out, "] ") == 7);  // one progress line per student (stdout is not a terminal)
  auto rows = gradebook(out);
  REQUIRE(rows.size() == 7);
  CHECK(std::stod(rows["alice"][1]) == Approx(std::stod(rows["alice"][2])).margin(0.01));
  CHECK(rows["alice"].back() == "all passed");
  CHECK(std::stod(rows["bob"][1]) < std::stod(rows["bob"][2]));
  CHECK(rows["carol"].back() == "did not build");
  CHECK(rows["frank"].back() == "did not build");  // the .zip: unpacked, then refused (lib's rne)
  CHECK(std::stod(rows["dave"][1]) < std::stod(rows["alice"][1]));
  for (const char* s : {"alice", "bob", "carol", "dave", "erin", "frank", "gina"}) {
    CHECK(fs::exists(out / s / "results.json"));
    CHECK(fs::exists(out / s / "report.html"));
  }
  // The variants, built once for the class before the students were forked, still name gina's mistake.
  std::ifstream gina(out / "gina" / "results.json");
  const std::string results((std::istreambuf_iterator<char>(gina)), std::istreambuf_iterator<char>());
  CHECK(count(results, "Likely mistake: ") >= 1);
  CHECK(count(results, "gravity") >= 1);
  CHECK(r.out.find("building the known mistakes") != std::string::npos);
  std::ifstream report(out / "class-report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  CHECK(count(html, "data:image/png;base64,") >= 2);  // the scores, the kinds of failure
  // Failures grouped by diagnosis, each with the students it names; scores beside every student.
  CHECK(html.find("<td>likely mistake: with gravity") != std::string::npos);
  CHECK(html.find("<td>crash</td>") != std::string::npos);
  CHECK(html.find("<td>timeout</td>") != std::string::npos);
  CHECK(html.find("<td>compile error (compile)</td>") != std::string::npos);
  CHECK(html.find("<a href=\"gina/report.html\">gina</a>") != std::string::npos);
  CHECK(html.find("outputs wrong") == std::string::npos);
  CHECK(html.find("<td>outward_pass: puma560-qn-rest</td><td><meter") != std::string::npos);  // bars named by test
  CHECK(count(html, " / 40.00</td>") == 7);

  r = run("grade", args + known);  // everything graded: all skipped
  CHECK(r.exit_code == 0);
  CHECK(count(r.out, "skipped (already graded)") == 7);

  fs::remove(out / "bob" / "results.json");
  r = run("grade", args + known);
  CHECK(count(r.out, "skipped (already graded)") == 6);
  CHECK(r.out.find("bob: ") != std::string::npos);
  CHECK(r.out.find("bob: skipped") == std::string::npos);
  CHECK(gradebook(out).size() == 7);
  fs::remove_all(cls);
  fs::remove_all(out);
}

TEST_CASE("grade --batch --force regrades, and an interrupted batch loses nothing", "[batch]") {
  const fs::path cls = fresh("small");
  const std::string samples = std::string(DYNLAB_BINARY_DIR) + "/samples/newton-euler/";
  add_student(cls, "a1", source + "/solutions/newton-euler");
  add_student(cls, "a2", samples + "typical-mistakes");
  add_student(cls, "a3", samples + "crashes");
  const fs::path out = fresh("small-out");
  const std::string grade = std::string(DYNLAB_BINARY_DIR) + "/bin/grade";
  const std::string args = "--batch " + cls.string() + fast + known + " --out " + out.string();

  // Start in the background, kill it once the first student is graded.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::setpgid(0, 0);
    const std::string cmd = "exec " + grade + " " + args + " --quiet";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (!(fs::exists(out / "a1" / "results.json") && fs::exists(out / "a1" / "report.html")) &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(fs::exists(out / "a1" / "results.json"));
  CHECK(fs::exists(out / "gradebook.csv"));  // whole, never half-written
  CHECK(gradebook(out).size() == 3);

  auto r = run("grade", args);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("a1: skipped (already graded)") != std::string::npos);
  CHECK(count(r.out, "] ") == 3);
  auto rows = gradebook(out);
  REQUIRE(rows.size() == 3);
  for (const auto& [student, row] : rows) CHECK(row.back() != "not graded");

  r = run("grade", args + " --force --jobs 2");
  CHECK(r.exit_code == 0);
  CHECK(count(r.out, "skipped") == 0);
  CHECK(r.out.find("3 graded") != std::string::npos);
  CHECK(r.out.find("building the known mistakes") == std::string::npos);  // --variant-outputs: none built
  std::ifstream a2(out / "a2" / "results.json");  // typical-mistakes: its gravity sign named from the file
  const std::string results((std::istreambuf_iterator<char>(a2)), std::istreambuf_iterator<char>());
  CHECK(count(results, "Likely mistake: ") >= 1);
  fs::remove_all(cls);
  fs::remove_all(out);
}

TEST_CASE("grade --batch refuses a .zip with .. or absolute paths", "[batch]") {
  const fs::path cls = fresh("evil");
  const fs::path work = fresh("evil-src");
  fs::create_directories(work / "sub");
  { std::ofstream(work / "newton_euler.cpp") << "int x;\n"; }
  const std::string cmd = "cd " + (work / "sub").string() + " && /usr/bin/zip -q " + (cls / "mallory.zip").string() +
                          " ../newton_euler.cpp";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const fs::path out = fresh("evil-out");
  const auto r = run("grade", "--batch " + cls.string() + fast + " --out " + out.string());
  CHECK(r.exit_code == 1);
  CHECK(r.out.find("..") != std::string::npos);
  CHECK(gradebook(out)["mallory"].back() == "error");
  fs::remove_all(cls);
  fs::remove_all(work);
  fs::remove_all(out);
}
