#include "dynlab/grader/sandbox.hpp"

#include "dynlab/grader/confinement.hpp"
#include "dynlab/util/number_format.hpp"
#include "spawn.hpp"

#include <fcntl.h>
#include <poll.h>
#include <grp.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>

namespace dynlab::grader {

namespace {

void set_limit(int resource, rlim_t value, rlim_t hard_extra = 0) {
  const rlimit r{value, value + hard_extra};
  ::setrlimit(resource, &r);
}

constexpr const char* bwrap_path = "/usr/bin/bwrap";

struct Ids {
  uid_t uid;
  gid_t gid;
};

/// nobody's user and group, looked up once, before any fork: getpwnam after a fork in a process
/// with other threads can wait forever on a lock one of them held (seen with the fingerprint
/// builders and `grade --batch`).
const Ids& nobody_ids() {
  static const Ids ids = [] {
    const passwd* nobody = ::getpwnam("nobody");
    return Ids{nobody ? nobody->pw_uid : 65534, nobody ? nobody->pw_gid : 65534};
  }();
  return ids;
}

/// setgroups/setgid/setuid to nobody, in a child: no lookups, and the raw system calls, which
/// change this process alone (glibc's wrappers would also signal the grader's threads from a
/// child that shares its memory, see spawn.hpp).
bool become_nobody(const Ids& ids) {
  return ::syscall(SYS_setgroups, 0, nullptr) == 0 && ::syscall(SYS_setgid, ids.gid) == 0 &&
         ::syscall(SYS_setuid, ids.uid) == 0;
}

// bubblewrap's inner process can outlive its monitor (our child) as a zombie. Left to the
// machine's init it is reaped late in a container, and meanwhile it counts against nobody's
// process limit. So the grader is a child subreaper: those orphans become its children, and
// reap_orphans() collects each zombie bwrap that is not a sandbox some thread still waits for.
std::mutex children_mutex;
std::set<pid_t> in_flight;  // forked sandboxes whose own waitpid has not returned yet

/// The grader as its sandboxes' subreaper (see above), once, before the first child starts.
void become_subreaper() {
  static std::once_flag subreaper;
  std::call_once(subreaper, [] { ::prctl(PR_SET_CHILD_SUBREAPER, 1); });
}

/// fork() with the child registered as in flight before any other thread can look.
pid_t fork_registered() {
  become_subreaper();
  const std::lock_guard<std::mutex> lock(children_mutex);
  const pid_t pid = ::fork();
  if (pid > 0) in_flight.insert(pid);
  return pid;
}

/// spawn_sharing_memory(body, arg) with the child registered as fork_registered's is.
pid_t spawn_registered(int (*body)(void*), void* arg) {
  become_subreaper();
  const std::lock_guard<std::mutex> lock(children_mutex);
  const pid_t pid = spawn_sharing_memory(body, arg);
  if (pid > 0) in_flight.insert(pid);
  return pid;
}

void unregister(pid_t pid) {
  const std::lock_guard<std::mutex> lock(children_mutex);
  in_flight.erase(pid);
}

/// The state letter and command name of a process from /proc/PID/stat ('?' when gone).
std::pair<char, std::string> process_state(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = text.find('('), close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close + 2 >= text.size()) return {'?', ""};
  return {text[close + 2], text.substr(open + 1, close - open - 1)};
}

void reap_orphans() {
  const std::lock_guard<std::mutex> lock(children_mutex);
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream children(task.path() / "children");
    for (pid_t pid; children >> pid;) {
      if (in_flight.count(pid)) continue;
      const auto [state, name] = process_state(pid);
      if (state == 'Z' && name == "bwrap") ::waitpid(pid, nullptr, WNOHANG);
    }
  }
}

/// Runs body in a forked child (system calls only there) and says whether it exited with 0.
template <typename Body>
bool child_succeeds(const Body& body) {
  const pid_t pid = fork_registered();
  if (pid < 0) return false;
  if (pid == 0) _exit(body());
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  unregister(pid);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool probe_bubblewrap(bool drop_privileges) {
  if (::access(bwrap_path, X_OK) != 0) return false;
  const Ids& ids = nobody_ids();
  return child_succeeds([&]() -> int {
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    if (drop_privileges && ::geteuid() == 0 && !become_nobody(ids)) return 126;
    const char* args[] = {bwrap_path, "--unshare-all", "--die-with-parent", "--ro-bind", "/", "/", "/bin/true", nullptr};
    const char* env[] = {"PATH=/usr/bin:/bin", nullptr};
    ::execve(bwrap_path, const_cast<char* const*>(args), const_cast<char* const*>(env));
    return 127;
  });
}

/// The bubblewrap command line around argv: the system's libraries, the given folders read-only
/// and the scratch folder writable; nothing else of the file system.
std::vector<std::string> bubblewrap_command(const std::vector<std::string>& argv, const std::string& dir,
                                            const Limits& limits) {
  std::vector<std::string> cmd = {bwrap_path, "--unshare-all", "--die-with-parent", "--new-session",
                                  "--ro-bind", "/usr", "/usr"};
  for (const char* top : {"/lib", "/lib64", "/lib32", "/bin"}) {
    std::error_code ec;
    const std::filesystem::path p(top);
    if (std::filesystem::is_symlink(p, ec)) {
      const std::filesystem::path target = std::filesystem::read_symlink(p, ec);
      if (!ec) cmd.insert(cmd.end(), {"--symlink", target.string(), top});
    } else if (std::filesystem::is_directory(p, ec)) {
      cmd.insert(cmd.end(), {"--ro-bind", top, top});
    }
  }
  // /etc/alternatives: /usr/bin/c++ and friends are links through it.
  cmd.insert(cmd.end(), {"--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache", "--ro-bind-try",
                         "/etc/alternatives", "/etc/alternatives", "--proc", "/proc", "--dev", "/dev",
                         "--tmpfs", "/tmp"});
  for (const std::string& folder : limits.read_only)
    if (!folder.empty()) cmd.insert(cmd.end(), {"--ro-bind", folder, folder});
  cmd.insert(cmd.end(), {"--bind", dir, dir, "--chdir", dir, "--"});
  cmd.insert(cmd.end(), argv.begin(), argv.end());
  return cmd;
}

/// What the plain sandbox's Landlock wall lets a child read: the system's programs and libraries,
/// the few files of /etc and /dev they open, and the run's own read-only folders.
std::vector<std::string> landlock_readable(const Limits& limits) {
  std::vector<std::string> paths = {"/usr", "/lib", "/lib64", "/lib32", "/bin", "/etc/ld.so.cache",
                                    "/etc/alternatives", "/dev/null", "/dev/zero", "/dev/urandom"};
  paths.insert(paths.end(), limits.read_only.begin(), limits.read_only.end());
  return paths;
}

/// Everything a sandbox's first process needs, made before it starts: it shares the grader's
/// memory until execve (spawn.hpp), so it allocates nothing and reads only this.
struct ChildPlan {
  std::vector<char*> argv, envp;  // null-terminated, pointing into the run's own strings
  int in_fd, out_fd, channel_fd;
  const std::string* dir;
  const Limits* limits;
  Ids ids;
  const std::vector<std::string>* landlock;
  int landlock_version;
};

/// The sandbox's first process: its descriptors, folder, limits, user and wall, then execve.
int child(void* p) {
  const ChildPlan& c = *static_cast<const ChildPlan*>(p);
  const Limits& limits = *c.limits;
  ::setsid();
  ::dup2(c.in_fd, 0);
  ::dup2(c.out_fd, 1);
  ::dup2(c.out_fd, 2);
  ::dup2(c.channel_fd, 3);
  if (::syscall(SYS_close_range, 4U, ~0U, 0U) != 0)
    for (int fd = 4; fd < 1024; ++fd) ::close(fd);
  if (::chdir(c.dir->c_str()) != 0) return 126;
  // SIGXCPU at the soft limit (reported as such), SIGKILL one second later if it is ignored.
  set_limit(RLIMIT_CPU, static_cast<rlim_t>(limits.cpu_seconds + 0.999), 1);
  set_limit(RLIMIT_AS, limits.memory_bytes);
  set_limit(RLIMIT_FSIZE, limits.file_bytes);
  set_limit(RLIMIT_CORE, 0);
  if (limits.drop_privileges && ::geteuid() == 0 && !become_nobody(c.ids)) return 126;
  set_limit(RLIMIT_NPROC, static_cast<rlim_t>(limits.processes));
  // Without bubblewrap: the Landlock wall, or nothing (the grader then refuses what it cannot hide).
  if (c.landlock && !landlock_confine(*c.landlock, *c.dir, c.landlock_version)) return 125;
  ::execve(c.argv[0], c.argv.data(), c.envp.data());
  return 127;
}

/// argv or envp as execve takes them, pointing into strings.
std::vector<char*> pointers_to(const std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (const std::string& s : strings) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

}  // namespace

bool reads_confined(const Limits& limits) {
  return limits.isolate && (bubblewrap_usable(limits.drop_privileges) || landlock_abi() > 0);
}

bool bubblewrap_usable(bool drop_privileges) {
  static std::mutex mutex;
  static std::optional<bool> as_nobody, as_self;
  const std::lock_guard<std::mutex> lock(mutex);
  std::optional<bool>& known = drop_privileges && ::geteuid() == 0 ? as_nobody : as_self;
  // DYNLAB_SANDBOX=plain: without bubblewrap, as where the kernel forbids namespaces (tests of
  // the degraded sandbox, or a machine whose bubblewrap misbehaves); =permissions: without
  // Landlock either (see landlock_abi).
  const char* mode = std::getenv("DYNLAB_SANDBOX");
  if (mode && (std::string(mode) == "plain" || std::string(mode) == "permissions")) return false;
  if (!known) known = probe_bubblewrap(drop_privileges);
  return *known;
}

bool reachable_by_nobody(const std::vector<std::string>& paths) {
  if (::geteuid() != 0) return false;
  const Ids& ids = nobody_ids();
  return child_succeeds([&]() -> int {
    if (!become_nobody(ids)) return 1;
    for (const std::string& p : paths)
      if (::access(p.c_str(), R_OK | X_OK) != 0 && ::access(p.c_str(), R_OK) != 0) return 1;
    return 0;
  });
}

std::string RunResult::describe() const {
  std::string text = describe_end();
  if (output_truncated) text += "; output truncated (more than the output limit was printed)";
  return text;
}

std::string RunResult::describe_end() const {
  if (timed_out) return fmt::format("timed out after {} s (an endless loop?)", format_number(seconds, NumberStyle::decimals(1)));
  if (cpu_exceeded) return "used more CPU time than allowed (an endless loop?)";
  if (signal != 0) {
    const char* name = signal == SIGSEGV ? "segmentation fault"
                       : signal == SIGABRT ? "abort"
                       : signal == SIGFPE  ? "floating-point exception"
                       : signal == SIGKILL ? "killed"
                       : signal == SIGBUS  ? "bus error"
                       : signal == SIGXFSZ ? "file too large"
                       : signal == SIGSYS  ? "a system call an exercise may not make, stopped by the sandbox"
                                           : "signal";
    return fmt::format("crashed (signal {}, {})", signal, name);
  }
  if (exit_code == 127) return "could not be started";
  if (exit_code == 125) return "could not be confined (the sandbox refused to start it)";
  return fmt::format("exited with code {}", exit_code);
}

namespace {

RunResult run_once(const std::vector<std::string>& argv, const std::string& stdin_data,
                   const std::string& scratch_dir, const Limits& limits);


/// bubblewrap could not set the sandbox up for a passing reason (EAGAIN when it forked or made a
/// namespace: nobody's process count was at its limit, e.g. with earlier sandboxes' zombies not
/// yet reaped by init): nothing of the submission ran, so it is run again.
bool transient_setup_failure(const RunResult& r) {
  return r.exit_code == 1 && r.output.rfind("bwrap: ", 0) == 0 &&
         r.output.find("Resource temporarily unavailable") != std::string::npos;
}

}  // namespace

RunResult run_sandboxed(const std::vector<std::string>& argv, const std::string& stdin_data,
                        const std::string& scratch_dir, const Limits& limits) {
  RunResult r = run_once(argv, stdin_data, scratch_dir, limits);
  reap_orphans();
  for (int retry = 1; retry <= 3 && transient_setup_failure(r); ++retry) {
    ::usleep(static_cast<useconds_t>(20000 * retry));
    r = run_once(argv, stdin_data, scratch_dir, limits);
    reap_orphans();
  }
  if (transient_setup_failure(r))  // nothing of the submission ran: the grader's trouble, not the student's
    throw GraderOverloaded("could not run: grader overloaded (" + r.output.substr(0, r.output.find('\n')) + ")");
  return r;
}

namespace {

RunResult run_once(const std::vector<std::string>& argv, const std::string& stdin_data,
                   const std::string& scratch_dir, const Limits& limits) {
  if (stop_requested()) throw Interrupted();
  // A user of its own for a submission's case: nobody else's processes count against its limit.
  std::optional<CaseUser> user;
  Ids ids = nobody_ids();
  const bool isolated = limits.isolate && bubblewrap_usable(limits.drop_privileges);
  if (limits.own_user && limits.drop_privileges && ::geteuid() == 0) {
    user.emplace(isolated);  // bubblewrap's pid namespace ends every process of the case with it
    if (user->valid()) ids = Ids{user->uid(), static_cast<gid_t>(user->uid())};
    if (::chown(scratch_dir.c_str(), ids.uid, ids.gid) != 0)
      throw GraderOverloaded("could not run: grader overloaded (cannot hand the scratch folder to the case's user)");
  }
  int in[2], out[2], channel[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(channel, O_CLOEXEC) != 0)
    throw GraderOverloaded(std::string("could not run: grader overloaded (no pipes: ") + std::strerror(errno) + ")");
  const std::vector<std::string> command = isolated ? bubblewrap_command(argv, scratch_dir, limits) : argv;
  std::vector<std::string> envp = {"PATH=/usr/bin:/bin", "LANG=C.UTF-8", "MESA_SHADER_CACHE_DISABLE=true",
                                   "TMPDIR=" + (isolated ? std::string("/tmp") : scratch_dir)};
  envp.insert(envp.end(), limits.environment.begin(), limits.environment.end());
  const int landlock_version = limits.isolate && !isolated ? landlock_abi() : 0;
  const std::vector<std::string> readable = landlock_readable(limits);
  const std::vector<std::string>* landlock = landlock_version > 0 ? &readable : nullptr;
  const ChildPlan plan{pointers_to(command), pointers_to(envp), in[0], out[1], channel[1], &scratch_dir, &limits,
                       ids, landlock, landlock_version};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = spawn_registered(child, const_cast<ChildPlan*>(&plan));
  if (pid < 0) {
    for (int fd : {in[0], in[1], out[0], out[1], channel[0], channel[1]}) ::close(fd);
    throw GraderOverloaded(std::string("could not run: grader overloaded (cannot fork: ") + std::strerror(errno) + ")");
  }
  ::close(in[0]);
  ::close(out[1]);
  ::close(channel[1]);
  ::signal(SIGPIPE, SIG_IGN);
  RunResult r;
  std::size_t written = 0;
  int in_fd = in[1];
  if (stdin_data.empty()) {
    ::close(in_fd);
    in_fd = -1;
  } else {
    ::fcntl(in_fd, F_SETFL, O_NONBLOCK);
  }
  int out_fd = out[0], ch_fd = channel[0];
  bool killed = false;
  // bubblewrap reports a child ended by signal s as exit code 128 + s.
  const auto decode = [&](int status) {
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    if (isolated && WIFEXITED(status) && r.exit_code > 128 && r.exit_code < 128 + 65) {
      r.signal = r.exit_code - 128;
      r.exit_code = -1;
    }
    if (r.signal == SIGXCPU || (r.signal == SIGKILL && !killed)) r.cpu_exceeded = true;  // hard RLIMIT_CPU
  };
  char buf[65536];
  // What was read from fd goes to the output (cut at the output limit) or the result channel.
  const auto keep = [&](int fd, ssize_t got) {
    std::string& dest = fd == out_fd ? r.output : r.channel;
    const std::size_t cap = fd == out_fd ? limits.output_bytes : std::size_t(8) << 20;
    const std::size_t room = dest.size() < cap ? cap - dest.size() : 0;
    dest.append(buf, std::min(room, static_cast<std::size_t>(got)));
    if (static_cast<std::size_t>(got) > room) (fd == out_fd ? r.output_truncated : r.channel_truncated) = true;
  };
  while (out_fd >= 0 || ch_fd >= 0) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if ((elapsed > limits.wall_seconds || stop_requested()) && !killed) {
      ::kill(-pid, SIGKILL);
      ::kill(pid, SIGKILL);
      killed = true;
      r.timed_out = !stop_requested();
    }
    pollfd fds[3];
    int n = 0;
    if (out_fd >= 0) fds[n++] = {out_fd, POLLIN, 0};
    if (ch_fd >= 0) fds[n++] = {ch_fd, POLLIN, 0};
    if (in_fd >= 0) fds[n++] = {in_fd, POLLOUT, 0};
    ::poll(fds, static_cast<nfds_t>(n), 50);
    for (int k = 0; k < n; ++k) {
      if (!fds[k].revents) continue;
      if (fds[k].fd == in_fd) {
        const ssize_t w = ::write(in_fd, stdin_data.data() + written, stdin_data.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        if (w < 0 && errno != EAGAIN) written = stdin_data.size();
        if (written >= stdin_data.size()) {
          ::close(in_fd);
          in_fd = -1;
        }
        continue;
      }
      const ssize_t got = ::read(fds[k].fd, buf, sizeof buf);
      if (got <= 0) {
        ::close(fds[k].fd);
        (fds[k].fd == out_fd ? out_fd : ch_fd) = -1;
        continue;
      }
      keep(fds[k].fd, got);
    }
    // A child whose descendants keep the pipes open: stop reading once it has exited.
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ::kill(-pid, SIGKILL);
      for (int fd : {out_fd, ch_fd}) {  // drain what is already there
        if (fd < 0) continue;
        ::fcntl(fd, F_SETFL, O_NONBLOCK);
        ssize_t got;
        while ((got = ::read(fd, buf, sizeof buf)) > 0) {
          keep(fd, got);
        }
        ::close(fd);
      }
      if (in_fd >= 0) ::close(in_fd);
      unregister(pid);
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      decode(status);
      return r;
    }
  }
  int status = 0;
  if (!killed) {  // pipes closed: give it until the wall-clock limit to exit
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (elapsed > limits.wall_seconds) {
        ::kill(-pid, SIGKILL);
        ::kill(pid, SIGKILL);
        r.timed_out = true;
        ::waitpid(pid, &status, 0);
        break;
      }
      ::usleep(2000);
    }
  } else {
    ::waitpid(pid, &status, 0);
  }
  unregister(pid);
  if (in_fd >= 0) ::close(in_fd);
  ::kill(-pid, SIGKILL);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  decode(status);
  if (r.timed_out) r.signal = 0;
  if (stop_requested()) throw Interrupted();
  return r;
}

}  // namespace

void hand_to_nobody(const std::string& path) {
  if (::chown(path.c_str(), nobody_ids().uid, nobody_ids().gid) != 0)
    throw std::runtime_error("cannot hand " + path + " to the unprivileged user nobody");
}

namespace {

int announce_fd = -1;  // announce_scratch_dirs_to's pipe

/// One line to the guard, in one write (shorter than PIPE_BUF: lines of processes sharing the
/// pipe never interleave). A guard that is gone is no reason to stop: SIGPIPE is ignored.
void announce(char op, const std::string& path) {
  if (announce_fd < 0 || path.find('\n') != std::string::npos) return;
  const std::string line = op + path + "\n";
  while (::write(announce_fd, line.data(), line.size()) < 0 && errno == EINTR) {
  }
}

/// A new 0700 folder <temp>/<prefix>-<random>, announced before it exists.
std::string announced_scratch_dir(const std::string& prefix) {
  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  int error = EEXIST;
  for (int attempt = 0; attempt < 16 && error == EEXIST; ++attempt) {
    const std::string folder = (temp / (prefix + "-" + random_token().substr(0, 12))).string();
    announce('+', folder);
    if (::mkdir(folder.c_str(), 0700) == 0) return folder;
    error = errno;
    announce('-', folder);  // not made by us: the guard must leave it
  }
  throw std::runtime_error("cannot create a scratch folder: " + std::string(std::strerror(error)));
}

}  // namespace

void announce_scratch_dirs_to(int fd) {
  if (fd >= 0) ::signal(SIGPIPE, SIG_IGN);
  announce_fd = fd;
}

std::string make_scratch_dir(const std::string& prefix, bool for_unprivileged_child) {
  std::string tmpl;
  if (announce_fd >= 0) {
    tmpl = announced_scratch_dir(prefix);
  } else {
    tmpl = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a scratch folder: " + std::string(std::strerror(errno)));
  }
  if (for_unprivileged_child && ::geteuid() == 0) {
    hand_to_nobody(tmpl);
  }
  return tmpl;
}

void remove_tree(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
  announce('-', path);
}

std::string random_token() {
  unsigned char bytes[16];
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  urandom.read(reinterpret_cast<char*>(bytes), sizeof bytes);
  std::string hex;
  for (unsigned char b : bytes) hex += fmt::format("{:02x}", b);
  return hex;
}

}  // namespace dynlab::grader
