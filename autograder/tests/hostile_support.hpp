// Hostile submissions for the sandbox's tests: a statics submission that is right but for the
// body of two_link_tip_torques, or but for a statement at the start of each function, graded in a
// chosen sandbox mode.
#pragma once

#include <initializer_list>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dynlab::test {

/// The sandbox modes a test can force: bubblewrap where it works (""), "plain" (no bubblewrap:
/// Landlock where the kernel has it) and "permissions" (neither: file permissions alone).
constexpr const char* sandbox_modes[] = {"", "plain", "permissions"};

extern const std::string hostile_out_dir;
extern const std::string hostile_tmp_marker;   ///< in /tmp: must never appear
extern const std::string hostile_tree_marker;  ///< in the source tree: must never appear
extern const std::string statics_hidden_cases;

/// /tmp/dynlab-hostile-<pid>-<name>/statics.cpp: joint_torques and joint_torques_from_force right,
/// two_link_tip_torques with the given body (it may use l1, l2, theta1, theta2, F_tip and
/// right(), the right answer); `includes` goes first.
std::string statics_submission(const std::string& name, const std::string& includes, const std::string& body);

/// A statement run first in each of statics' three functions, which then return the right answer.
struct EachFunction {
  std::string joint_torques, joint_torques_from_force, two_link_tip_torques;
};

/// Like statics_submission, with three misbehaviours in one build, one in each function: each
/// function's case server ends with it, and the next function gets a new one (the grader's rule),
/// so each misbehaviour is graded as if it were the only one, at a third of the compiles.
std::string statics_submission_each(const std::string& name, const std::string& includes, const EachFunction& first);

/// grade --json on dir's statics submission (visible cases, 1 s limits unless `extra` says
/// otherwise) in the sandbox mode; removes dir. Requires exit code 0.
nlohmann::json grade_statics(const std::string& dir, const std::string& mode = "", const std::string& extra = "");

/// two_link_tip_torques' cases fail with one of the reasons; the other functions' cases pass;
/// neither marker exists.
void check_fails(const nlohmann::json& results, std::initializer_list<const char*> reasons);

/// Each named function's cases fail with one of its reasons (at least one case each); any other
/// function's cases pass; neither marker exists.
void check_each_fails(const nlohmann::json& results, const std::map<std::string, std::vector<std::string>>& reasons);

}  // namespace dynlab::test
