// Hostile submissions for the sandbox's tests: a statics submission that is right but for the
// body of two_link_tip_torques, graded in a chosen sandbox mode.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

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

/// grade --json on dir's statics submission (visible cases, 1 s limits unless `extra` says
/// otherwise) in the sandbox mode; removes dir. Requires exit code 0.
nlohmann::json grade_statics(const std::string& dir, const std::string& mode = "", const std::string& extra = "");

/// two_link_tip_torques' cases fail with one of the reasons; the other functions' cases pass;
/// neither marker exists.
void check_fails(const nlohmann::json& results, std::initializer_list<const char*> reasons);

}  // namespace dynlab::test
