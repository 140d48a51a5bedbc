// Per-assignment forbidden calls (autograder/forbidden-calls.txt): the data file is read with
// file:line:column errors, and a submission that calls lib's own version of the function its
// assignment asks for (with_payload for payload(), jtraj for jtraj_seconds()) is refused before
// it runs, naming the call; the model answers, which do not, are built as before.
#include <stdio.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "dynlab/grader/build.hpp"
#include "dynlab/grader/forbidden_calls.hpp"
#include "dynlab/util/files.hpp"
#include "own_folder.hpp"
#include "test_paths.hpp"

using namespace dynlab::grader;
namespace fs = std::filesystem;

namespace {

/// The tests' folder, removed when the test exits (a passing run leaves nothing in /tmp).
const dynlab::test::OwnFolder own("dynlab-forbidden-calls");
const fs::path& scratch = own.path;

/// The model answer of `assignment` with each `from` replaced by its `to`, built as a submission.
BuildResult build_changed(const std::string& assignment, const std::string& stem,
                          const std::vector<std::pair<std::string, std::string>>& changes) {
  std::string text = dynlab::read_file(std::string(DYNLAB_SOURCE_DIR) + "/solutions/" + assignment + "/" + stem + ".cpp");
  for (const auto& [from, to] : changes) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  static int builds = 0;  // each build its own folders: the grader never writes over a file
  const std::string id = assignment + "-" + std::to_string(++builds);
  const fs::path submission = scratch / (id + "-submission"), work = scratch / (id + "-work");
  fs::create_directories(submission);
  fs::create_directories(work);
  fs::permissions(work, fs::perms::owner_all);
  dynlab::write_file_atomically((submission / (stem + ".cpp")).string(), text);
  return build_submission(find_assignment(assignment), submission.string(), work.string());
}

}  // namespace

TEST_CASE("the forbidden-calls file names known assignments and dynlab functions, and a bad line names file:line:column",
          "[autograder][forbidden]") {
  const std::vector<ForbiddenCall> shipped = read_forbidden_calls(forbidden_calls_file());
  REQUIRE(shipped.size() >= 2);
  CHECK(forbidden_calls("toolbox-dynamics").at(0).function == "dynlab::with_payload");
  CHECK(forbidden_calls("trajectory-torques").at(0).function == "dynlab::jtraj");
  CHECK(forbidden_calls("newton-euler").empty());
  fs::create_directories(scratch);
  const std::string bad = (scratch / "bad.txt").string();
  for (const auto& [text, where] : {std::pair{"# ok\nstatics dynlab::jacob0\n", ":2:1:"},
                                    std::pair{"no-such-assignment dynlab::jtraj why\n", ":1:1:"},
                                    std::pair{"statics   jacob0 why\n", ":1:11:"},
                                    std::pair{"statics dynlab::jacob0(int) why\n", ":1:9:"}}) {
    INFO(text);
    dynlab::write_file_atomically(bad, text);
    CHECK_THROWS_WITH(read_forbidden_calls(bad), Catch::StartsWith(bad + where));
  }
}

TEST_CASE("a submission that calls lib's with_payload or jtraj for its own payload or jtraj_seconds is refused",
          "[autograder][forbidden]") {
  const BuildResult payload =
      build_changed("toolbox-dynamics", "toolbox_dynamics",
                    {{"  LinkDynamics& last = robot.links.back().dyn;",
                      "  return with_payload(robot, m, p);\n  LinkDynamics& last = robot.links.back().dyn;"}});
  CHECK_FALSE(payload.ok);
  CHECK(payload.stage == "symbols");
  CHECK_THAT(payload.message, Catch::Contains("dynlab::with_payload(") && Catch::Contains("payload() this assignment"));
  const BuildResult timed =
      build_changed("trajectory-torques", "trajectory_torques",
                    {{"#include <cmath>", "#include <cmath>\n#include \"dynlab/kinematics/jtraj.hpp\""},
                     {"  const Motion m = jtraj_seconds(q0, q1, t);",
                      "  const Trajectory lib = jtraj(q0, q1, t);\n  const Motion m{lib.q, lib.qd, lib.qdd};"}});
  CHECK_FALSE(timed.ok);
  CHECK_THAT(timed.message, Catch::Contains("dynlab::jtraj(") && Catch::Contains("jtraj_seconds()"));
  // The same change that calls nothing forbidden builds: the refusal is the call's, not the edit's.
  const BuildResult allowed =
      build_changed("trajectory-torques", "trajectory_torques",
                    {{"#include <cmath>", "#include <cmath>\n#include \"dynlab/kinematics/jtraj.hpp\""}});
  INFO(allowed.message);
  CHECK(allowed.ok);
  fs::remove_all(scratch);
}

namespace {

/// A command's standard output (the test's own tools on the build's own archives).
std::string output_of(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[1 << 16];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, got);
  REQUIRE(::pclose(pipe) == 0);
  return out;
}

}  // namespace

TEST_CASE("lib's archives' defined symbols read by readelf are exactly nm's T W D B R V", "[autograder][forbidden]") {
  // The symbol check once ran nm --defined-only --extern-only on lib's dynamics archive in every
  // grading process; readelf gives the same set for a tenth of the time. Compared on every archive
  // of lib a harness links with, each holding functions, weak inline ones and data.
  std::vector<std::string> archives;
  for (const std::string& l : toolchain().link_libraries)
    if (l.size() > 2 && l.compare(l.size() - 2, 2, ".a") == 0 && fs::path(l).filename().string().rfind("libdynlab_", 0) == 0)
      archives.push_back(l);
  REQUIRE(std::find(archives.begin(), archives.end(), toolchain().dynamics_library) != archives.end());
  std::size_t weak = 0;
  for (const std::string& archive : archives) {
    INFO(archive);
    std::set<std::string> by_nm;
    std::istringstream nm(output_of("nm --defined-only --extern-only --format=posix '" + archive + "'"));
    for (std::string line; std::getline(nm, line);) {
      std::istringstream fields(line);
      std::string name, type;
      fields >> name >> type;
      if (type == "T" || type == "W" || type == "D" || type == "B" || type == "R" || type == "V") by_nm.insert(name);
      weak += type == "W" || type == "V";
    }
    const std::set<std::string> by_readelf = archive_defined_symbols(output_of("readelf -SsW '" + archive + "'"));
    std::vector<std::string> only_nm, only_readelf;
    std::set_difference(by_nm.begin(), by_nm.end(), by_readelf.begin(), by_readelf.end(), std::back_inserter(only_nm));
    std::set_difference(by_readelf.begin(), by_readelf.end(), by_nm.begin(), by_nm.end(), std::back_inserter(only_readelf));
    for (const std::string& s : only_nm) UNSCOPED_INFO("nm only: " << s);
    for (const std::string& s : only_readelf) UNSCOPED_INFO("readelf only: " << s);
    CHECK(only_nm.empty());
    CHECK(only_readelf.empty());
    CHECK(by_nm.size() > 0);
  }
  CHECK(weak > 0);  // the weak symbols' rule was tried on real ones
  // What nm leaves out even when defined and global: an ifunc (nm's i), a GNU unique object (u), a
  // symbol in a section outside the program's image (no A flag), an absolute and a common one.
  const std::string text =
      "File: x.a(y.o)\n"
      "  [Nr] Name Type Address Off Size ES Flg Lk Inf Al\n"
      "  [ 0]                   NULL            0000000000000000 000000 000000 00      0   0  0\n"
      "  [ 1] .text             PROGBITS        0000000000000000 000040 000010 00  AX  0   0 16\n"
      "  [ 2] .note.x           NOTE            0000000000000000 000050 000010 00      0   0  4\n"
      "  [ 3] .bss              NOBITS          0000000000000000 000060 000008 00  WA  0   0  8\n"
      "     1: 0000000000000000    16 FUNC    GLOBAL DEFAULT    1 kept_function\n"
      "     2: 0000000000000000    16 FUNC    WEAK   DEFAULT    1 kept_weak\n"
      "     3: 0000000000000000     8 OBJECT  GLOBAL DEFAULT    3 kept_bss\n"
      "     4: 0000000000000000    16 IFUNC   GLOBAL DEFAULT    1 an_ifunc\n"
      "     5: 0000000000000000     8 OBJECT  UNIQUE DEFAULT    3 a_unique\n"
      "     6: 0000000000000000     4 OBJECT  GLOBAL DEFAULT    2 in_a_note\n"
      "     7: 0000000000000000     0 NOTYPE  GLOBAL DEFAULT  ABS an_absolute\n"
      "     8: 0000000000000008     8 OBJECT  GLOBAL DEFAULT  COM a_common\n"
      "     9: 0000000000000000     0 NOTYPE  GLOBAL DEFAULT  UND undefined\n"
      "    10: 0000000000000000     0 FUNC    LOCAL  DEFAULT    1 a_local\n"
      "File: x.a(z.o)\n"
      "  [ 1] .text             PROGBITS        0000000000000000 000040 000010 00      0   0 16\n"
      "     1: 0000000000000000    16 FUNC    GLOBAL DEFAULT    1 not_loaded_in_z\n";
  CHECK(archive_defined_symbols(text) == std::set<std::string>{"kept_bss", "kept_function", "kept_weak"});
}
