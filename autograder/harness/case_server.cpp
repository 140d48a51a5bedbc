// `harness --cases`: the case server. The grader starts ONE sandboxed harness per grading and
// hands it every function's cases; the server forks a fresh child per case. bubblewrap, the case
// user and the dynamic loader's work are paid once per grading instead of once per case (a new
// server only after a function that stopped one, below).
//
// It runs from seal.cpp's .preinit_array entry, before any constructor of the program: the server
// itself never runs a line of the submission. Each child is forked from that pristine image, wipes
// what the server knows (its marker token), returns to seal() and from there starts exactly as a
// harness started for its one case: sealed, then the constructors, then main reading the case from
// its stdin. Nothing a case does (static state, a crash, a timeout) reaches the next case.
//
// Every case starts from the same state (case_reset.cpp): before the next fork the server kills
// whatever the last case left running and puts its writable folders back as they were before the
// first case (the scratch folder as staged, a private /tmp empty). A file one case writes is never
// seen by the next.
//
// Protocol. stdin: "<marker token>\n<wall ms>\n<private tmp: 0|1>\n<budget ms>\n", then per case
// "<bytes>\n<request JSON>", and "0\n" where one function's cases end and the next function's
// begin; the server reads one frame at a time, so a child never holds a later case's request or
// token. After each case the server writes on fd 3 "#case <marker token> <index> <exit|signal|timeout>
// <value> <microseconds>\n", and "#end <marker token> <cases run>\n" before it exits. It stops after
// the first case that ran out of time (wall or CPU): the function's later cases would too. When the
// state cannot be put back (a case changed what the harness was given), it writes "#unclean <marker
// token> <index of the case that would be next>\n" and stops. At a function's start, once <budget
// ms> (0: none) have passed since the server started, it writes "#spent <marker token> <index of
// the function's first case>\n" and stops: the submission's time budget is checked between
// functions, as when each function had a server of its own.
// "private tmp" = 1: the server has a pid namespace and a /tmp of its own (bubblewrap).
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "case_reset.hpp"

namespace {

constexpr std::size_t token_size = 32;
char marker_token[token_size + 1];  // the server's; wiped in every child before it runs anything else

/// Reads a decimal number ending in '\n', one byte at a time (no byte of the next frame is read).
bool read_number(unsigned long& value) {
  value = 0;
  for (int digits = 0;; ++digits) {
    char c = 0;
    if (::read(0, &c, 1) != 1) return false;
    if (c == '\n') return digits > 0;
    if (c < '0' || c > '9' || digits > 12) return false;
    value = value * 10 + static_cast<unsigned long>(c - '0');
  }
}

/// The marker token: exactly token_size characters, then '\n'.
bool read_token() {
  for (std::size_t n = 0; n < token_size; ++n)
    if (::read(0, &marker_token[n], 1) != 1 || marker_token[n] == '\n') return false;
  char end = 0;
  return ::read(0, &end, 1) == 1 && end == '\n';
}

/// Copies the next `bytes` of stdin into a fresh memory file (the case child's stdin).
int case_input(unsigned long bytes) {
  const int fd = ::memfd_create("dynlab-case", MFD_CLOEXEC);
  if (fd < 0) return -1;
  char buf[16384];
  while (bytes > 0) {
    const std::size_t want = bytes < sizeof buf ? bytes : sizeof buf;
    const ssize_t got = ::read(0, buf, want);
    if (got <= 0 || ::write(fd, buf, static_cast<std::size_t>(got)) != got) {
      ::close(fd);
      return -1;
    }
    bytes -= static_cast<unsigned long>(got);
  }
  explicit_bzero(buf, sizeof buf);
  ::lseek(fd, 0, SEEK_SET);
  return fd;
}

double now() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void say(const char* text) {
  for (std::size_t done = 0, size = std::strlen(text); done < size;) {
    const ssize_t w = ::write(3, text + done, size - done);
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

struct CaseEnd {
  int status = 0;
  bool timed_out = false;
  double seconds = 0;
};

/// Waits for the case's child, killing it at the wall limit.
CaseEnd wait_for(pid_t pid, double wall_seconds) {
  CaseEnd end;
  const double start = now();
  long pause_ns = 20000;
  while (::waitpid(pid, &end.status, WNOHANG) == 0) {
    if (now() - start > wall_seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &end.status, 0);
      end.timed_out = true;
      break;
    }
    const timespec pause{0, pause_ns};
    ::nanosleep(&pause, nullptr);
    if (pause_ns < 2000000) pause_ns *= 2;
  }
  end.seconds = now() - start;
  return end;
}

/// The marker of case k's end; true when it ran out of time (the server then stops).
bool report_end(unsigned long k, const CaseEnd& end) {
  const char* how = end.timed_out ? "timeout" : WIFSIGNALED(end.status) ? "signal" : "exit";
  const int value = end.timed_out ? 0 : WIFSIGNALED(end.status) ? WTERMSIG(end.status) : WEXITSTATUS(end.status);
  char line[128];
  std::snprintf(line, sizeof line, "#case %s %lu %s %d %ld\n", marker_token, k, how, value,
                static_cast<long>(end.seconds * 1e6));
  say(line);
  // SIGXCPU at the soft CPU limit, SIGKILL at the hard one (the server kills only at the wall limit).
  return end.timed_out || (WIFSIGNALED(end.status) && (value == SIGXCPU || value == SIGKILL));
}

}  // namespace

namespace dynlab::harness {

/// Returns false at once without --cases; otherwise returns only in a case's child (which then
/// runs as a harness for that one case) and ends the server itself when the cases are done.
bool serve_cases(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--cases") != 0) return false;
  unsigned long wall_ms = 0, private_tmp = 0, budget_ms = 0, bytes = 0, k = 0;
  if (!read_token() || !read_number(wall_ms) || !read_number(private_tmp) || !read_number(budget_ms)) _exit(3);
  const double started = now();
  const CaseState start = record_case_state();  // before any case: the state each case starts from
  char line[96];
  while (read_number(bytes)) {
    if (bytes == 0) {  // the next function's cases begin: only while the submission's time budget lasts
      if (budget_ms == 0 || (now() - started) * 1000 <= double(budget_ms)) continue;
      std::snprintf(line, sizeof line, "#spent %s %lu\n", marker_token, k);
      say(line);
      break;
    }
    if (k > 0 && !restore_case_state(start, private_tmp == 1)) {
      std::snprintf(line, sizeof line, "#unclean %s %lu\n", marker_token, k);
      say(line);
      break;
    }
    const int input = bytes <= (std::size_t(64) << 20) ? case_input(bytes) : -1;
    if (input < 0) break;
    const pid_t server = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::setpgid(0, 0);  // its own process group: whatever it leaves is killed with it
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // and it ends with the server (which the grader may end)
      if (::getppid() != server) _exit(3);
      explicit_bzero(marker_token, sizeof marker_token);
      ::dup2(input, 0);  // the grader's stdin, with the later cases, is gone from the child
      ::close(input);
      return true;
    }
    ::close(input);
    if (pid < 0) break;
    ::setpgid(pid, pid);
    const CaseEnd end = wait_for(pid, double(wall_ms) / 1000);
    ::kill(-pid, SIGKILL);  // anything left in the case's process group
    if (report_end(k++, end)) break;
  }
  std::snprintf(line, sizeof line, "#end %s %lu\n", marker_token, k);
  say(line);
  _exit(0);
}

}  // namespace dynlab::harness
