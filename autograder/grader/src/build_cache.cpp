#include "dynlab/grader/build_cache.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "dynlab/examples/keyed_prf.hpp"
#include "dynlab/grader/build_stamp.hpp"
#include "dynlab/grader/forbidden_calls.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/grader/submission_files.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// A harness is a few megabytes; anything far larger in the cache is not one of ours.
constexpr std::size_t harness_read_limit = std::size_t(256) << 20;

std::mutex dir_mutex;
std::string configured_dir;  // set_build_cache_dir's, or DYNLAB_GRADER_BUILD_CACHE's once checked
bool configured = false;

/// The folder must be a real folder of this process's user (a link could point the cache, and so
/// the harnesses it hands out, anywhere).
void check_own_folder(const std::string& dir) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) throw std::runtime_error("the build cache " + dir + " cannot be read");
  if (S_ISLNK(st.st_mode)) throw std::runtime_error("the build cache " + dir + " is a symbolic link: name the folder itself");
  if (!S_ISDIR(st.st_mode)) throw std::runtime_error("the build cache " + dir + " is not a folder");
  if (st.st_uid != ::geteuid()) throw std::runtime_error("the build cache " + dir + " belongs to another user");
}

/// The grader's own executable, its size and time: its checks decided that the build may run.
std::string this_grader() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "grader unknown\n";
  const auto bytes = fs::file_size(exe, ec);
  const auto modified = fs::last_write_time(exe, ec).time_since_epoch().count();
  return fmt::format("grader {} {} {}\n", exe.string(), bytes, modified);
}

/// The entry's folder name: the first 16 bytes, in hex, of a SHA-256 of everything that decided
/// the build but the files it read: the recipe, the conditions of its checks, the assignment's
/// forbidden calls and the grader itself (the full stamp is compared too: a collision is a miss).
std::string entry_name(const Assignment& a, const std::map<std::string, std::string>& sources,
                       const std::string& conditions) {
  std::string key = build_recipe(a, sources) + conditions + "\n" + this_grader();
  for (const ForbiddenCall& f : forbidden_calls(a.name)) key += "forbidden " + f.function + "\n";
  const examples::Sha256Digest digest = examples::hmac_sha256("dynlab build cache", key);
  std::string name;
  for (std::size_t i = 0; i < 16; ++i) name += fmt::format("{:02x}", digest[i]);
  return name;
}

bool is_regular(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}

}  // namespace

void set_build_cache_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) {
    if (!fs::create_directories(dir, ec) && ec) throw std::runtime_error("cannot make the build cache " + dir + ": " + ec.message());
    ::chmod(dir.c_str(), 0700);
  }
  check_own_folder(dir);
  const std::lock_guard<std::mutex> lock(dir_mutex);
  configured_dir = fs::absolute(dir).string();
  configured = true;
}

std::string build_cache_dir() {
  {
    const std::lock_guard<std::mutex> lock(dir_mutex);
    if (configured) return configured_dir;
  }
  const char* env = std::getenv("DYNLAB_GRADER_BUILD_CACHE");
  if (env == nullptr || *env == '\0') {
    const std::lock_guard<std::mutex> lock(dir_mutex);
    configured = true;
    return configured_dir;
  }
  set_build_cache_dir(env);
  return build_cache_dir();
}

bool take_cached_build(const Assignment& a, const std::map<std::string, std::string>& sources,
                       const std::string& conditions, const std::string& work_dir) {
  const std::string dir = build_cache_dir();
  if (dir.empty()) return false;
  const fs::path entry = fs::path(dir) / entry_name(a, sources, conditions);
  std::error_code ec;
  if (fs::symlink_status(entry, ec).type() != fs::file_type::directory) return false;
  if (!is_regular(entry / "harness") || !is_regular(entry / build_stamp_file)) return false;
  try {
    if (read_file((entry / build_stamp_file).string()) != build_stamp(a, sources, entry.string())) return false;
    write_new_file(work_dir, "harness", read_file((entry / "harness").string(), harness_read_limit), 0755);
  } catch (const std::exception&) {
    return false;  // unreadable: built as if there were none
  }
  return true;
}

void keep_build(const Assignment& a, const std::map<std::string, std::string>& sources, const std::string& conditions,
                const std::string& work_dir) {
  const std::string dir = build_cache_dir();
  if (dir.empty()) return;
  const fs::path entry = fs::path(dir) / entry_name(a, sources, conditions);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(entry, ec))) return;
  std::string temp = (fs::path(dir) / (".new-" + entry.filename().string() + "-XXXXXX")).string();
  if (::mkdtemp(temp.data()) == nullptr) return;
  try {
    for (const std::string& file : a.files())
      write_new_file(temp, file + ".d", read_file((fs::path(work_dir) / (file + ".d")).string()), 0600);
    write_new_file(temp, "harness", read_file((fs::path(work_dir) / "harness").string(), harness_read_limit), 0755);
    write_new_file(temp, build_stamp_file, build_stamp(a, sources, temp), 0600);
    // RENAME_NOREPLACE: an entry another grading put there meanwhile stays, this one goes.
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, entry.c_str(), RENAME_NOREPLACE) == 0) return;
  } catch (const std::exception&) {
  }
  remove_tree(temp);
}

}  // namespace dynlab::grader
