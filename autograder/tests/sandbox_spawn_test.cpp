// A sandbox's first process shares the grader's memory until execve (spawn.cpp, issue 20): what it
// changes must stay its own. It becomes nobody while the grader and its other threads keep their
// user; a signal the grader handles never reaches the grader's handler; it runs with the grader's
// signal mask; and a program that cannot be run is still exit code 127.
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "dynlab/grader/sandbox.hpp"

using namespace dynlab::grader;

namespace {

Limits plain_limits(bool drop_privileges) {
  Limits limits;
  limits.drop_privileges = drop_privileges;
  limits.wall_seconds = 20;
  return limits;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

volatile sig_atomic_t handled = 0;
void on_usr1(int) { handled = 1; }

}  // namespace

TEST_CASE("a sandbox's first process changes its own user, signals and mask, never the grader's", "[sandbox]") {
  struct Dir {  // a scratch folder the child may enter as nobody too
    std::string path = make_scratch_dir("dynlab-spawn-test", true);
    ~Dir() { remove_tree(path); }
  } const dir;
  SECTION("as nobody: the grader and its other threads keep their user") {
    std::mutex m;
    std::condition_variable cv;
    bool checked = false, done = false;
    long thread_euid = -1;
    std::thread other([&] {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return checked; });
      thread_euid = ::syscall(SYS_geteuid);  // this thread's own credentials, not a cached value
      done = true;
      cv.notify_all();
    });
    const uid_t before = ::geteuid();
    const RunResult r = run_sandboxed({"/usr/bin/id", "-u"}, "", dir.path, plain_limits(true));
    {
      std::unique_lock<std::mutex> lock(m);
      checked = true;
      cv.notify_all();
      cv.wait(lock, [&] { return done; });
    }
    other.join();
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    if (before == 0) CHECK(trimmed(r.output) != "0");  // the child became someone else
    CHECK(::syscall(SYS_geteuid) == before);
    CHECK(thread_euid == static_cast<long>(before));
  }
  SECTION("a signal the grader handles is the default in the child, and the grader's mask is kept") {
    struct sigaction sa {}, old_usr1 {};
    sa.sa_handler = on_usr1;
    ::sigaction(SIGUSR1, &sa, &old_usr1);
    sigset_t usr2, old_mask;
    sigemptyset(&usr2);
    sigaddset(&usr2, SIGUSR2);
    ::pthread_sigmask(SIG_BLOCK, &usr2, &old_mask);
    // The program's blocked signals, from /proc: SIGUSR2 is signal 12, bit 11 of SigBlk.
    const RunResult mask = run_sandboxed({"/usr/bin/grep", "SigBlk", "/proc/self/status"}, "", dir.path,
                                         plain_limits(false));
    const RunResult r = run_sandboxed({"/bin/sh", "-c", "kill -USR1 $$; echo alive"}, "", dir.path, plain_limits(false));
    ::pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
    ::sigaction(SIGUSR1, &old_usr1, nullptr);
    INFO(r.output);
    CHECK(r.signal == SIGUSR1);  // the default action ended the shell; no handler of ours ran
    CHECK(handled == 0);
    INFO(mask.output);
    const std::size_t at = mask.output.find("SigBlk:");
    REQUIRE(at != std::string::npos);
    const unsigned long long blocked = std::stoull(mask.output.substr(at + 7), nullptr, 16);
    CHECK((blocked >> (SIGUSR2 - 1) & 1ULL) == 1);
    CHECK((blocked >> (SIGUSR1 - 1) & 1ULL) == 0);
  }
  SECTION("a program that is not there is exit code 127, and the grader goes on") {
    const RunResult r = run_sandboxed({"/nonexistent/program"}, "", dir.path, plain_limits(false));
    CHECK(r.exit_code == 127);
    CHECK(run_sandboxed({"/bin/true"}, "", dir.path, plain_limits(false)).exit_code == 0);
  }
}
