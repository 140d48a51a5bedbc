// The case server's reset between cases (case_reset.cpp): the state each case starts from.
#pragma once

#include <sys/stat.h>
#include <time.h>

namespace dynlab::harness {

/// One file or folder of the scratch folder as the grader staged it (path relative to it).
struct StagedEntry {
  char path[240];
  dev_t dev;
  ino_t ino;
  off_t size;
  mode_t mode;
  timespec mtime;
};

/// The scratch folder before the first case: the harness's link and its models, nothing else.
/// Fixed-size, no C++ library: the server runs before any constructor (seal.cpp).
struct CaseState {
  static constexpr int capacity = 256;
  StagedEntry entries[capacity];
  int count = 0;
  bool complete = true;  ///< false when the folder held more than `capacity` entries or too deep
};

/// The working folder's staged entries (the server's scratch folder). Makes the server a child
/// subreaper, so that a process a case leaves behind becomes the server's to end.
CaseState record_case_state();

/// Ends every process the last case left, removes every file and folder not in `start` from the
/// scratch folder (and everything of a private /tmp and /dev/shm), and says whether the scratch folder is then
/// exactly `start` again. False: a case changed or removed a staged entry (or left a tree too
/// deep to remove); the next case could not start as the first did.
bool restore_case_state(const CaseState& start, bool private_tmp);

}  // namespace dynlab::harness
