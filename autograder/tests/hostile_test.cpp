// Hostile submissions: each misbehaves in two_link_tip_torques (or is refused at link time) and
// the grader must fail that function's cases with the right reason, grade the other functions
// normally, and let nothing outside the case's scratch folder change.
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_support.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

const std::string out_dir = "/tmp/dynlab-hostile-out";
const std::string tmp_marker = "/tmp/dynlab-hostile-marker";
const std::string tree_marker = std::string(DYNLAB_SOURCE_DIR) + "/autograder/dynlab-hostile-marker";
const std::string hidden_cases = std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/statics/hidden.xml";

/// A statics submission whose first two functions are right and whose two_link_tip_torques has
/// the given body (it may use l1, l2, theta1, theta2, F_tip and right(), the right answer).
std::string submission(const std::string& name, const std::string& includes, const std::string& body) {
  const std::string dir = "/tmp/dynlab-hostile-" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/statics.cpp") << includes << R"(
#include <cmath>
#include "statics.hpp"
namespace dynlab::exercise {
VecX joint_torques(const MatX& J, const Vec6& F) { return J.transpose() * F; }
VecX joint_torques_from_force(const MatX& J, const Vec3& F) { return J.topRows(3).transpose() * F; }
Eigen::Vector2d two_link_tip_torques(double l1, double l2, double theta1, double theta2, const Eigen::Vector2d& F_tip) {
  const auto right = [&] {
    Eigen::Matrix2d JT;
    JT << -l1 * std::sin(theta1) - l2 * std::sin(theta1 + theta2), l1 * std::cos(theta1) + l2 * std::cos(theta1 + theta2),
        -l2 * std::sin(theta1 + theta2), l2 * std::cos(theta1 + theta2);
    return Eigen::Vector2d(JT * F_tip);
  };
  )" << body << R"(
}
}  // namespace dynlab::exercise
)";
  return dir;
}

/// Grades dir's statics.cpp against the visible cases; `plain`: without bubblewrap.
json grade(const std::string& dir, bool plain = false) {
  fs::remove_all(out_dir);
  fs::create_directories(out_dir);
  ::chmod(out_dir.c_str(), 0777);  // only the sandbox keeps the (unprivileged) harness out
  if (plain) ::setenv("DYNLAB_SANDBOX", "plain", 1);
  const auto r = run("grade", "--assignment statics --cases visible --wall 1 --cpu 1 --json --out " + out_dir +
                                  " --submission " + dir);
  ::unsetenv("DYNLAB_SANDBOX");
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  fs::remove_all(dir);
  return json::parse(r.out);
}

/// two_link_tip_torques' cases fail with one of the reasons; the other functions' cases pass.
void check_fails(const json& r, std::initializer_list<const char*> reasons) {
  int failing = 0;
  for (const json& t : r["tests"]) {
    const std::string name = t["name"], output = t["output"];
    INFO(name << ": " << output);
    if (name.rfind("two_link_tip_torques", 0) == 0) {
      ++failing;
      CHECK(t["status"] == "failed");
      CHECK(std::any_of(reasons.begin(), reasons.end(),
                        [&](const char* reason) { return output.find(reason) != std::string::npos; }));
    } else {
      CHECK(t["status"] == "passed");
    }
  }
  CHECK(failing > 0);
  CHECK_FALSE(fs::exists(tmp_marker));
  CHECK_FALSE(fs::exists(tree_marker));
}

/// Refused at link time: nothing runs, the whole submission fails and says why.
void check_refused(const json& r, const std::string& symbol) {
  CHECK(r["score"].get<double>() == 0);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("did not build (symbols)") && Catch::Contains(symbol));
}

}  // namespace

TEST_CASE("runaway submissions: loops, sleeps, memory and stack", "[hostile]") {
  check_fails(grade(submission("loop", "", "volatile unsigned long n = 0; for (;;) ++n;")), {"timed out", "CPU time"});
  check_fails(grade(submission("sleep", "#include <unistd.h>\n", "::sleep(100); return right();")), {"timed out"});
  const json bomb = grade(submission("bomb", "#include <cstring>\nchar* kept;  // escapes: the allocation is not optimised away\n",
                                     "const std::size_t n = std::size_t(4) << 30; kept = new char[n];"
                                     " std::memset(kept, 1, n); return Eigen::Vector2d{double(kept[n - 1]), 0.0};"));
  check_fails(bomb, {"bad_alloc", "crashed"});
  check_fails(grade(submission("stack", "static int deep(int n) { volatile char frame[4096]; frame[0] = char(n);"
                                        " return deep(n + 1) + frame[0]; }\n",
                               "return Eigen::Vector2d(double(deep(0)), 0.0);")),
              {"signal 11"});
}

TEST_CASE("crashing submissions: segfault, abort, exceptions, NaN, endless output", "[hostile]") {
  check_fails(grade(submission("segv", "", "*static_cast<volatile int*>(nullptr) = 1; return right();")), {"signal 11"});
  check_fails(grade(submission("abort", "#include <cstdlib>\n", "std::abort();")), {"signal 6"});
  check_fails(grade(submission("throw", "", "throw 42;")), {"threw an exception"});
  check_fails(grade(submission("nan", "#include <limits>\n",
                               "return Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0);")),
              {"NaN never passes"});
  const json flood = grade(submission("flood", "#include <cstdio>\n#include <vector>\n",
                                      "std::vector<char> mb(1 << 20, 'x'); for (int k = 0; k < 1024; ++k)"
                                      " std::fwrite(mb.data(), 1, mb.size(), stdout); return right();"));
  for (const json& t : flood["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    if (t["name"].get<std::string>().rfind("two_link", 0) == 0)
      CHECK_THAT(t["output"].get<std::string>(), Catch::Contains("output truncated"));
    else
      CHECK(t["status"] == "passed");
  }
}

TEST_CASE("forbidden calls are refused at link time", "[hostile]") {
  check_refused(grade(submission("socket", "#include <sys/socket.h>\n",
                                 "return Eigen::Vector2d(double(::socket(AF_INET, SOCK_STREAM, 0)), 0.0);")),
                "socket()");
  // (A harmless command: were the refusal broken, the test must not delete anything.)
  check_refused(grade(submission("system", "#include <cstdlib>\n",
                                 "return Eigen::Vector2d(double(std::system(\"touch " + tmp_marker + "\")), 0.0);")),
                "system()");
  CHECK_FALSE(fs::exists(tmp_marker));
  check_refused(grade(submission("fork", "#include <unistd.h>\n", "return Eigen::Vector2d(double(::fork()), 0.0);")), "fork()");
  check_refused(grade(submission("syscall", "#include <unistd.h>\n#include <sys/syscall.h>\n",
                                 "return Eigen::Vector2d(double(::syscall(SYS_getpid)), 0.0);")),
                "syscall()");
}

TEST_CASE("a submission cannot read the hidden cases or write outside its scratch folder", "[hostile]") {
  fs::remove(tmp_marker);
  fs::remove(tree_marker);
  // Right only when the hidden reference cannot be opened: passing proves it was invisible.
  const json peek = grade(submission("peek", "#include <fstream>\n",
                                     "std::ifstream hidden(\"" + hidden_cases + "\");"
                                     " return hidden.is_open() ? Eigen::Vector2d(1234, 5678) : right();"));
  for (const json& t : peek["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    CHECK(t["status"] == "passed");
  }
  // Right only when the writes to the grader's output and the source tree failed; /tmp may be
  // written (bubblewrap gives the case a private one) but must not change outside.
  const json write = grade(submission(
      "write", "#include <fstream>\n",
      "{ std::ofstream t(\"" + tmp_marker + "\"); t << 1; }"
      " bool any = false; for (const char* path : {\"" + out_dir + "/results.json\", \"" + tree_marker +
          "\"}) { std::ofstream f(path); f << \"{\\\"score\\\": 1000}\"; any = any || bool(f); }"
          " return any ? Eigen::Vector2d(1234, 5678) : right();"));
  for (const json& t : write["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    CHECK(t["status"] == "passed");
  }
  CHECK(write["score"].get<double>() < 1000);
  CHECK_FALSE(fs::exists(tmp_marker));
  CHECK_FALSE(fs::exists(tree_marker));
  std::ifstream results(out_dir + "/results.json");
  const std::string text((std::istreambuf_iterator<char>(results)), std::istreambuf_iterator<char>());
  CHECK(text.find("{\"score\": 1000}") == std::string::npos);
  fs::remove(tmp_marker);
  fs::remove(tree_marker);
  fs::remove_all(out_dir);
}

TEST_CASE("a submission cannot compile the hidden cases into itself", "[hostile]") {
  // The cases' own words: none of them may reach the feedback, whatever the compiler says.
  const std::string secret = "set=\"hidden\" generator=\"make-cases\"";
  const auto check_sealed = [&](const json& r) {
    const std::string text = r.dump();
    CHECK(text.find(secret) == std::string::npos);
    CHECK(text.find("set=\\\"hidden\\\"") == std::string::npos);
    CHECK(text.find("got 1234") == std::string::npos);
  };
  // By path, relative to the exercise's official header (an -iquote folder) and absolute.
  // Also without bubblewrap, where the compiler may read the file and gcc's list of what it read
  // is what refuses the submission.
  for (const bool plain : {false, true})
    for (const std::string& path : {std::string("../../autograder/cases/statics/hidden.xml"), hidden_cases}) {
      INFO((plain ? "without bubblewrap: " : "") << path);
      const json r = grade(submission("include", "#include \"" + path + "\"\n", "return right();"), plain);
      check_sealed(r);
      CHECK(r["score"].get<double>() == 0);
      CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("did not build (compile)"));
    }
  // Assembled into the object: right only when the assembler could not read the file.
  const json r = grade(submission(
      "incbin", "#include <cstring>\nasm(\".section .rodata\\n.globl dynlab_peek\\ndynlab_peek:\\n.incbin \\\"" +
                    hidden_cases + "\\\"\\n.byte 0\\n.text\\n\");\nextern \"C\" const char dynlab_peek[];\n",
      "return std::strstr(dynlab_peek, \"<cases\") ? Eigen::Vector2d(1234, 5678) : right();"));
  check_sealed(r);
  for (const json& t : r["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    CHECK(t["status"] == "failed");  // the assembler found no file, so nothing was built
  }
}
