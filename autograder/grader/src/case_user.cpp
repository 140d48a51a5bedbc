// Per-case users (see confinement.hpp): ids from a reserved range, each held through a lock file
// in a folder only root may write, so concurrent graders (a batch's processes, two instructors'
// runs) never hand the same id to two cases.
#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fmt/format.h>
#include <optional>

#include "dynlab/grader/confinement.hpp"

namespace dynlab::grader {

namespace {

constexpr uid_t first_id = 2100000000;  // far above any distribution's or container's users
constexpr uid_t id_count = 512;

/// Runs body as `id` in a forked child (system calls only) and says whether it exited with 0.
template <typename Body>
bool as_user(uid_t id, const Body& body) {
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setgid(id) != 0 || ::setuid(id) != 0) _exit(1);
    _exit(body());
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// Ends every process of the user: leftovers of a case must never meet the next one.
void kill_all_of(uid_t id) {
  as_user(id, [] { return ::kill(-1, SIGKILL) == 0 || errno == ESRCH ? 0 : 1; });
}

/// Writes the lock file's state (see CaseUser::CaseUser); a failed write only costs a kill later.
void mark(int fd, char state) {
  if (::pwrite(fd, &state, 1, 0) != 1) {
  }
}

/// The folder of the lock files: root's, not writable by anyone else, not a link.
std::optional<std::string> lock_dir() {
  namespace fs = std::filesystem;
  for (const fs::path& parent : {fs::path("/run"), fs::temp_directory_path()}) {
    const fs::path dir = parent / "dynlab-case-users";
    ::mkdir(dir.c_str(), 0700);
    struct stat st {};
    if (::lstat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == 0 && (st.st_mode & 022) == 0)
      return dir.string();
  }
  return std::nullopt;
}

/// Whether the reserved ids work here (root, a lock folder, and setuid to the range accepted:
/// a user namespace with a small id map refuses it).
const std::optional<std::string>& usable_lock_dir() {
  static const std::optional<std::string> dir = []() -> std::optional<std::string> {
    if (::geteuid() != 0) return std::nullopt;
    auto d = lock_dir();
    if (!d || !as_user(first_id, [] { return 0; })) return std::nullopt;
    return d;
  }();
  return dir;
}

}  // namespace

CaseUser::CaseUser(bool ends_with_run) : ends_with_run_(ends_with_run) {
  const auto& dir = usable_lock_dir();
  if (!dir) return;
  const uid_t start = static_cast<uid_t>(::getpid()) % id_count;
  for (uid_t k = 0; k < id_count; ++k) {
    const uid_t id = first_id + (start + k) % id_count;
    const std::string path = fmt::format("{}/{}", *dir, id);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      lock_fd_ = fd;
      uid_ = id;
      // The lock file holds '1' while a case runs and '0' once its processes are gone: only a
      // grader that died mid-case leaves '1', and only then can processes of this id remain.
      char state = '0';
      if (::pread(fd, &state, 1, 0) == 1 && state != '0') kill_all_of(id);
      mark(fd, '1');
      return;
    }
    ::close(fd);
  }
  throw GraderOverloaded("could not run: grader overloaded (every reserved user id is in use)");
}

CaseUser::~CaseUser() {
  if (lock_fd_ < 0) return;
  if (!ends_with_run_) kill_all_of(uid_);  // without a pid namespace, a case may leave processes
  mark(lock_fd_, '0');
  ::close(lock_fd_);
}

std::string describe_case_users() {
  if (usable_lock_dir())
    return fmt::format("each case server, with the cases it forks, runs as a user of its own "
                       "(ids {}–{}): its process limit, signals and files are its own",
                       first_id, first_id + id_count - 1);
  if (::geteuid() == 0) return "every case runs as nobody (per-case users unavailable here), process count limited";
  return "cases run as the grader's user";
}

}  // namespace dynlab::grader
