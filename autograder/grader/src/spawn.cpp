// spawn_sharing_memory: the sandbox's process start without fork. A fork copies the grader's page
// tables (about 190 MB once `grade` has drawn a report) and marks every page copy-on-write, so
// each later write of the grader faults: measured on this project's CI machine, a fork + execve
// of /bin/true from a 200 MB process cost 23.6 ms of CPU against 4.6 ms with CLONE_VM |
// CLONE_VFORK, and a grading starts about seven sandboxes (issue 20).
#include "spawn.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/mman.h>

#include <cerrno>

namespace dynlab::grader {

namespace {

constexpr std::size_t stack_bytes = std::size_t(256) << 10;  // the child's own, never the caller's

struct Start {
  int (*body)(void*);
  void* arg;
  sigset_t mask;  // the caller's, restored in the child once no handler of the grader's can run
};

int child_entry(void* p) {
  Start& s = *static_cast<Start*>(p);
  // The child has the grader's handlers (its own copy: no CLONE_SIGHAND); one of them running here
  // would act on the grader's memory. Signals stay blocked until every handled one is the default.
  for (int sig = 1; sig < NSIG; ++sig) {
    struct sigaction sa {};
    if (::sigaction(sig, nullptr, &sa) != 0 || sa.sa_handler == SIG_IGN || sa.sa_handler == SIG_DFL) continue;
    sa = {};
    sa.sa_handler = SIG_DFL;
    ::sigaction(sig, &sa, nullptr);
  }
  ::sigprocmask(SIG_SETMASK, &s.mask, nullptr);
  _exit(s.body(s.arg));
}

}  // namespace

pid_t spawn_sharing_memory(int (*body)(void* arg), void* arg) {
  void* stack = ::mmap(nullptr, stack_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
  if (stack == MAP_FAILED) return -1;
  Start start{body, arg, {}};
  sigset_t all;
  ::sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &start.mask);
  const pid_t pid = ::clone(child_entry, static_cast<char*>(stack) + stack_bytes, CLONE_VM | CLONE_VFORK | SIGCHLD, &start);
  const int error = errno;
  ::pthread_sigmask(SIG_SETMASK, &start.mask, nullptr);
  ::munmap(stack, stack_bytes);
  errno = error;
  return pid;
}

}  // namespace dynlab::grader
