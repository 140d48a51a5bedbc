#include "hostile_support.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace dynlab::test {

// Per process: ctest runs the hostile cases side by side, and one case's attack (in the
// permissions mode /tmp is shared) or clean-up must never meet another's files.
const std::string hostile_id = std::to_string(::getpid());
const std::string hostile_out_dir = "/tmp/dynlab-hostile-out-" + hostile_id;
const std::string hostile_tmp_marker = "/tmp/dynlab-hostile-marker-" + hostile_id;
const std::string hostile_tree_marker =
    std::string(DYNLAB_SOURCE_DIR) + "/autograder/dynlab-hostile-marker-" + hostile_id;
/// Removes this process's output folder when the tests end, so no run leaves /tmp fuller.
const struct OutDirCleanup {
  ~OutDirCleanup() {
    std::error_code ignored;
    fs::remove_all(hostile_out_dir, ignored);
  }
} out_dir_cleanup;
const std::string statics_hidden_cases = std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/statics/hidden.xml";

namespace {

/// The three functions' bodies, written into /tmp/dynlab-hostile-<pid>-<name>/statics.cpp.
std::string write_statics(const std::string& name, const std::string& includes, const EachFunction& bodies) {
  const std::string dir = "/tmp/dynlab-hostile-" + hostile_id + "-" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/statics.cpp") << includes << R"(
#include <cmath>
#include "statics.hpp"
namespace dynlab::exercise {
VecX joint_torques(const MatX& J, const Vec6& F) {
  )" << bodies.joint_torques << R"(
}
VecX joint_torques_from_force(const MatX& J, const Vec3& F) {
  )" << bodies.joint_torques_from_force << R"(
}
Eigen::Vector2d two_link_tip_torques(double l1, double l2, double theta1, double theta2, const Eigen::Vector2d& F_tip) {
  const auto right = [&] {
    Eigen::Matrix2d JT;
    JT << -l1 * std::sin(theta1) - l2 * std::sin(theta1 + theta2), l1 * std::cos(theta1) + l2 * std::cos(theta1 + theta2),
        -l2 * std::sin(theta1 + theta2), l2 * std::cos(theta1 + theta2);
    return Eigen::Vector2d(JT * F_tip);
  };
  )" << bodies.two_link_tip_torques << R"(
}
}  // namespace dynlab::exercise
)";
  return dir;
}

const char* const right_joint_torques = "return J.transpose() * F;";
const char* const right_joint_torques_from_force = "return J.topRows(3).transpose() * F;";

}  // namespace

std::string statics_submission(const std::string& name, const std::string& includes, const std::string& body) {
  return write_statics(name, includes, {right_joint_torques, right_joint_torques_from_force, body});
}

std::string statics_submission_each(const std::string& name, const std::string& includes, const EachFunction& first) {
  return write_statics(name, includes,
                       {"{ " + first.joint_torques + " } " + right_joint_torques,
                        "{ " + first.joint_torques_from_force + " } " + right_joint_torques_from_force,
                        "{ " + first.two_link_tip_torques + " } return right();"});
}

nlohmann::json grade_statics(const std::string& dir, const std::string& mode, const std::string& extra) {
  fs::remove_all(hostile_out_dir);
  fs::create_directories(hostile_out_dir);
  ::chmod(hostile_out_dir.c_str(), 0777);  // only the sandbox keeps the (unprivileged) harness out
  if (!mode.empty()) ::setenv("DYNLAB_SANDBOX", mode.c_str(), 1);
  const std::string limits = extra.empty() ? "--cases visible --wall 1 --cpu 1" : extra;
  // The known mistakes' outputs on the visible cases, as the build wrote them (grade
  // --write-variant-outputs): a wrong output (the NaN) is diagnosed from them, without building the
  // four variants in every grading. No hostile test is about the diagnosis.
  const std::string known = " --variant-outputs " + std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/statics.visible.json";
  const auto r = run("grade", "--assignment statics " + limits + known + " --json --out " + hostile_out_dir +
                                  " --submission " + dir);
  ::unsetenv("DYNLAB_SANDBOX");
  INFO("mode '" << mode << "', stderr: " << r.err);
  // 3: the grader refused to run cases it could not keep from the secrets (permissions mode only).
  REQUIRE((r.exit_code == 0 || (mode == "permissions" && r.exit_code == 3)));
  fs::remove_all(dir);
  return nlohmann::json::parse(r.out);
}

void check_each_fails(const nlohmann::json& r, const std::map<std::string, std::vector<std::string>>& reasons) {
  std::map<std::string, int> failing;
  for (const nlohmann::json& t : r["tests"]) {
    const std::string name = t["name"], output = t["output"];
    INFO(name << ": " << output);
    const auto named = reasons.find(name.substr(0, name.find(':')));  // "<function>: <case>"
    if (named == reasons.end()) {
      CHECK(t["status"] == "passed");
      continue;
    }
    ++failing[named->first];
    CHECK(t["status"] == "failed");
    CHECK(std::any_of(named->second.begin(), named->second.end(),
                      [&](const std::string& reason) { return output.find(reason) != std::string::npos; }));
  }
  for (const auto& [function, expected] : reasons) {
    INFO(function);
    CHECK(failing[function] > 0);
  }
  CHECK_FALSE(fs::exists(hostile_tmp_marker));
  CHECK_FALSE(fs::exists(hostile_tree_marker));
}

void check_fails(const nlohmann::json& r, std::initializer_list<const char*> reasons) {
  check_each_fails(r, {{"two_link_tip_torques", std::vector<std::string>(reasons.begin(), reasons.end())}});
}

}  // namespace dynlab::test
