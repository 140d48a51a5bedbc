// Unpacking a student's .zip with libarchive, entry by entry (see batch.hpp): no links, devices
// or unsafe paths, an entry count and size caps checked while reading (a zip's own size fields
// are the attacker's), and every file written new, with no link followed.
#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "dynlab/grader/batch.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// The entry's path split into its parts; throws when it is absolute or climbs out with "..".
std::vector<std::string> safe_parts(const std::string& zip, const std::string& path) {
  if (path.empty() || path[0] == '/' || path[0] == '\\' || path.find('\0') != std::string::npos)
    throw std::runtime_error(zip + " holds an absolute path: " + path);
  std::vector<std::string> parts;
  std::string part;
  for (std::istringstream in(path); std::getline(in, part, '/');) {
    if (part == ".." || part.find('\\') != std::string::npos)
      throw std::runtime_error(zip + " holds a path with ..: " + path);
    if (!part.empty() && part != ".") parts.push_back(part);
  }
  if (parts.size() > 8) throw std::runtime_error(zip + " holds a path nested too deep: " + path);
  return parts;
}

/// Creates the folders of parts[0..n) below dest, none of them a link (O_NOFOLLOW on each).
int open_parent(const std::string& dest, const std::vector<std::string>& parts, std::size_t n) {
  int dir = ::open(dest.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  for (std::size_t k = 0; k < n && dir >= 0; ++k) {
    ::mkdirat(dir, parts[k].c_str(), 0700);
    const int next = ::openat(dir, parts[k].c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    ::close(dir);
    dir = next;
  }
  return dir;
}

}  // namespace

void unpack_zip(const std::string& zip, const std::string& dest, const ZipLimits& limits) {
  const std::string name = fs::path(zip).filename().string();
  fs::create_directories(dest);
  const std::unique_ptr<archive, int (*)(archive*)> a(archive_read_new(), archive_read_free);
  archive_read_support_format_zip(a.get());
  if (archive_read_open_filename(a.get(), zip.c_str(), 1 << 16) != ARCHIVE_OK)
    throw std::runtime_error(name + " is not a readable zip file");
  std::size_t entries = 0, total = 0;
  archive_entry* entry = nullptr;
  for (int rc; (rc = archive_read_next_header(a.get(), &entry)) != ARCHIVE_EOF;) {
    if (rc < ARCHIVE_WARN) throw std::runtime_error(name + " is not a readable zip file: " + archive_error_string(a.get()));
    const char* raw = archive_entry_pathname(entry);
    const std::string path = raw ? raw : "";
    if (++entries > limits.entries) throw std::runtime_error(fmt::format("{} holds more than {} entries", name, limits.entries));
    const std::vector<std::string> parts = safe_parts(name, path);
    const mode_t type = archive_entry_filetype(entry);
    if (archive_entry_hardlink(entry) || type == AE_IFLNK)
      throw std::runtime_error(name + " holds a link (" + path + "): links are not unpacked");
    if (type != AE_IFREG && type != AE_IFDIR)
      throw std::runtime_error(name + " holds something that is neither a file nor a folder: " + path);
    if (parts.empty()) continue;
    const bool folder = type == AE_IFDIR;
    const int dir = open_parent(dest, parts, folder ? parts.size() : parts.size() - 1);
    if (dir < 0) throw std::runtime_error(name + ": cannot unpack " + path + " (a folder of it is a file or a link)");
    if (folder) {
      ::close(dir);
      continue;
    }
    const int fd = ::openat(dir, parts.back().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    ::close(dir);
    if (fd < 0) throw std::runtime_error(name + ": cannot unpack " + path + " (" + std::strerror(errno) + ", twice in the zip?)");
    std::size_t size = 0;
    char buf[65536];
    for (la_ssize_t got; (got = archive_read_data(a.get(), buf, sizeof buf)) != 0;) {
      if (got < 0) {
        ::close(fd);
        throw std::runtime_error(name + ": cannot unpack " + path + ": " + archive_error_string(a.get()));
      }
      size += static_cast<std::size_t>(got);
      total += static_cast<std::size_t>(got);
      if (size > limits.file_bytes || total > limits.total_bytes) {
        ::close(fd);
        throw std::runtime_error(fmt::format("{} is too large unpacked (more than {} KiB a file or {} KiB in all): {}",
                                             name, limits.file_bytes >> 10, limits.total_bytes >> 10, path));
      }
      if (::write(fd, buf, static_cast<std::size_t>(got)) != got) {
        ::close(fd);
        throw std::runtime_error(name + ": cannot write " + path);
      }
    }
    ::close(fd);
  }
}

}  // namespace dynlab::grader
