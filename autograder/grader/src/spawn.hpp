// Starting a sandbox's first process without copying the grader (see spawn.cpp).
#pragma once

#include <sys/types.h>

namespace dynlab::grader {

/// Starts a child that shares the grader's memory until it calls execve, as posix_spawn does
/// (clone with CLONE_VM | CLONE_VFORK, on a stack of its own): the calling thread waits until the
/// child has called execve or _exit, and the child's pid (or -1 with errno) is returned.
///
/// `body(arg)` runs in the child with every signal the grader handles reset to its default and
/// the caller's signal mask. Sharing the grader's memory, it may make system calls only: no
/// allocation, no lock, no glibc call that keeps state across threads (glibc's setuid and
/// setgroups signal every thread of the grader: use the raw system calls). It ends in execve or
/// _exit; what it returns is the exit code.
pid_t spawn_sharing_memory(int (*body)(void* arg), void* arg);

}  // namespace dynlab::grader
