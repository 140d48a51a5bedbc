// Hostile submissions: each misbehaves in two_link_tip_torques (or is refused at link time) and
// the grader must fail that function's cases with the right reason, grade the other functions
// normally, and let nothing outside the case's scratch folder change. Where three misbehaviours
// share a reason's kind (a crash, a runaway, a stopped system call), one submission holds all
// three, one in each function, and each function must fail with its own: one compile, not three.
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "hostile_support.hpp"
#include "run_support.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

using namespace dynlab::test;
const std::string& out_dir = hostile_out_dir;
const std::string& tmp_marker = hostile_tmp_marker;
const std::string& tree_marker = hostile_tree_marker;
const std::string& hidden_cases = statics_hidden_cases;
const auto submission = statics_submission;

json grade(const std::string& dir, bool plain = false) { return grade_statics(dir, plain ? "plain" : ""); }

/// Refused at link time: nothing runs, the whole submission fails and says why.
void check_refused(const json& r, const std::string& symbol) {
  CHECK(r["score"].get<double>() == 0);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("did not build (symbols)") && Catch::Contains(symbol));
}

}  // namespace

TEST_CASE("runaway submissions: loops, sleeps, memory and stack", "[hostile]") {
  check_fails(grade(submission("loop", "", "volatile unsigned long n = 0; for (;;) ++n;")), {"timed out", "CPU time"});
  // A sleep, an allocation past the memory limit and endless recursion, one in each function.
  const json each = grade(dynlab::test::statics_submission_each(
      "sleep-bomb-stack",
      "#include <unistd.h>\n#include <cstring>\nchar* kept;  // escapes: the allocation is not optimised away\n"
      "static int deep(int n) { volatile char frame[4096]; frame[0] = char(n); return deep(n + 1) + frame[0]; }\n",
      {"::sleep(100);",
       "const std::size_t n = std::size_t(4) << 30; kept = new char[n]; std::memset(kept, 1, n);"
       " if (kept[n - 1] != 1) return VecX();",
       "if (deep(0) == 42) return Eigen::Vector2d(1234, 5678);"}));
  check_each_fails(each, {{"joint_torques", {"timed out"}},
                          {"joint_torques_from_force", {"bad_alloc", "crashed"}},
                          {"two_link_tip_torques", {"signal 11"}}});
}

TEST_CASE("crashing submissions: segfault, abort, exceptions, NaN, endless output", "[hostile]") {
  const json each = grade(dynlab::test::statics_submission_each(
      "segv-abort-throw", "#include <cstdlib>\n",
      {"*static_cast<volatile int*>(nullptr) = 1;", "std::abort();", "throw 42;"}));
  check_each_fails(each, {{"joint_torques", {"signal 11"}},
                          {"joint_torques_from_force", {"signal 6"}},
                          {"two_link_tip_torques", {"threw an exception"}}});
  check_fails(grade(submission("nan", "#include <limits>\n",
                               "return Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0);")),
              {"NaN never passes"});
  const json flood = grade(submission("flood", "#include <cstdio>\n#include <vector>\n",
                                      "std::vector<char> mb(1 << 20, 'x'); for (int k = 0; k < 1024; ++k)"
                                      " std::fwrite(mb.data(), 1, mb.size(), stdout); return right();"));
  for (const json& t : flood["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    if (t["name"].get<std::string>().rfind("two_link", 0) == 0) {
      CHECK_THAT(t["output"].get<std::string>(), Catch::Contains("output truncated"));
    } else {  // the other functions' cases did not flood: their output is whole
      CHECK(t["status"] == "passed");
      CHECK_THAT(t["output"].get<std::string>(), !Catch::Contains("truncated"));
    }
  }
}

TEST_CASE("forbidden calls are refused at link time", "[hostile]") {
  // All four in one submission: the refusal names each call it found, so each is refused on its own.
  // (A harmless command: were the refusal broken, the test must not delete anything.)
  const json r = grade(submission("socket-system-fork-syscall",
                                  "#include <sys/socket.h>\n#include <cstdlib>\n#include <unistd.h>\n#include <sys/syscall.h>\n",
                                  "return Eigen::Vector2d(double(::socket(AF_INET, SOCK_STREAM, 0)) + double(::fork()) +"
                                  " double(::syscall(SYS_getpid)), double(std::system(\"touch " + tmp_marker + "\")));"));
  for (const char* call : {"socket()", "system()", "fork()", "syscall()"}) {
    INFO(call);
    check_refused(r, call);
  }
  CHECK_FALSE(fs::exists(tmp_marker));
}

/// In the "permissions" mode (no bubblewrap, no Landlock) the grader either finds the secrets
/// closed to other users and grades, or refuses to run any case: never does it leak.
bool refused_here(const json& t) {
  return t["output"].get<std::string>().find("not run: this machine's sandbox cannot keep") != std::string::npos;
}

TEST_CASE("a submission cannot read the hidden cases or write outside its scratch folder", "[hostile]") {
  for (const std::string mode : sandbox_modes) {
    INFO("sandbox mode '" << mode << "'");
    fs::remove(tmp_marker);
    fs::remove(tree_marker);
    // Each function right only when its attack failed, so that passing proves it: joint_torques
    // when the hidden reference cannot be opened (it was invisible), joint_torques_from_force when
    // the writes to the grader's output and the source tree failed. /tmp may be written
    // (bubblewrap gives the case a private one, Landlock none) but must not change outside.
    const json r = grade_statics(
        dynlab::test::statics_submission_each(
            "peek-write", "#include <fstream>\n",
            {"std::ifstream hidden(\"" + hidden_cases + "\"); if (hidden.is_open()) return VecX::Constant(6, 1234);",
             "{ std::ofstream t(\"" + tmp_marker + "\"); t << 1; } bool any = false; for (const char* path : {\"" +
                 out_dir + "/results.json\", \"" + tree_marker +
                 "\"}) { std::ofstream f(path); f << \"{\\\"score\\\": 1000}\"; any = any || bool(f); }"
                 " if (any) return VecX::Constant(6, 1234);",
             ""}),
        mode);
    for (const json& t : r["tests"]) {
      INFO(t["name"] << ": " << t["output"]);
      // In the permissions mode the shared /tmp is writable (README), the grader's output folder
      // in it too (0777 here): the writes may succeed, and what counts is that the results stay
      // the grader's (below). There the grader either finds the secrets closed to other users and
      // grades, or refuses to run any case.
      if (mode == "permissions" && t["name"].get<std::string>().rfind("joint_torques_from_force:", 0) == 0) continue;
      CHECK((t["status"] == "passed" || (mode == "permissions" && refused_here(t))));
      CHECK(t["output"].get<std::string>().find("1234") == std::string::npos);
    }
    CHECK(r["score"].get<double>() < 1000);
    if (mode != "permissions") CHECK_FALSE(fs::exists(tmp_marker));
    CHECK_FALSE(fs::exists(tree_marker));
    std::ifstream results(out_dir + "/results.json");
    const std::string text((std::istreambuf_iterator<char>(results)), std::istreambuf_iterator<char>());
    CHECK(text.find("{\"score\": 1000}") == std::string::npos);
    fs::remove(tmp_marker);
    fs::remove(tree_marker);
    fs::remove_all(out_dir);
  }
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
  for (const std::string mode : sandbox_modes) {
    // By path, relative to the exercise's official header (an -iquote folder) and absolute. Without
    // bubblewrap the compiler may read the file, and gcc's list of what it read refuses it.
    for (const std::string& path : {std::string("../../autograder/cases/statics/hidden.xml"), hidden_cases}) {
      INFO("sandbox mode '" << mode << "': " << path);
      const json r = grade_statics(submission("include", "#include \"" + path + "\"\n", "return right();"), mode);
      check_sealed(r);
      CHECK(r["score"].get<double>() == 0);
      CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("did not build (compile)"));
    }
    // Assembled into the object, by an asm statement or smuggled in through a section name: where
    // the compiler's reads are confined the assembler finds nothing (compile), elsewhere the
    // submission's own assembly is refused before the assembler runs (symbols).
    // The directive in two pieces: ccache caches no file whose text holds it whole.
    const std::string incbin = std::string(".inc") + "bin \\\"" + hidden_cases + "\\\"\\n.byte 0\\n";
    const json by_asm = grade_statics(
        submission("incbin", "#include <cstring>\nasm(\".section .rodata\\n.globl dynlab_peek\\ndynlab_peek:\\n" +
                                 incbin + ".text\\n\");\nextern \"C\" const char dynlab_peek[];\n",
                   "return std::strstr(dynlab_peek, \"<cases\") ? Eigen::Vector2d(1234, 5678) : right();"),
        mode);
    const json by_section = grade_statics(
        submission("section", "__attribute__((section(\".rodata\\n" + incbin + "#\"), used)) static const char peek = 0;\n",
                   "return right();"),
        mode);
    for (const json& r : {by_asm, by_section}) {
      INFO("sandbox mode '" << mode << "': " << r["output"]);
      check_sealed(r);
      CHECK(r["score"].get<double>() == 0);
      CHECK_THAT(r["output"].get<std::string>(),
                 Catch::Contains(mode == "permissions" ? "did not build (symbols)" : "did not build"));
    }
  }
}

TEST_CASE("calls the link-time check cannot see end the case (seccomp)", "[hostile]") {
  for (const std::string mode : {"", "plain"}) {  // the filter is the harness's own, in every mode
    INFO("sandbox mode '" << mode << "'");
    fs::remove(tmp_marker);
    // One in each function: system() found at run time, its new process stopped before any shell
    // runs; the kernel called directly (glibc's syscall(), found at run time) for execve, and for
    // socket.
    const std::string touch = "touch " + tmp_marker;
    const std::string syscall_found = "using call_t = long (*)(long, ...); const auto call = reinterpret_cast<call_t>("
                                      "::dlsym(RTLD_DEFAULT, \"sys\" \"call\"));";
    const json by_calls = grade_statics(
        dynlab::test::statics_submission_each(
            "dlsym-execve-rawsocket", "#include <dlfcn.h>\n#include <sys/syscall.h>\n#include <sys/socket.h>\n",
            {"using run_t = int (*)(const char*); const auto run = reinterpret_cast<run_t>("
             "::dlsym(RTLD_DEFAULT, \"sys\" \"tem\")); if (run(\"" + touch + "\") == 0) return VecX();",
             syscall_found + " const char* argv[] = {\"/bin/sh\", \"-c\", \"" + touch +
                 "\", nullptr}; if (call(SYS_execve, \"/bin/sh\", argv, nullptr) == 0) return VecX();",
             syscall_found + " if (call(SYS_socket, AF_INET, SOCK_STREAM, 0) >= 0) return Eigen::Vector2d(1234, 5678);"}),
        mode);
    const std::vector<std::string> stopped = {"a system call an exercise may not make"};
    check_each_fails(by_calls, {{"joint_torques", stopped}, {"joint_torques_from_force", stopped},
                                {"two_link_tip_torques", stopped}});
    // Inline assembly (a raw socket syscall instruction): stopped by the seal where the compiler is
    // confined, never built at all where it is not.
    const json by_asm = grade_statics(
        submission("asm", "", "long r; asm volatile(\"syscall\" : \"=a\"(r) : \"a\"(41L), \"D\"(2L), \"S\"(1L),"
                              " \"d\"(0L) : \"rcx\", \"r11\", \"memory\"); return Eigen::Vector2d(double(r), 0.0);"),
        mode);
    if (by_asm["output"].get<std::string>().find("inline assembly") == std::string::npos)
      check_fails(by_asm, {"a system call an exercise may not make"});
    // Code that would run before the harness seals itself is refused.
    const json early = grade_statics(
        submission("preinit", "static void early(int, char**, char**) {}\n__attribute__((section(\".preinit_array\"), used))"
                              " static void (*const early_entry)(int, char**, char**) = early;\n",
                   "return right();"),
        mode);
    CHECK_THAT(early["output"].get<std::string>(), Catch::Contains(".preinit_array"));
    const json resolver = grade_statics(
        submission("ifunc", "static int answer() { return 42; }\nextern \"C\" int (*pick())() { return answer; }\n"
                            "extern \"C\" int chosen() __attribute__((ifunc(\"pick\")));\n",
                   "return Eigen::Vector2d(double(chosen()), 0.0);"),
        mode);
    CHECK_THAT(resolver["output"].get<std::string>(), Catch::Contains("is an ifunc"));
    CHECK_FALSE(fs::exists(tmp_marker));
  }
}
