// Running untrusted code: a child process in its own session and scratch folder, with CPU,
// wall-clock, memory, file-size, process-count and output limits. When the grader runs as root the
// child drops to an unprivileged user (nobody), so it cannot touch the grader's files and the
// process limit holds. The result channel is a pipe on file descriptor 3.
#pragma once

#include <string>
#include <vector>

namespace dynlab::grader {

struct Limits {
  double cpu_seconds = 5;
  /// Per case. Every model answer's slowest case takes milliseconds (bench row
  /// grade/slowest-model-case; the rule in autograder/README.md: at least 20 times the slowest
  /// case); 5 s keeps a sleeping or looping submission's first timeout short on a loaded machine.
  double wall_seconds = 5;
  std::size_t memory_bytes = std::size_t(1) << 30;   ///< address space
  std::size_t file_bytes = std::size_t(16) << 20;    ///< largest file it may write
  std::size_t output_bytes = std::size_t(64) << 10;  ///< stdout + stderr kept; the rest is cut
  int processes = 64;                                ///< for the unprivileged user
  bool drop_privileges = true;                       ///< setuid(nobody) when running as root
  /// Run inside bubblewrap when it works here (see bubblewrap_usable): no network, own pid
  /// namespace, private /tmp, only the system's libraries, `read_only` and the scratch folder
  /// (writable) visible. Without bubblewrap the other protections still hold.
  bool isolate = false;
  std::vector<std::string> read_only;  ///< folders the isolated child may read (e.g. its binary's)
  std::vector<std::string> environment;  ///< extra NAME=value entries for the child
  /// With drop_privileges as root: a user id of its own for this run (CaseUser), not the shared
  /// nobody; the scratch folder is handed to it. For a submission's cases.
  bool own_user = false;
};

struct RunResult {
  int exit_code = -1;      ///< when it exited
  int signal = 0;          ///< when a signal ended it
  bool timed_out = false;  ///< killed at the wall-clock limit
  bool cpu_exceeded = false;
  bool output_truncated = false;
  bool channel_truncated = false;  ///< it wrote more than 8 MiB to fd 3: the rest was dropped
  std::string output;   ///< stdout and stderr, interleaved, at most output_bytes
  std::string channel;  ///< what it wrote to fd 3
  double seconds = 0;   ///< wall-clock time
  /// "exited with code 1", "crashed (signal 11, segmentation fault)", "timed out after 2 s", ...
  /// Ends with "; output truncated ..." when output was cut.
  std::string describe() const;
  std::string describe_end() const;  ///< how it ended, alone
};

/// Whether /usr/bin/bwrap exists and runs (probed once per process, as the user the child runs
/// as). When false, `isolate` falls back to the plain sandbox. DYNLAB_SANDBOX=plain in the
/// environment makes it false.
bool bubblewrap_usable(bool drop_privileges);

/// Whether a child run with these limits can read only the limits' folders and the system's
/// (bubblewrap, or else Landlock): then nothing it is given can pull a secret in by path.
bool reads_confined(const Limits& limits);

/// Whether the unprivileged user (nobody) can read every one of these files and folders (false
/// when the grader does not run as root, so that nothing is dropped to).
bool reachable_by_nobody(const std::vector<std::string>& paths);

/// Runs argv[0] with the arguments, stdin_data on its stdin, in scratch_dir.
RunResult run_sandboxed(const std::vector<std::string>& argv, const std::string& stdin_data,
                        const std::string& scratch_dir, const Limits& limits);

/// A fresh, private scratch folder under the system's temporary folder (removed by the caller
/// with remove_tree). When privileges are dropped, it belongs to the unprivileged user.
std::string make_scratch_dir(const std::string& prefix, bool for_unprivileged_child);
void remove_tree(const std::string& path);

/// From now on this process announces its scratch folders on the pipe fd, of a batch's guard
/// (batch.cpp): "+path" before a folder is made (so no kill finds one the guard does not know),
/// "-path" once remove_tree removed it or when the name turned out to be another's. The guard
/// removes what is still announced when the pipe ends: a SIGKILL of a grading process leaves no
/// scratch. A forked grading process calls it; -1 stops.
void announce_scratch_dirs_to(int fd);

/// A private scratch folder (0700, the grader's), removed when it goes out of scope, also when
/// an exception or an interrupt passes.
struct ScratchDir {
  explicit ScratchDir(const std::string& prefix) : path(make_scratch_dir(prefix, false)) {}
  ~ScratchDir() { remove_tree(path); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string path;
};

/// chown to nobody (the grader runs as root); throws std::runtime_error when that fails.
void hand_to_nobody(const std::string& path);

/// 32 random hex characters from the kernel's generator (the per-run token).
std::string random_token();

}  // namespace dynlab::grader
