// Hostile students in a class: links instead of files, zips that lie or explode, a student who
// hogs threads beside two honest ones, a batch stopped with SIGTERM, a folder named like a
// spreadsheet formula, and a submission that loops in every case. The honest students must be
// graded exactly as alone, and nothing may be left behind.
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "dynlab/grader/fingerprints.hpp"
#include "hostile_support.hpp"
#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

const std::string source = DYNLAB_SOURCE_DIR;
const std::string solution = source + "/solutions/statics/statics.cpp";
// The known mistakes' outputs on the visible cases, as the build wrote them (grade
// --write-variant-outputs): a batch given them builds no variant before it forks its graders, where
// what a test proves is not the diagnosis (batch_test.cpp's first batch builds them).
const std::string known = " --variant-outputs " + std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/statics.visible.json";

fs::path fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("dynlab-hostile-batch-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Grades a folder holding statics.cpp (as given: file, link, FIFO, device) with the given limits.
json grade_folder(const fs::path& dir, const fs::path& out) {
  const auto r = run("grade", "--assignment statics --cases all --wall 1 --cpu 1 --json --out " + out.string() +
                                  " --submission " + dir.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

/// The gradebook's rows by student: every field after the name.
std::map<std::string, std::vector<std::string>> gradebook(const fs::path& out) {
  std::ifstream in(out / "gradebook.csv");
  std::map<std::string, std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream fs_line(line);
    for (std::string f; std::getline(fs_line, f, ',');) fields.push_back(f);
    if (fields.empty()) continue;
    const std::string name = fields.front();
    fields.erase(fields.begin());
    CHECK(rows.count(name) == 0);  // no duplicated row
    rows[name] = fields;
  }
  return rows;
}

void add_student(const fs::path& cls, const std::string& name, const std::string& file) {
  fs::create_directories(cls / name);
  fs::copy_file(file, cls / name / "statics.cpp");
}

}  // namespace

TEST_CASE("a submission's links, devices and FIFOs are refused, never followed", "[hostile]") {
  const fs::path dir = fresh("links"), out = fresh("links-out");
  // The model answer through a link: would score full marks if followed.
  fs::create_symlink(solution, dir / "statics.cpp");
  json r = grade_folder(dir, out);
  CHECK(r["score"].get<double>() == 0);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("symbolic link"));
  // A secret of the machine's: its first line must appear nowhere.
  fs::remove(dir / "statics.cpp");
  fs::create_symlink("/etc/shadow", dir / "statics.cpp");
  const std::string shadow = slurp("/etc/shadow");
  const std::string first_line = shadow.substr(0, shadow.find('\n'));
  r = grade_folder(dir, out);
  CHECK(r["score"].get<double>() == 0);
  REQUIRE_FALSE(first_line.empty());
  CHECK(r.dump().find(first_line) == std::string::npos);
  CHECK(slurp(out / "report.html").find(first_line) == std::string::npos);
  // A FIFO (would block a reader) and a device.
  fs::remove(dir / "statics.cpp");
  REQUIRE(::mkfifo((dir / "statics.cpp").c_str(), 0644) == 0);
  r = grade_folder(dir, out);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("a FIFO"));
  fs::remove(dir / "statics.cpp");
  REQUIRE(::mknod((dir / "statics.cpp").c_str(), S_IFCHR | 0644, makedev(1, 3)) == 0);  // /dev/null's numbers
  r = grade_folder(dir, out);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("a device"));
  // A linked subfolder is not searched: the file is "missing".
  fs::remove(dir / "statics.cpp");
  fs::create_directory_symlink(source + "/solutions/statics", dir / "upload");
  r = grade_folder(dir, out);
  CHECK(r["score"].get<double>() == 0);
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST_CASE("a class with linked students, lying zips and zip bombs", "[hostile]") {
  const fs::path cls = fresh("zips"), work = fresh("zips-src"), out = fresh("zips-out");
  add_student(cls, "alice", solution);
  fs::create_directory_symlink(source + "/solutions/statics", cls / "linked");  // a student that is a link
  const auto zip = [&](const std::string& student, const std::string& options, const std::string& files) {
    const std::string cmd = "cd " + work.string() + " && /usr/bin/zip -q " + options + " " +
                            (cls / (student + ".zip")).string() + " " + files;
    REQUIRE(std::system(cmd.c_str()) == 0);
  };
  fs::create_symlink(solution, work / "statics.cpp");
  zip("mallory", "--symlinks", "statics.cpp");  // the entry is a link to the model answer
  fs::remove(work / "statics.cpp");
  fs::create_directories(work / "big");
  {  // one entry over the per-file cap, compressed to a few kB
    std::ofstream big(work / "big" / "statics.cpp");
    big << std::string(std::size_t(3) << 20, ' ');
  }
  zip("bomb", "-r", "big");
  fs::create_directories(work / "many");
  for (int k = 0; k < 260; ++k) std::ofstream(work / "many" / ("f" + std::to_string(k) + ".txt")) << k;
  zip("many", "-r", "many");
  fs::create_directories(work / "total");
  for (int k = 0; k < 20; ++k) std::ofstream(work / "total" / ("part" + std::to_string(k))) << std::string(1000000, '0');
  zip("total", "-r", "total");
  const auto start = std::chrono::steady_clock::now();
  const auto r = run("grade", "--batch " + cls.string() + " --assignment statics --cases visible --wall 1 --out " +
                                  out.string() + " --jobs 2" + known);
  INFO(r.out << r.err);
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(60));
  CHECK(r.exit_code == 1);  // some students could not be graded
  auto rows = gradebook(out);
  REQUIRE(rows.size() == 6);
  CHECK(rows["alice"].back() == "all passed");
  for (const char* s : {"linked", "mallory", "bomb", "many", "total"}) {
    INFO(s);
    CHECK(rows[s].back() == "error");
  }
  CHECK_THAT(slurp(out / "linked" / "error.txt"), Catch::Contains("symbolic link"));
  CHECK_THAT(slurp(out / "mallory" / "error.txt"), Catch::Contains("link"));
  CHECK_THAT(slurp(out / "bomb" / "error.txt"), Catch::Contains("too large"));
  CHECK_THAT(slurp(out / "many" / "error.txt"), Catch::Contains("more than 200 entries"));
  CHECK_THAT(slurp(out / "total" / "error.txt"), Catch::Contains("too large"));
  fs::remove_all(cls);
  fs::remove_all(work);
  fs::remove_all(out);
}

TEST_CASE("a student's threads do not starve the students graded beside them", "[hostile][waits]") {
  for (const std::string mode : {"", "plain"}) {
    INFO("sandbox mode '" << mode << "'");
    const fs::path cls = fresh("hog"), out = fresh("hog-out");
    add_student(cls, "alice", solution);
    add_student(cls, "zoe", solution);
    // As many sleeping threads as the process limit allows, in every case of every function.
    const std::string hog = dynlab::test::statics_submission(
        "hog", "#include <thread>\n#include <vector>\n#include <chrono>\n",
        "static std::vector<std::thread> t; try { for (int k = 0; k < 2000; ++k) t.emplace_back([] {"
        " std::this_thread::sleep_for(std::chrono::seconds(100)); }); } catch (...) {}"
        " std::this_thread::sleep_for(std::chrono::seconds(100)); return right();");
    fs::create_directories(cls / "mallory");
    fs::copy_file(hog + "/statics.cpp", cls / "mallory" / "statics.cpp");
    fs::remove_all(hog);
    if (!mode.empty()) ::setenv("DYNLAB_SANDBOX", mode.c_str(), 1);
    const auto r = run("grade", "--batch " + cls.string() + " --assignment statics --cases all --wall 3 --out " +
                                    out.string() + " --jobs 2" + known);
    ::unsetenv("DYNLAB_SANDBOX");
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    auto rows = gradebook(out);
    CHECK(rows["alice"].back() == "all passed");
    CHECK(rows["zoe"].back() == "all passed");
    CHECK(rows["mallory"].back() != "all passed");
    fs::remove_all(cls);
    fs::remove_all(out);
  }
}

TEST_CASE("limits that make no sense are refused", "[hostile]") {
  for (const char* bad : {"--cpu=-1", "--cpu=nan", "--cpu=1e300", "--wall=0", "--wall=-5", "--wall=inf",
                          "--budget=0", "--cpu=abc"}) {
    INFO(bad);
    const auto r = run("grade", std::string("--assignment statics --solution --quiet ") + bad);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("seconds"));
  }
}

TEST_CASE("a looping submission costs seconds, and keeps the credit of what works", "[hostile]") {
  const json r = dynlab::test::grade_statics(
      dynlab::test::statics_submission("loop-all", "", "volatile unsigned long n = 0; for (;;) ++n;"), "",
      "--cases all --wall 3 --cpu 3");
  int timed_out = 0, not_run = 0;
  for (const json& t : r["tests"]) {
    const std::string name = t["name"], output = t["output"];
    INFO(name << ": " << output);
    if (name.rfind("two_link_tip_torques", 0) != 0) {
      CHECK(t["status"] == "passed");
      continue;
    }
    if (output.find("not run: earlier cases of this function timed out") != std::string::npos)
      ++not_run;
    else
      timed_out += output.find("CPU time") != std::string::npos || output.find("timed out") != std::string::npos;
  }
  CHECK(timed_out == 1);  // the case server stops a function at its first timeout (issue 20)
  CHECK(not_run >= 1);
  // A budget smaller than the build: nothing runs, and the report says why.
  const json spent = dynlab::test::grade_statics(dynlab::test::statics_submission("budget", "", "return right();"),
                                                 "", "--cases visible --budget 0.01");
  for (const json& t : spent["tests"])
    CHECK_THAT(t["output"].get<std::string>(), Catch::Contains("time budget"));
}

TEST_CASE("SIGTERM mid-batch stops every grading at once and leaves nothing behind", "[hostile]") {
  const fs::path cls = fresh("term"), out = fresh("term-out"), tmp = fresh("term-tmp");
  ::chmod(tmp.c_str(), 0755);
  add_student(cls, "alice", solution);
  add_student(cls, "=1+2", solution);  // a formula for a name
  for (const char* s : {"sleepy1", "sleepy2"}) {
    const std::string dir = dynlab::test::statics_submission(s, "#include <unistd.h>\n", "::sleep(100); return right();");
    add_student(cls, s, dir + "/statics.cpp");
    fs::remove_all(dir);
  }
  const auto& statics = dynlab::grader::find_assignment("statics");
  dynlab::grader::write_variant(statics, dynlab::grader::fingerprints(statics).front(), (cls / "gina").string());
  const std::string grade = std::string(DYNLAB_BINARY_DIR) + "/bin/grade";
  const std::string args = "--batch " + cls.string() + " --assignment statics --cases all --wall 20 --cpu 20 --out " +
                           out.string() + " --jobs 2 --quiet";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::setenv("TMPDIR", tmp.c_str(), 1);
    const std::string cmd = "exec " + grade + " " + args;
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until a sleeper's case is running (a case folder exists for more than a moment).
  const auto start = std::chrono::steady_clock::now();
  const auto cases_running = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tmp, ec))
      if (e.path().filename().string().rfind("dynlab-case", 0) == 0) return true;
    return false;
  };
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(90) &&
         !(cases_running() && fs::exists(out / "alice" / "results.json")))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto stop = std::chrono::steady_clock::now();
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(std::chrono::steady_clock::now() - stop < std::chrono::seconds(10));  // not the 20 s wall limit
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  // Nothing left: no scratch, unzip or fingerprint folder, and no process still running there.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(tmp)) left.push_back(e.path().filename().string());
  CHECK(left.empty());
  for (const auto& p : fs::directory_iterator("/proc")) {
    std::ifstream cmdline(p.path() / "cmdline");
    const std::string text((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    CHECK(text.find(tmp.string()) == std::string::npos);
  }
  // The rerun grades the rest: every student once. The first run built the known mistakes (their
  // folder is among what SIGTERM must remove); the rerun reads their outputs as the build wrote them.
  const auto r = run("grade", "--batch " + cls.string() + " --assignment statics --cases all --wall 1 --cpu 1 --out " +
                                  out.string() + " --jobs 2" + known);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const auto rows = gradebook(out);
  CHECK(rows.size() == 5);
  // The formula is defused for spreadsheets.
  CHECK(rows.count("'=1+2") == 1);
  CHECK(slurp(out / "gradebook.csv").find("\n=1+2") == std::string::npos);
  fs::remove_all(cls);
  fs::remove_all(out);
  fs::remove_all(tmp);
}
