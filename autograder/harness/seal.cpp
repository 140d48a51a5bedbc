// The harness seals itself before any of the submission's code runs: a seccomp filter that ends
// the process (SIGSYS) at the first system call an exercise never needs — running programs,
// starting processes (threads stay allowed), sockets, tracing or reading other processes, mounts
// and namespaces, kernel modules and the like. It is a second wall behind bubblewrap and Landlock:
// it holds against `dlsym(RTLD_DEFAULT, "system")` and inline-asm `syscall`, which the link-time
// check cannot see.
//
// With --cases, the case server (case_server.cpp) runs here first and forks one child per case;
// each child then seals itself as a harness started alone does.
//
// It runs from .preinit_array, which the dynamic loader calls before every constructor of the
// program and of its libraries. The grader refuses a submission object with a .preinit_array or
// an ifunc of its own (build.cpp), so nothing of the submission can run before this.
#include <sched.h>
#include <seccomp.h>

#include <cerrno>

#include "harness.hpp"

namespace {

bool sealed_in = false;

/// Ends the process at any of these (a name this architecture lacks is skipped).
const char* const never_needed[] = {
    "execve", "execveat", "fork", "vfork", "socket", "socketpair", "connect", "bind", "listen", "accept",
    "accept4", "ptrace", "process_vm_readv", "process_vm_writev", "mount", "umount2", "pivot_root", "chroot",
    "unshare", "setns", "kexec_load", "kexec_file_load", "init_module", "finit_module", "delete_module", "bpf",
    "perf_event_open", "keyctl", "add_key", "request_key", "userfaultfd", "io_uring_setup", "io_uring_enter",
    "io_uring_register", "reboot", "swapon", "swapoff", "open_by_handle_at", "name_to_handle_at", "quotactl",
    "acct", "settimeofday", "clock_settime", "adjtimex", "setuid", "setgid", "setreuid", "setregid", "setresuid",
    "setresgid", "setgroups", "personality", "iopl", "ioperm", "syslog", "fanotify_init", "mount_setattr",
    "move_mount", "open_tree", "fsopen", "fsmount", "fsconfig", "fspick", "mknod", "mknodat", "pidfd_getfd",
    "kcmp", "seccomp"};

void seal(int argc, char** argv, char**) {
  // With --cases the server stays here; each case's child returns and seals itself (case_server.cpp).
  dynlab::harness::serve_cases(argc, argv);
  const scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
  if (!ctx) return;
  bool ok = true;
  for (const char* name : never_needed) {
    const int nr = seccomp_syscall_resolve_name(name);
    if (nr != __NR_SCMP_ERROR && nr >= 0) ok = ok && seccomp_rule_add(ctx, SCMP_ACT_KILL_PROCESS, nr, 0) == 0;
  }
  // A clone that is not a thread is a new process (fork, posix_spawn, system()).
  ok = ok && seccomp_rule_add(ctx, SCMP_ACT_KILL_PROCESS, SCMP_SYS(clone), 1,
                              SCMP_A0(SCMP_CMP_MASKED_EQ, CLONE_THREAD, 0)) == 0;
  // clone3's flags sit behind a pointer the filter cannot read: glibc falls back to clone.
  ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0) == 0;
  ok = ok && seccomp_load(ctx) == 0;
  seccomp_release(ctx);
  sealed_in = ok;
}

}  // namespace

// Called by the dynamic loader before any constructor.
__attribute__((section(".preinit_array"), used)) void (*const dynlab_harness_seal_entry)(int, char**, char**) = seal;

namespace dynlab::harness {

bool sealed() { return sealed_in; }

}  // namespace dynlab::harness
