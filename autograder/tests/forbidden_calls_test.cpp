// Per-assignment forbidden calls (autograder/forbidden-calls.txt): the data file is read with
// file:line:column errors, and a submission that calls lib's own version of the function its
// assignment asks for (with_payload for payload(), jtraj for jtraj_seconds()) is refused before
// it runs, naming the call; the model answers, which do not, are built as before.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "dynlab/grader/build.hpp"
#include "dynlab/grader/forbidden_calls.hpp"
#include "dynlab/util/files.hpp"
#include "own_folder.hpp"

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
