// Between two cases of the case server, the state the first case started from comes back: no file
// one case writes (scratch folder, private /tmp) and no process one case starts is there for the
// next. The harness's seal already ends a case at fork or clone of a process, and exit_group ends
// its threads; the process sweep is the wall behind that, for a kernel where the seal failed.
//
// Plain system calls and fixed arrays only: this runs in the server, before any constructor.
#include "case_reset.hpp"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace dynlab::harness {

namespace {

constexpr int deepest = 128;  // folders a case nests deeper than this are not removed: reset fails

bool join(char* out, std::size_t size, const char* prefix, const char* name) {
  const int n = prefix[0] ? std::snprintf(out, size, "%s/%s", prefix, name) : std::snprintf(out, size, "%s", name);
  return n > 0 && static_cast<std::size_t>(n) < size;
}

bool skipped(const char* name) { return std::strcmp(name, ".") == 0 || std::strcmp(name, "..") == 0; }

/// Calls visit(name) for each entry of the open folder fd (fd stays open; the stream is its own).
template <typename Visit>
bool each_entry(int fd, const Visit& visit) {
  const int copy = ::dup(fd);
  if (copy < 0) return false;
  DIR* dir = ::fdopendir(copy);
  if (!dir) {
    ::close(copy);
    return false;
  }
  bool ok = true;
  while (const dirent* e = ::readdir(dir))
    if (!skipped(e->d_name)) ok = visit(e->d_name) && ok;
  ::closedir(dir);
  return ok;
}

void record(int fd, const char* prefix, int depth, CaseState& state) {
  each_entry(fd, [&](const char* name) {
    struct stat st{};
    if (::fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return true;
    if (state.count == CaseState::capacity || depth > deepest) {
      state.complete = false;
      return true;
    }
    StagedEntry& e = state.entries[state.count];
    if (!join(e.path, sizeof e.path, prefix, name)) {
      state.complete = false;
      return true;
    }
    e.dev = st.st_dev, e.ino = st.st_ino, e.size = st.st_size, e.mode = st.st_mode, e.mtime = st.st_mtim;
    ++state.count;
    if (S_ISDIR(st.st_mode)) {
      const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (sub >= 0) record(sub, e.path, depth + 1, state), ::close(sub);
    }
    return true;
  });
}

const StagedEntry* staged(const CaseState& state, const char* path) {
  for (int i = 0; i < state.count; ++i)
    if (std::strcmp(state.entries[i].path, path) == 0) return &state.entries[i];
  return nullptr;
}

/// Whether the folder name (emptied of the case's files) still holds a mount point somewhere.
bool leads_to_mount(int fd, const char* name, dev_t dev) {
  const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (sub < 0) return false;
  bool found = false;
  each_entry(sub, [&](const char* inner) {
    struct stat st{};
    if (::fstatat(sub, inner, &st, AT_SYMLINK_NOFOLLOW) == 0)
      found = found || st.st_dev != dev || (S_ISDIR(st.st_mode) && leads_to_mount(sub, inner, dev));
    return true;
  });
  ::close(sub);
  return found;
}

/// Removes name (a file, or a folder with all it holds) from the open folder fd, never following
/// a link and never leaving the file system of `dev`: a mount point (the sandbox's binds, as the
/// scratch folder inside the private /tmp) and the folders that lead to it stay. False when
/// something of the case's could not be removed.
bool remove_entry(int fd, const char* name, dev_t dev, int depth) {
  struct stat st{};
  if (::fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return errno == ENOENT;
  if (st.st_dev != dev) return true;
  if (!S_ISDIR(st.st_mode)) return ::unlinkat(fd, name, 0) == 0 || errno == ENOENT;
  if (depth > deepest) return false;
  ::fchmodat(fd, name, 0700, 0);  // a folder the case made unreadable is still its own
  const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (sub < 0) return false;
  const bool emptied = each_entry(sub, [&](const char* inner) { return remove_entry(sub, inner, dev, depth + 1); });
  ::close(sub);
  if (!emptied) return false;
  if (::unlinkat(fd, name, AT_REMOVEDIR) == 0 || errno == ENOENT) return true;
  return (errno == ENOTEMPTY || errno == EBUSY) && leads_to_mount(fd, name, dev);
}

/// Removes from the scratch folder's open folder fd what was not staged (or was replaced).
bool remove_unstaged(int fd, const char* prefix, dev_t dev, const CaseState& start, int depth) {
  return each_entry(fd, [&](const char* name) {
    char path[sizeof StagedEntry::path];
    struct stat st{};
    if (::fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return errno == ENOENT;
    const StagedEntry* was = join(path, sizeof path, prefix, name) ? staged(start, path) : nullptr;
    if (!was || was->ino != st.st_ino || was->dev != st.st_dev) return remove_entry(fd, name, dev, depth);
    if (!S_ISDIR(st.st_mode)) return true;
    const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (sub < 0) return false;
    const bool ok = remove_unstaged(sub, path, dev, start, depth + 1);
    ::close(sub);
    return ok;
  });
}

/// The entry is the one staged: same file, and for a file the same size, mode and time (a folder's
/// time changes when what a case added to it is removed).
bool unchanged(const StagedEntry& e) {
  struct stat st{};
  if (::fstatat(AT_FDCWD, e.path, &st, AT_SYMLINK_NOFOLLOW) != 0) return false;
  const bool same = st.st_dev == e.dev && st.st_ino == e.ino && st.st_mode == e.mode;
  return same && (S_ISDIR(st.st_mode) || (st.st_size == e.size && st.st_mtim.tv_sec == e.mtime.tv_sec &&
                                          st.st_mtim.tv_nsec == e.mtime.tv_nsec));
}

/// Every process the last case left. In the server's own pid namespace that is every process but
/// its init and the server; elsewhere the orphans the server (a subreaper) inherited.
void end_leftover_processes(bool own_pid_namespace) {
  // getpid() <= 3 too: in the machine's own pid namespace no server is ever that low, so a wrong
  // flag cannot make kill(-1) reach the grader's user's other processes.
  if (own_pid_namespace && ::getpid() <= 3) ::kill(-1, SIGKILL);
  char path[64];
  std::snprintf(path, sizeof path, "/proc/self/task/%d/children", static_cast<int>(::getpid()));
  for (int round = 0; round < 8; ++round) {
    while (::waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    bool any = false;
    if (FILE* f = std::fopen(path, "re")) {
      for (int pid = 0; std::fscanf(f, "%d", &pid) == 1; any = true) ::kill(pid, SIGKILL);
      std::fclose(f);
    }
    if (!any) return;
    const timespec pause{0, 1000000};
    ::nanosleep(&pause, nullptr);
  }
}

/// Empties a folder of the sandbox's own (/tmp, /dev/shm), leaving mount points (the scratch and
/// read-only binds) alone; one that does not exist is empty.
bool empty_private(const char* folder) {
  const int fd = ::open(folder, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return errno == ENOENT;
  struct stat top{};
  bool ok = ::fstat(fd, &top) == 0;
  ok = ok && each_entry(fd, [&](const char* name) {
         struct stat st{};
         if (::fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) return errno == ENOENT;
         return remove_entry(fd, name, top.st_dev, 0);
       });
  ::close(fd);
  return ok;
}

}  // namespace

CaseState record_case_state() {
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  CaseState state;
  const int fd = ::open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    state.complete = false;
    return state;
  }
  record(fd, "", 0, state);
  ::close(fd);
  return state;
}

bool restore_case_state(const CaseState& start, bool private_tmp) {
  end_leftover_processes(private_tmp);
  if (!start.complete) return false;
  const int fd = ::open(".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat top{};
  bool ok = ::fstat(fd, &top) == 0 && remove_unstaged(fd, "", top.st_dev, start, 0);
  ::close(fd);
  if (private_tmp) ok = empty_private("/tmp") && empty_private("/dev/shm") && ok;
  for (int i = 0; ok && i < start.count; ++i) ok = unchanged(start.entries[i]);
  return ok;
}

}  // namespace dynlab::harness
