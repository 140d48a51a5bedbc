// The sandbox's layers besides bubblewrap, each usable where bubblewrap is not:
// - Landlock: a process (and all it starts) may reach only the folders it is given, whatever the
//   file permissions say. The plain sandbox's file-system wall.
// - Per-case users: each running case gets a user id of its own from a reserved range, so that
//   the process limit, signals and files of one student's case never touch another's.
// - Stop requests: SIGINT/SIGTERM end the running sandboxes and the grading, and nothing is left.
#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace dynlab::grader {

/// The Landlock ABI version this kernel offers (0: none). DYNLAB_SANDBOX=permissions forces 0.
int landlock_abi();

/// In a forked child, before execve: from now on this process and its descendants may read and
/// execute only `readable` (files or folders; missing ones are skipped) and read, write and create
/// only below `writable`; no TCP, no signals to processes outside (where the ABI has them).
/// Returns false when it could not be put in force. System calls only, as after a fork.
bool landlock_confine(const std::vector<std::string>& readable, const std::string& writable, int abi);

/// A user id reserved for one running sandbox, released (and every process of that user killed)
/// by the destructor. Held through a lock file, so graders in other processes never share one.
class CaseUser {
 public:
  /// Takes a free id when the grader runs as root and ids of the reserved range can be used;
  /// otherwise `valid()` is false and the case runs as nobody (see describe_case_users()).
  /// `ends_with_run`: the case runs in a pid namespace of its own (bubblewrap), whose processes
  /// the kernel ends with it, so the release need not hunt for leftovers.
  explicit CaseUser(bool ends_with_run);
  ~CaseUser();
  CaseUser(const CaseUser&) = delete;
  CaseUser& operator=(const CaseUser&) = delete;
  bool valid() const { return lock_fd_ >= 0; }
  uid_t uid() const { return uid_; }

 private:
  int lock_fd_ = -1;
  uid_t uid_ = 0;
  bool ends_with_run_ = false;
};

/// One line for the report: how case processes are separated from one another.
std::string describe_case_users();

/// The grader itself could not run a case (no fork, no pipe, no free user): never the
/// submission's fault. The case is reported as "could not run: grader overloaded".
struct GraderOverloaded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// SIGINT or SIGTERM arrived: the running sandbox was ended, and the grading stops. Not a
/// runtime_error, so that no handler of a case's failure swallows it.
struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted"; }
};

/// SIGINT and SIGTERM set the stop flag (and interrupt blocking calls) instead of killing the
/// grader outright, so the sandboxes it runs and its scratch folders are cleaned up.
void install_stop_handlers();
bool stop_requested();
int stop_signal();  ///< the signal that asked to stop (0: none)

}  // namespace dynlab::grader
