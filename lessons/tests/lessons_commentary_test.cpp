// The lessons' commentary is derived from what they computed, so it is true for every shipped
// robot and for zero gravity: the component of the base wrench that carries the weight, the joint
// that carries the most, what share of a spinning joint's torque is friction and which joints its
// motion loads.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "lesson_runs.hpp"

using dynlab::test::text_of;
using nlohmann::json;

namespace {

/// "joint 1", "joints 2 and 3", "joints 2, 3 and 4" of the non-zero entries other than `skip`.
std::string loaded_joints(const json& tau, std::size_t skip) {
  std::vector<std::size_t> k;
  for (std::size_t j = 0; j < tau.size(); ++j)
    if (j != skip && std::abs(tau[j].get<double>()) > 1e-9) k.push_back(j + 1);
  std::string s = k.size() == 1 ? "joint " : "joints ";
  for (std::size_t i = 0; i < k.size(); ++i)
    s += (i == 0 ? "" : i + 1 == k.size() ? " and " : ", ") + std::to_string(k[i]);
  return s;
}

}  // namespace

TEST_CASE("lesson-newton-euler names the wrench component that carries the weight, for any robot", "[lessons]") {
  const std::pair<const char*, const char*> robots[] = {{"puma560", "f_z"}, {"twolink", "f_y"}, {"stanford", "f_z"}};
  for (const auto& [robot, component] : robots) {
    INFO(robot);
    const json j = json::parse(text_of("lesson-newton-euler", std::string("--robot ") + robot + " --json"));
    const std::string text = text_of("lesson-newton-euler", std::string("--robot ") + robot);
    // The twolink's base is trotx(π/2): in frame {0} gravity is along y, so the weight is f_y.
    const std::size_t axis = std::string(component) == "f_y" ? 1 : 2;
    char value[32];
    std::snprintf(value, sizeof value, "%.4f", j["base_wrench"][axis].get<double>());
    CHECK_THAT(text, Catch::Contains(std::string(component) + " = " + value + " N = m g"));
    // The suggested --qd has one entry per joint.
    std::string qd = "1";
    for (std::size_t k = 1; k < j["tau"].size(); ++k) qd += ",0";
    CHECK_THAT(text, Catch::Contains("--qd " + qd + " "));
  }
  const std::string none = text_of("lesson-newton-euler", "--gravity 0,0,0");
  CHECK_THAT(none, Catch::Contains("no gravity: the base carries no weight"));
  CHECK_THAT(none, !Catch::Contains("= m g"));
}

TEST_CASE("lesson-equations-of-motion's spin and trajectory sentences follow its numbers", "[lessons]") {
  for (const char* robot : {"puma560", "twolink", "stanford"}) {
    INFO(robot);
    const json j = json::parse(text_of("lesson-equations-of-motion", std::string("--robot ") + robot + " --json"));
    const std::string text = text_of("lesson-equations-of-motion", std::string("--robot ") + robot);
    // Joint 1's own torque is its friction: none at all on a robot without friction (twolink, Stanford).
    const json& spin = j["rne_spin"];
    double largest = 0;
    for (const json& t : spin) largest = std::max(largest, std::abs(t.get<double>()));
    const bool frictionless = std::abs(spin[0].get<double>()) <= 1e-9 * (1 + largest);
    CHECK(frictionless == (std::string(robot) != "puma560"));  // only the Puma model has friction
    const std::string share = frictionless ? "no torque, it has no friction; " : "entirely friction; ";
    CHECK_THAT(text, Catch::Contains("joint 1: " + share));
    CHECK_THAT(text, Catch::Contains(loaded_joints(j["rne_spin"], 0) +
                                     ": the velocity terms"));
    if (j.contains("jtraj_rne")) {  // robots with qz and qr
      const json& first = j["jtraj_rne"].front();
      std::size_t heaviest = 0;
      for (std::size_t k = 0; k < first.size(); ++k)
        if (std::abs(first[k].get<double>()) > std::abs(first[heaviest].get<double>())) heaviest = k;
      CHECK_THAT(text, Catch::Contains("joint " + std::to_string(heaviest + 1) + " carries the most weight at first"));
    }
  }
}

TEST_CASE("lesson-lagrange works any planar two-link arm and says why it refuses another robot", "[lessons]") {
  CHECK_THAT(text_of("lesson-lagrange", "--robot twolink"), Catch::Contains("The planar two-link arm (twolink)"));
  const auto r = dynlab::test::run("lesson-lagrange", "--robot stanford");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("stanford has 6 joints") && Catch::Contains("lesson-equations-of-motion --robot stanford"));
  CHECK(r.out.empty());
}
