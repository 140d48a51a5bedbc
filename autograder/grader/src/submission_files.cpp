#include "dynlab/grader/submission_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace dynlab::grader {

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string read_submission_file(const std::string& dir, const std::string& name) {
  const std::string path = dir + "/" + name;
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) throw RefusedFile("the submission has no " + name + " (expected in " + dir + ")");
  if (!S_ISREG(st.st_mode))
    throw RefusedFile(name + " is " + kind_of(st.st_mode) + ", not a file: submit the source file itself");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw RefusedFile("cannot open " + name + ": " + std::strerror(errno));
  // What was opened is what is checked: a file swapped for a link meanwhile is caught here.
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw RefusedFile(name + " is " + kind_of(st.st_mode) + ", not a file: submit the source file itself");
  }
  if (static_cast<std::size_t>(st.st_size) > max_source_bytes) {
    ::close(fd);
    throw RefusedFile(name + " is larger than " + std::to_string(max_source_bytes >> 10) + " KiB");
  }
  std::string out;
  char buf[65536];
  for (ssize_t got; (got = ::read(fd, buf, sizeof buf)) != 0;) {
    if (got < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      throw RefusedFile("cannot read " + name + ": " + std::strerror(errno));
    }
    out.append(buf, static_cast<std::size_t>(got));
    if (out.size() > max_source_bytes) {
      ::close(fd);
      throw RefusedFile(name + " is larger than " + std::to_string(max_source_bytes >> 10) + " KiB");
    }
  }
  ::close(fd);
  return out;
}

void write_new_file(const std::string& dir, const std::string& name, const std::string& contents, unsigned mode) {
  const std::string path = dir + "/" + name;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t w = ::write(fd, contents.data() + done, contents.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(w);
  }
  ::fchmod(fd, mode);  // whatever the umask
  ::close(fd);
}

}  // namespace dynlab::grader
