#include "lesson_figures.hpp"

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <memory>
#include <vector>

#include "fixture_folder.hpp"
#include "run_support.hpp"

namespace fs = std::filesystem;

namespace dynlab::test {

namespace {

const char* const fixture = "lesson-figures";

/// The lessons that draw figures, and the generator's figures the tests compare them with.
const std::vector<std::string> lessons = {
    "lesson-rigid-body-acceleration", "lesson-inertia-tensors", "lesson-newton-euler",
    "lesson-equations-of-motion",     "lesson-lagrange",        "lesson-statics",
    "lesson-trajectory-torques"};
const std::vector<std::string> generator_figures = {
    "rigid-body",     "box-inertia",     "puma-qn",        "inertia-qn",      "coriolis-qn",
    "payload-effect", "gravity-torques", "ne-vs-lagrange", "two-link-statics"};

/// One run's command line: the program and its arguments before the output folder's.
struct Command {
  std::string program, before_folder, after_folder;
};
Command lesson_command(const std::string& lesson) {
  return {lesson, "--figures", ""};
}
/// Every generator figure the tests read, in one run (one process, one figures::Context).
Command generator_command() {
  std::string only;
  for (const std::string& figure : generator_figures) only += (only.empty() ? "" : ",") + figure;
  return {"figures", "--out", "--only " + only + " --format png"};
}

/// Runs the command with its figures into root/key, its exit code and stderr beside them.
void make(const fs::path& root, const std::string& key, const Command& c) {
  const Run r =
      run(c.program, c.before_folder + " " + (root / key).string() + " " + c.after_folder);
  write_file_atomically(root / (key + ".exit-code"), std::to_string(r.exit_code) + "\n");
  write_file_atomically(root / (key + ".stderr"), r.err);
}

FiguresRun read(const fs::path& root, const std::string& key) {
  FiguresRun r;
  r.folder = root / key;
  const std::string code = file_bytes(root / (key + ".exit-code"));
  r.exit_code = code.empty() ? -1 : std::stoi(code);
  r.err = file_bytes(root / (key + ".stderr"));
  return r;
}

int png_exit_code(const fs::path& root, const std::string& key) {
  const FiguresRun r = read(root, key);
  INFO(key << "\nstderr: " << r.err);
  return r.exit_code;
}

/// This process's own folder for the runs, when no fixture was made for it; removed at exit.
struct OwnRoot {
  fs::path dir =
      fs::temp_directory_path() / ("dynlab-lesson-figures-" + std::to_string(::getpid()));
  OwnRoot() { fs::create_directories(dir); }
  ~OwnRoot() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

/// The run `key` from the fixture, or made once by this process.
const FiguresRun& figures_run(const std::string& key, const std::vector<std::string>& listed,
                              const Command& c) {
  INFO(key << " is not among the runs the fixture " << fixture << " makes (lesson_figures.cpp)");
  REQUIRE(std::find(listed.begin(), listed.end(), key.substr(key.find('/') + 1)) != listed.end());
  static std::map<std::string, FiguresRun> made;
  if (const auto at = made.find(key); at != made.end()) return at->second;
  fs::path root = fixture_folder(fixture);
  if (root.empty()) {
    static const OwnRoot own;
    root = own.dir;
    fs::create_directories((root / key).parent_path());
    make(root, key, c);
  }
  return made[key] = read(root, key);
}

}  // namespace

const FiguresRun& lesson_default_figures(const std::string& lesson) {
  return figures_run("lessons/" + lesson, lessons, lesson_command(lesson));
}

const FiguresRun& generator_figure(const std::string& figure) {
  INFO(figure << " is not among the generator's figures the fixture " << fixture
              << " draws (lesson_figures.cpp)");
  REQUIRE(std::find(generator_figures.begin(), generator_figures.end(), figure) !=
          generator_figures.end());
  return figures_run("generator", {"generator"}, generator_command());
}

void set_up_lesson_figures() {
  const fs::path root = fresh_fixture_folder(fixture);
  fs::create_directories(root / "lessons");
  for (const std::string& lesson : lessons) make(root, "lessons/" + lesson, lesson_command(lesson));
  make(root, "generator", generator_command());
  // Each ran cleanly (the tests check it again, where they read it).
  for (const std::string& lesson : lessons) CHECK(png_exit_code(root, "lessons/" + lesson) == 0);
  CHECK(png_exit_code(root, "generator") == 0);
}

std::string png_of(const FiguresRun& r, const std::string& figure) {
  INFO(r.folder.string() << "\nstderr: " << r.err);
  CHECK(r.exit_code == 0);
  return file_bytes(r.folder / (figure + ".png"));
}

}  // namespace dynlab::test
