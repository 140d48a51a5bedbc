#include "dynlab/ethics/session.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "dynlab/ethics/reflection.hpp"
#include "support.hpp"
#include "test_paths.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

namespace fs = std::filesystem;

const Scenario& handover() {
  return catalogue().scenario("handover");
}

const char* safety_values = "300\n2\n493.4\nno\n";

std::string session(const std::string& path, const std::string& input,
                    const std::string& student = "") {
  std::istringstream in(input);
  std::ostringstream out;
  SessionOptions options{path, student, false};
  REQUIRE(run_session(catalogue(), handover(), options, in, out) == 0);
  return out.str();
}

Reflection saved(const std::string& path) {
  return parse_reflection(test::read(path), path, handover());
}

/// Starts the tool with a pipe on stdin; returns the pid and the write end.
std::pair<pid_t, int> start_tool(const std::string& args_path, const std::string& cwd) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fds[0], 0);
    ::close(fds[0]);
    ::close(fds[1]);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    if (::chdir(cwd.c_str()) != 0) ::_exit(127);
    const std::string tool = std::string(DYNLAB_BINARY_DIR) + "/bin/ethics-reflection";
    ::execl(tool.c_str(), tool.c_str(), "--scenario", "handover", "--session", args_path.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[0]);
  return {pid, fds[1]};
}

void send(int fd, const std::string& text) {
  REQUIRE(::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
}

/// Waits until the file at path contains `needle` (at most 10 s).
bool wait_for(const std::string& path, const std::string& needle) {
  for (int i = 0; i < 1000; ++i) {
    if (test::read(path).find(needle) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_CASE("a session that ends early resumes where it stopped and finishes", "[session]") {
  const std::string dir = test::scratch_dir();
  const std::string path = dir + "/reflections/handover.md";  // the folder is created
  // First run: the safety values and two answers (one over two paragraphs), then the input ends.
  std::string out = session(path,
                            std::string(safety_values) +
                                "The assembler carries the risk.\n\nA second paragraph.\n.\n"
                                "No: 300 N is above the chest threshold.\n.\n",
                            "Ada");
  CHECK(out.find("Scenario handover: Handing a 10 kg part to a worker") != std::string::npos);
  CHECK(out.find("Safety value 1 of 4") != std::string::npos);
  CHECK(out.find("Question 1 of 4") != std::string::npos);
  CHECK(out.find("Question 2 of 4") != std::string::npos);
  CHECK(out.find("Question 3 of 4") != std::string::npos);  // asked, then the input ended
  CHECK(out.find("2 of 4 questions answered") != std::string::npos);
  Reflection r = saved(path);
  CHECK(r.student == "Ada");
  CHECK(r.answers[0] == "The assembler carries the risk.\n\nA second paragraph.");
  CHECK(r.answers[1] == "No: 300 N is above the chest threshold.");
  CHECK(r.safety.at("strongest") == "493.4");
  CHECK_FALSE(r.answered(2));

  // Second run: it says where it resumes, asks question 3 next and finishes.
  out = session(path, "Answer three.\n.\nAnswer four.\n.\n");
  CHECK(out.find("resumed: 2 of 4 questions answered, 4 of 4 safety values") != std::string::npos);
  CHECK(out.find("Question 1 of 4") == std::string::npos);
  CHECK(out.find("Safety value") == std::string::npos);
  CHECK(out.find("Question 3 of 4") != std::string::npos);
  CHECK(out.find("All questions answered.") != std::string::npos);
  r = saved(path);
  CHECK(r.answered_count() == 4);
  CHECK(r.student == "Ada");  // kept without --student
  CHECK(r.answers[3] == "Answer four.");
}

TEST_CASE("a previous answer can be edited, and an empty edit keeps it", "[session]") {
  const std::string path = test::scratch_dir() + "/s.md";
  session(path, std::string(safety_values) +
                    "First answer.\n.\n:edit 1\nBetter first answer.\n"
                    "Over two lines.\n.\nSecond answer.\n.\n");
  Reflection r = saved(path);
  CHECK(r.answers[0] == "Better first answer.\nOver two lines.");
  CHECK(r.answers[1] == "Second answer.");
  // An edit ended at once, or cancelled, changes nothing; :edit safety changes a value.
  const std::string out =
      session(path,
              ":edit 2\n.\n:edit 1\nhalf typed\n:cancel\n:edit safety\n\n3\n\n\n"
              "Three.\n.\n:show\n:quit\n");
  CHECK(out.find("(unchanged)") != std::string::npos);
  r = saved(path);
  CHECK(r.answers[0] == "Better first answer.\nOver two lines.");
  CHECK(r.answers[1] == "Second answer.");
  CHECK(r.safety.at("limiting_joint") == "3");
  CHECK(r.safety.at("force_along") == "300");
  CHECK(r.answers[2] == "Three.");
  CHECK(out.find("Your answers") != std::string::npos);
  CHECK(out.find("There is no question") == std::string::npos);
  // Out-of-range edits and unknown commands are explained, nothing changes.
  const std::string before = test::read(path);
  const std::string out2 = session(path, ":edit 9\n:frobnicate\n::literal colon line\n.\n:quit\n");
  CHECK(out2.find("There is no question 9") != std::string::npos);
  CHECK(out2.find("Unknown command") != std::string::npos);
  CHECK(saved(path).answers[3] == ":literal colon line");
  CHECK(saved(path).answers[0] == parse_reflection(before, path, handover()).answers[0]);
}

TEST_CASE("a killed session loses nothing already typed", "[session]") {
  const std::string dir = test::scratch_dir();
  const std::string path = dir + "/killed.md";
  auto [pid, fd] = start_tool(path, dir);
  send(fd, std::string(safety_values) + "Answer one.\n.\nAnswer two.\n.\nHalf of answer three,\n");
  // The lines of an answer being typed go to the journal (one short write each), not into a
  // rewrite of the whole file.
  const bool got = wait_for(path + ".journal", "Half of answer three,");
  ::kill(pid, SIGKILL);
  ::close(fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(got);
  Reflection r = saved(path);
  CHECK(r.answers[0] == "Answer one.");
  CHECK(r.answers[1] == "Answer two.");
  CHECK_FALSE(r.answered(2));  // in the journal only
  // Resuming continues the unfinished answer.
  const test::Run run = test::run_tool("--scenario handover --session " + test::quote(path),
                                       "and its end.\n.\nFour.\n.\n", dir);
  CHECK(run.exit_code == 0);
  CHECK(run.out.find("continuing your unfinished answer") != std::string::npos);
  r = saved(path);
  CHECK(r.answers[2] == "Half of answer three,\nand its end.");
  CHECK_FALSE(r.unfinished[2]);
  CHECK(r.answered_count() == 4);
  // No temporary files are left beside the session.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.path().filename().string().rfind("killed.md", 0) == 0;
  CHECK(files == 1);
}

TEST_CASE("a session never overwrites a file it cannot read or that changed under it",
          "[session][errors]") {
  const std::string dir = test::scratch_dir();
  SECTION("a broken session file is refused and left as it is") {
    const std::string path = dir + "/broken.md";
    const std::string broken = "scenario: handover\n## Q1: x\nsome answer\n";  // headings missing
    test::write(path, broken);
    std::istringstream in("300\n");
    std::ostringstream out;
    CHECK_THROWS_AS(run_session(catalogue(), handover(), SessionOptions{path, "", false}, in, out),
                    ReflectionError);
    CHECK(test::read(path) == broken);
    const test::Run run =
        test::run_tool("--scenario handover --session " + test::quote(path), "300\n");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("missing heading") != std::string::npos);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
    CHECK(test::read(path) == broken);
  }
  SECTION("a non-UTF-8 session file") {
    const std::string path = dir + "/latin1.md";
    const std::string latin1 = "scenario: handover\n\nQ1: caf\xE9\n";
    test::write(path, latin1);
    const test::Run run =
        test::run_tool("--scenario handover --session " + test::quote(path), "x\n");
    CHECK(run.exit_code == 2);
    CHECK(run.err.find("not valid UTF-8") != std::string::npos);
    CHECK(test::read(path) == latin1);
  }
  SECTION("a file changed by another program during the session is left alone") {
    const std::string path = dir + "/shared.md";
    test::write(path + ".recovered", "an earlier rescue\n");  // never replaced by a later one
    auto [pid, fd] = start_tool(path, dir);
    send(fd, "300\n");
    REQUIRE(wait_for(path, "force along u [N]: 300"));
    const std::string theirs = render_template(catalogue(), handover()) + "\nTheir edit.\n";
    test::write(path, theirs);
    send(fd, "2\n");
    ::close(fd);
    int status = 0;
    ::waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK(test::read(path) == theirs);
    CHECK(test::read(path + ".recovered") == "an earlier rescue\n");
    const Reflection rescued = saved(path + ".recovered.2");
    CHECK(rescued.safety.at("force_along") == "300");
    CHECK(rescued.safety.at("limiting_joint") == "2");
  }
  SECTION("a file edited by hand is normalised only after keeping the original") {
    const std::string path = dir + "/hand.md";
    std::string t = render_template(catalogue(), handover());
    t += "\n<!-- my own note -->\n";
    test::write(path, t);
    session(path, "300\n:quit\n");
    CHECK(test::read(path + ".orig") == t);
    CHECK(saved(path).safety.at("force_along") == "300");
  }
}

TEST_CASE("a line that is not text is refused at the prompt and the session goes on", "[session][errors]") {
  const std::string path = test::scratch_dir() + "/binary.md";
  const std::string binary = std::string("\x00\x01\xff\xfe", 4) + "\n";
  const std::string out =
      session(path, binary + "300\n" + "\x1b[31mred\n" + "2\n493.4\nno\n" + "caf\xE9\n" + "Answer one.\n" +
                        std::string(70 * 1024, 'x') + "\n.\n:quit\n");
  CHECK(out.find("(that line is not UTF-8 text (binary input?); it was not kept") != std::string::npos);
  CHECK(out.find("(that line holds control characters") != std::string::npos);
  CHECK(out.find("(that line is longer than 64 KiB") != std::string::npos);
  // The file is one the tool reads back, holding only what was text.
  const Reflection r = saved(path);
  CHECK(r.safety.at("force_along") == "300");
  CHECK(r.safety.at("limiting_joint") == "2");
  CHECK(r.answers[0] == "Answer one.");
  const test::Run again = test::run_tool("--answers " + test::quote(path));
  CHECK(again.exit_code == 0);
}

TEST_CASE("a second session on the same file is refused while the first holds it", "[session][errors]") {
  const std::string dir = test::scratch_dir();
  const std::string path = dir + "/one.md";
  auto [pid, fd] = start_tool(path, dir);
  send(fd, "300\n");
  REQUIRE(wait_for(path, "force along u [N]: 300"));
  const test::Run second = test::run_tool("--scenario handover --session " + test::quote(path), "7\n", dir);
  CHECK(second.exit_code == 2);
  CHECK(std::count(second.err.begin(), second.err.end(), '\n') == 1);
  CHECK(second.err.find("is open in another ethics-reflection session") != std::string::npos);
  send(fd, "2\n:quit\n");
  ::close(fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(saved(path).safety.at("force_along") == "300");  // the second session wrote nothing
  CHECK(saved(path).safety.at("limiting_joint") == "2");
  // Once the first has ended, the file is free again, and no lock file is left.
  CHECK(test::run_tool("--scenario handover --session " + test::quote(path), ":quit\n", dir).exit_code == 0);
  CHECK_FALSE(fs::exists(dir + "/.one.md.lock"));
}

TEST_CASE("a 10,000-line answer is kept whole, and journaled rather than rewritten per line", "[session]") {
  const std::string path = test::scratch_dir() + "/long.md";
  std::string lines;
  for (int k = 1; k <= 10000; ++k) lines += "line " + std::to_string(k) + "\n";
  session(path, std::string(safety_values) + lines + ":quit\n");  // ended unfinished: saved at :quit
  Reflection r = saved(path);
  CHECK(r.unfinished[0]);
  CHECK(std::count(r.answers[0].begin(), r.answers[0].end(), '\n') == 9999);
  CHECK_FALSE(fs::exists(path + ".journal"));  // folded into the file
  session(path, "line 10001\n.\n:quit\n");
  r = saved(path);
  CHECK_FALSE(r.unfinished[0]);
  CHECK(r.answers[0].substr(r.answers[0].size() - 21) == "line 10000\nline 10001");
}
