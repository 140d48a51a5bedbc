// The support layer's one atomic write and its reader: nothing half-written, nothing that is not
// ours replaced (a symbolic link, a read-only file, a FIFO: in a temporary folder, never a real
// device), the mode kept, and no temporary file left by a failure, a full disk or SIGTERM.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dynlab-files-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Only `expected` is left in dir: no temporary file beside it.
void only(const fs::path& dir, std::initializer_list<std::string> expected) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  CHECK(names == std::set<std::string>(expected));
}

mode_t mode_of(const fs::path& p) {
  struct stat st {};
  ::lstat(p.c_str(), &st);
  return st.st_mode & 07777;
}

}  // namespace

TEST_CASE("write_file_atomically writes, replaces and keeps the file's mode", "[files]") {
  const fs::path d = fresh_dir("plain");
  const std::string f = (d / "out.txt").string();
  dynlab::write_file_atomically(f, "one");
  CHECK(slurp(f) == "one");
  ::chmod(f.c_str(), 0600);
  dynlab::write_file_atomically(f, "two");
  CHECK(slurp(f) == "two");
  CHECK(mode_of(f) == 0600);
  only(d, {"out.txt"});
  fs::remove_all(d);
}

TEST_CASE("write_file_atomically refuses what is not ours to replace", "[files]") {
  const fs::path d = fresh_dir("refuse");
  { std::ofstream(d / "target.txt") << "keep"; }
  fs::create_symlink(d / "target.txt", d / "link.txt");
  { std::ofstream(d / "readonly.txt") << "keep"; }
  ::chmod((d / "readonly.txt").c_str(), 0444);
  REQUIRE(::mkfifo((d / "fifo").c_str(), 0644) == 0);
  fs::create_directory(d / "folder");
  const std::pair<const char*, const char*> cases[] = {
      {"link.txt", "symbolic link"}, {"readonly.txt", "read-only"}, {"fifo", "FIFO"}, {"folder", "folder"}};
  for (const auto& [name, why] : cases) {
    INFO(name);
    try {
      dynlab::write_file_atomically((d / name).string(), "replaced");
      FAIL("written");
    } catch (const dynlab::WriteError& e) {
      CHECK_THAT(e.what(), Catch::Contains(why) && Catch::Contains((d / name).string()));
    }
    CHECK_THROWS_AS(dynlab::write_file_atomically_with((d / name).string(), [](const std::string& tmp) {
                      std::ofstream(tmp) << "replaced";
                    }),
                    dynlab::WriteError);
  }
  CHECK(fs::is_symlink(d / "link.txt"));
  CHECK(slurp(d / "target.txt") == "keep");
  CHECK(slurp(d / "readonly.txt") == "keep");
  CHECK(mode_of(d / "readonly.txt") == 0444);
  CHECK(fs::is_fifo(d / "fifo"));
  only(d, {"target.txt", "link.txt", "readonly.txt", "fifo", "folder"});
  fs::remove_all(d);
}

TEST_CASE("no temporary file is left by a failing producer, a full disk or SIGTERM", "[files]") {
  const fs::path d = fresh_dir("leftovers");
  const std::string f = (d / "out.pdf").string();
  CHECK_THROWS(dynlab::write_file_atomically_with(f, [](const std::string&) { throw std::runtime_error("no"); }));
  only(d, {});
  // A full disk, as a file-size limit in a child process: the write fails, nothing is left.
  pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit small{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &small);
    try {
      dynlab::write_file_atomically(f, std::string(1 << 20, 'x'));
    } catch (const dynlab::WriteError&) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WEXITSTATUS(status) == 3);
  only(d, {});
  // SIGTERM while the contents are being made: the process ends, the temporary file with it.
  const fs::path started = d / "started";
  pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::signal(SIGTERM, SIG_DFL);  // as in a program of ours (the test framework has its own handler)
    dynlab::write_file_atomically_with(f, [&](const std::string& tmp) {
      std::ofstream(tmp) << "half";
      std::ofstream(started.string()) << 1;
      ::sleep(30);
    });
    ::_exit(0);
  }
  for (int k = 0; k < 500 && !fs::exists(started); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGTERM);
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  fs::remove(started);
  only(d, {});
  fs::remove_all(d);
}

TEST_CASE("read_file reads regular files only, within a size", "[files]") {
  const fs::path d = fresh_dir("read");
  { std::ofstream(d / "f.txt") << "hello"; }
  CHECK(dynlab::read_file((d / "f.txt").string()) == "hello");
  CHECK_THROWS_WITH(dynlab::read_file((d / "f.txt").string(), 3), Catch::Contains("larger than"));
  REQUIRE(::mkfifo((d / "fifo").c_str(), 0644) == 0);
  CHECK_THROWS_WITH(dynlab::read_file((d / "fifo").string()), Catch::Contains("not a regular file"));  // at once, not blocking
  CHECK_THROWS_WITH(dynlab::read_file(d.string()), Catch::Contains("folder"));
  fs::remove_all(d);
}
