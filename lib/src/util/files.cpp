#include "dynlab/util/files.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

namespace dynlab {

namespace {

// The temporary files being written, for the signal handler: fixed slots, no allocation there.
constexpr int slots = 16;
char pending[slots][4096];
std::atomic<bool> in_use[slots];
std::mutex slot_mutex;
struct sigaction previous_int, previous_term;

void remove_pending(int sig) {
  for (int k = 0; k < slots; ++k)
    if (in_use[k].load()) ::unlink(pending[k]);
  ::sigaction(sig, sig == SIGINT ? &previous_int : &previous_term, nullptr);
  ::raise(sig);  // then what the program would have done
}

/// Installs remove_pending for SIGINT and SIGTERM where they are at their default now (a program
/// with handlers of its own, such as the grader, cleans up itself).
void install_handlers() {
  const std::lock_guard<std::mutex> lock(slot_mutex);
  struct sigaction sa {};
  sa.sa_handler = remove_pending;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction current {};
    if (::sigaction(sig, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    (sig == SIGINT ? previous_int : previous_term) = current;
    ::sigaction(sig, &sa, nullptr);
  }
}

/// A temporary file beside the target, removed by the destructor unless released.
class Temporary {
 public:
  explicit Temporary(const std::string& target) : path_(dir_of(target) + "/." + name_of(target) + ".tmp-XXXXXX") {
    install_handlers();
    fd_ = ::mkstemp(path_.data());
    if (fd_ < 0) {
      const int error = errno;
      const std::string message = "cannot write " + target + ": cannot create a temporary file beside it: " + std::strerror(error);
      // A folder that is not ours to write in is the user's wrong place, not a failing disk.
      if (error == EACCES || error == EPERM || error == ENOENT || error == ENOTDIR || error == EROFS)
        throw WriteRefused(message);
      throw WriteError(message);
    }
    const std::lock_guard<std::mutex> lock(slot_mutex);
    for (int k = 0; k < slots && slot_ < 0; ++k)
      if (!in_use[k].load() && path_.size() < sizeof pending[k]) {
        std::memcpy(pending[k], path_.c_str(), path_.size() + 1);
        in_use[k].store(true);
        slot_ = k;
      }
  }
  ~Temporary() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
    if (slot_ >= 0) in_use[slot_].store(false);
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  void close() {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw std::system_error(errno, std::generic_category());
  }
  void renamed() { renamed_ = true; }
  /// Opens the temporary path anew (no link followed; a regular file only, else fd() < 0).
  void reopen() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = ::open(path_.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    struct stat st {};
    if (fd_ >= 0 && (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))) {
      ::close(fd_);
      fd_ = -1;
    }
  }

 private:
  static std::string dir_of(const std::string& p) {
    const auto slash = p.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "" : p.substr(0, slash);
  }
  static std::string name_of(const std::string& p) {
    const auto slash = p.rfind('/');
    return slash == std::string::npos ? p : p.substr(slash + 1);
  }
  std::string path_;
  int fd_ = -1;
  int slot_ = -1;
  bool renamed_ = false;
};

WriteError fail(const std::string& path, const std::string& why) { return WriteError("cannot write " + path + ": " + why); }
WriteRefused refuse(const std::string& path, const std::string& why) {
  return WriteRefused("cannot write " + path + ": " + why);
}

/// The mode the written file gets: the existing file's, else what a new file would get.
mode_t target_mode(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) return st.st_mode & 07777;
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return 0666 & ~mask;
}

/// Flushes the temporary file, gives it the target's mode and renames it over the target.
void commit(Temporary& tmp, const std::string& path) {
  check_writable_target(path);  // again: it may have changed while the contents were made
  if (::fchmod(tmp.fd(), target_mode(path)) != 0) throw fail(path, std::string("chmod failed: ") + std::strerror(errno));
  if (::fsync(tmp.fd()) != 0) throw fail(path, std::string("flush failed: ") + std::strerror(errno));
  try {
    tmp.close();
  } catch (const std::system_error& e) {
    throw fail(path, std::string("flush failed: ") + e.what());
  }
  if (::rename(tmp.path().c_str(), path.c_str()) != 0) throw fail(path, std::string("rename failed: ") + std::strerror(errno));
  tmp.renamed();
}

}  // namespace

void check_writable_target(const std::string& path) {
  if (path.empty() || path.back() == '/') throw refuse(path, "it names no file");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // a new file
    throw refuse(path, std::strerror(errno));  // a part of the path is a file, or not ours to search
  }
  if (S_ISLNK(st.st_mode)) throw refuse(path, "it is a symbolic link (write to its target itself)");
  if (S_ISDIR(st.st_mode)) throw refuse(path, "it is a folder");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) throw refuse(path, "it is a device, not a file");
  if (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) throw refuse(path, "it is a FIFO or socket, not a file");
  if (!S_ISREG(st.st_mode)) throw refuse(path, "it is not a regular file");
  if ((st.st_mode & 0222) == 0) throw refuse(path, "it is read-only");
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  check_writable_target(path);
  Temporary tmp(path);
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t w = ::write(tmp.fd(), contents.data() + done, contents.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw fail(path, std::string("write failed: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(w);
  }
  commit(tmp, path);
}

void write_file_atomically_with(const std::string& path, const std::function<void(const std::string&)>& produce) {
  check_writable_target(path);
  Temporary tmp(path);
  produce(tmp.path());
  tmp.reopen();  // produce may have replaced the file (zip writes a new one): flush what is there now
  if (tmp.fd() < 0) throw fail(path, "the temporary file was not written as a file");
  commit(tmp, path);
}

namespace {

std::runtime_error read_error(const std::string& path, const std::string& why) {
  return std::runtime_error("cannot read " + path + ": " + why);
}

std::runtime_error too_large(const std::string& path, std::size_t max_bytes) {
  return read_error(path, "larger than " + std::to_string(max_bytes >> 10) + " KiB");
}

/// A read-only descriptor of a regular file (a FIFO is not waited for, a device not read).
class RegularFile {
 public:
  RegularFile(const std::string& path, std::size_t max_bytes) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) throw read_error(path, std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw read_error(path, S_ISDIR(st.st_mode) ? "it is a folder, not a file" : "it is not a regular file (a device or FIFO?)");
    }
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ > max_bytes) {
      ::close(fd_);
      throw too_large(path, max_bytes);
    }
  }
  ~RegularFile() { ::close(fd_); }
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;
  std::size_t size() const { return size_; }
  /// The next bytes into buf (0 at the end).
  std::size_t read(char* buf, std::size_t capacity) {
    while (true) {
      const ssize_t got = ::read(fd_, buf, capacity);
      if (got >= 0) return static_cast<std::size_t>(got);
      if (errno != EINTR) throw read_error(path_, std::strerror(errno));
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

}  // namespace

std::string read_file(const std::string& path, std::size_t max_bytes) {
  RegularFile file(path, max_bytes);
  std::string out;
  out.reserve(file.size());
  char buf[65536];
  for (std::size_t got; (got = file.read(buf, sizeof buf)) != 0;) {
    out.append(buf, got);
    if (out.size() > max_bytes) throw too_large(path, max_bytes);  // it grew while read
  }
  return out;
}

void for_each_line(const std::string& path, const std::function<bool(const std::string& line)>& each,
                   std::size_t max_bytes) {
  RegularFile file(path, max_bytes);
  std::string line;
  std::size_t total = 0;
  char buf[65536];
  for (std::size_t got; (got = file.read(buf, sizeof buf)) != 0;) {
    total += got;
    if (total > max_bytes) throw too_large(path, max_bytes);
    for (std::size_t k = 0; k < got; ++k) {
      if (buf[k] != '\n') {
        line.push_back(buf[k]);
        continue;
      }
      if (!each(line)) return;
      line.clear();
    }
  }
  if (!line.empty()) each(line);
}

}  // namespace dynlab
