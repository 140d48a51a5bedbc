// The report's pictures made once per content (render_cache.hpp): a memory map, and a folder the
// processes of a batch share, one file per key (named by the key's FNV-1a hash, holding the key
// itself so that a collision is seen), each made under an exclusive flock on its own lock file.
#include "dynlab/grader/render_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "dynlab/util/files.hpp"

namespace dynlab::grader {

namespace {

/// Pictures kept in memory before the map starts again (a report has a few; a process grades one
/// student, or a benchmark many).
constexpr std::size_t memory_entries = 256;

std::map<std::string, std::vector<unsigned char>>& memory() {
  static std::map<std::string, std::vector<unsigned char>> pictures;
  return pictures;
}

RenderCounts counts;
std::string shared_folder;

std::string file_name(const std::string& key) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits
  for (const char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char name[24];
  std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(h));
  return name;
}

/// The stored form: the key's length, a newline, the key, the picture's bytes.
std::string stored(const std::string& key, const std::vector<unsigned char>& bytes) {
  return std::to_string(key.size()) + "\n" + key + std::string(bytes.begin(), bytes.end());
}

/// The picture of `key` in the file, if the file holds that key.
std::optional<std::vector<unsigned char>> read_stored(const std::string& path, const std::string& key) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  const std::string text = read_file(path);
  const std::string head = std::to_string(key.size()) + "\n";
  if (text.compare(0, head.size(), head) != 0 || text.compare(head.size(), key.size(), key) != 0)
    return std::nullopt;
  return std::vector<unsigned char>(text.begin() + static_cast<std::ptrdiff_t>(head.size() + key.size()), text.end());
}

/// An exclusive lock on a file of the shared folder, released when it goes out of scope.
class FolderLock {
 public:
  explicit FolderLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600)) {
    if (fd_ >= 0)
      while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

std::vector<unsigned char> remember(const std::string& key, std::vector<unsigned char> bytes) {
  if (memory().size() >= memory_entries) memory().clear();
  memory()[key] = bytes;
  return bytes;
}

std::vector<unsigned char> render_counted(const std::function<std::vector<unsigned char>()>& render) {
  std::vector<unsigned char> bytes = render();
  ++counts.renders;
  return bytes;
}

}  // namespace

std::vector<unsigned char> cached_render(const std::string& key,
                                         const std::function<std::vector<unsigned char>()>& render) {
  if (const auto it = memory().find(key); it != memory().end()) {
    ++counts.reused;
    return it->second;
  }
  if (shared_folder.empty()) return remember(key, render_counted(render));
  const std::string path = shared_folder + "/" + file_name(key);
  const FolderLock lock(path + ".lock");  // a second process wanting this key waits for the first
  if (std::optional<std::vector<unsigned char>> found = read_stored(path, key)) {
    ++counts.reused;
    return remember(key, std::move(*found));
  }
  std::vector<unsigned char> bytes = render_counted(render);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) write_file_atomically(path, stored(key, bytes));  // a collision keeps the first
  return remember(key, std::move(bytes));
}

RenderCounts render_counts() { return counts; }

void set_shared_render_folder(const std::string& folder) { shared_folder = folder; }

std::string exact_key(const std::vector<double>& values) {
  std::string s;
  char number[40];
  for (const double v : values) {
    std::snprintf(number, sizeof number, "%a ", v);
    s += number;
  }
  return s;
}

}  // namespace dynlab::grader
