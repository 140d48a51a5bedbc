#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/ethics/catalogue.hpp"
#include "dynlab/ethics/safety.hpp"
#include "dynlab/examples/statics_sign.hpp"
#include "dynlab/model/robot_file.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

/// A valid scenario to break in the tests below.
const char* minimal = R"(<?xml version="1.0"?>
<scenario format="dynlab-ethics-scenario" version="1" id="mini">
  <title>T</title>
  <summary>S</summary>
  <situation>A situation.</situation>
  <impacts><impact area="safety"/></impacts>
  <principles><principle ref="fairness" required="true"/></principles>
  <stakeholders>
    <stakeholder id="a" name="A" terms="alpha">x</stakeholder>
    <stakeholder id="b" name="B" terms="beta">y</stakeholder>
  </stakeholders>
  <terms>gamma</terms>
  <questions><question>One?</question><question>Two?</question></questions>
</scenario>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}

/// The error message of parsing `text`, which must fail.
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.xml", catalogue().vocabulary);
  } catch (const DataError& e) {
    return e.what();
  }
  FAIL("no error for the broken scenario");
  return "";
}

}  // namespace

TEST_CASE("every shipped scenario loads and is valid", "[scenario]") {
  const Catalogue& c = catalogue();
  REQUIRE(c.scenarios.size() >= 7);
  std::set<std::string> ids;
  for (const Scenario& s : c.scenarios) {
    INFO(s.file);
    CHECK(ids.insert(s.id).second);
    CHECK(s.questions.size() >= 2);
    CHECK(s.questions.size() <= 4);
    CHECK(s.stakeholders.size() >= 2);
    CHECK_FALSE(s.required_principles().empty());
    CHECK_FALSE(s.all_terms().empty());
    CHECK(s.situation.size() > 200);
  }
}

TEST_CASE("every impact area and dilemma of the lecture has a scenario", "[scenario]") {
  const Catalogue& c = catalogue();
  std::set<std::string> areas, dilemmas, principles;
  for (const Scenario& s : c.scenarios) {
    for (const Reference& r : s.impacts) areas.insert(r.id);
    dilemmas.insert(s.dilemmas.begin(), s.dilemmas.end());
    for (const Reference& r : s.principles) principles.insert(r.id);
  }
  for (const char* a : {"safety", "privacy", "employment", "autonomy", "bias"})
    CHECK(areas.count(a));
  for (const char* d : {"human-robot-interaction", "autonomous-weapons"}) CHECK(dilemmas.count(d));
  for (const Entry& p : c.vocabulary.principles) CHECK(principles.count(p.id));
  // The statics lesson's scenario: the two-link arm handing over the 10 kg part.
  const Scenario& handover = c.scenario("handover");
  REQUIRE(handover.safety);
  CHECK(handover.safety->robot == "twolink");
  CHECK(handover.situation.find("10 kg") != std::string::npos);
  CHECK(c.scenario("puma-retrofit").safety->robot == "puma560");
}

TEST_CASE("the data files carry their sources and the values the exercise needs", "[scenario]") {
  const Catalogue& c = catalogue();
  for (const auto& [region, force] : std::vector<std::pair<std::string, double>>{
           {"skull-forehead", 130}, {"face", 65}, {"chest", 140}, {"hand-finger", 140}}) {
    const ForceThreshold* t = c.thresholds.find(region);
    REQUIRE(t);
    CHECK(t->force == force);
    CHECK(t->status.find("verify") != std::string::npos);
  }
  CHECK(c.thresholds.source.find("ISO/TS 15066") != std::string::npos);
  CHECK(c.thresholds.caveat.find("verify") != std::string::npos);
  for (const char* robot : {"twolink", "puma560"}) {
    const TorqueLimitSet* t = c.torque_limits.find(robot);
    REQUIRE(t);
    CHECK_FALSE(t->source.empty());
    CHECK_FALSE(t->basis.empty());
  }
  CHECK(c.torque_limits.find("puma560")->basis.find("assumption") != std::string::npos);
  CHECK(c.rubric.criteria.size() == 4);
  CHECK(c.rubric.automatic_max() > 0);
  for (const RubricCriterion& r : c.rubric.criteria) CHECK(r.levels.size() >= 4);
}

// torque-limits.xml says where its numbers come from in words; lib works the claims out here.
TEST_CASE("the torque limits are what their sources say", "[scenario][safety]") {
  const Catalogue& c = catalogue();
  // The two-link arm: about 1.5 times what holds the lecture's part at full reach with the links.
  const dynlab::examples::StaticsArm& arm = dynlab::examples::statics_arm();
  const dynlab::Model twolink(dynlab::load_robot("twolink").robot);
  const dynlab::VecX theta = arm.theta;
  const dynlab::VecX hold = dynlab::examples::holding_torques(arm).cwiseAbs() + dynlab::gravload(twolink, theta).cwiseAbs();
  const dynlab::VecX& two_max = c.torque_limits.find("twolink")->tau_max;
  REQUIRE(two_max.size() == 2);
  for (Eigen::Index i = 0; i < 2; ++i) {
    INFO("joint " << i + 1 << ": limit " << two_max[i] << ", holding " << hold[i]);
    CHECK(two_max[i] / hold[i] >= 1.4);
    CHECK(two_max[i] / hold[i] <= 1.6);
  }
  // The Puma: its gravity torques at qn are at most half of each limit.
  const dynlab::Model puma(dynlab::load_robot("puma560").robot);
  const dynlab::VecX G = dynlab::gravload(puma, *puma.robot().configuration("qn"));
  const dynlab::VecX& puma_max = c.torque_limits.find("puma560")->tau_max;
  REQUIRE(puma_max.size() == G.size());
  for (Eigen::Index i = 0; i < G.size(); ++i) CHECK(std::abs(G[i]) <= 0.5 * puma_max[i]);
  CHECK(G.cwiseAbs().maxCoeff() > 10);  // the lecture's 31.6 N·m at joint 2: gravity is there
}

TEST_CASE("the handover exercise's numbers are lib's", "[scenario][safety]") {
  const Catalogue& c = catalogue();
  const SafetyReference r = solve_safety(c, *c.scenario("handover").safety);
  // q = (60°, −90°): J_pᵀx = (−(s1 + s12), −s12) = (−0.366, 0.5); joint 2: 150 / 0.5 = 300 N.
  CHECK(r.force_along == Approx(300).epsilon(1e-9));
  CHECK(r.limiting_joint == 2);
  CHECK(r.strongest_bounded);
  CHECK(r.strongest > r.force_along);
  CHECK_FALSE(r.safe);
  CHECK(r.threshold.force == 140);
  const std::string task = describe_safety(c, *c.scenario("handover").safety);
  CHECK(task.find("320, 150") != std::string::npos);
  CHECK(task.find("140 N") != std::string::npos);
}

TEST_CASE("a broken scenario names file:line:column", "[scenario][errors]") {
  REQUIRE_NOTHROW(parse_scenario(minimal, "ok.xml", catalogue().vocabulary));
  const std::regex where(R"(^bad\.xml:\d+:\d+: error: )");
  SECTION("malformed XML") {
    const std::string e = error_of(replaced(minimal, "</title>", "</titel>"));
    CHECK(std::regex_search(e, where));
    CHECK(e.find("bad.xml:3:") == 0);
    CHECK(e.find("malformed XML") != std::string::npos);
  }
  SECTION("unknown impact area") {
    const std::string e = error_of(replaced(minimal, "area=\"safety\"", "area=\"safty\""));
    CHECK(e.find("bad.xml:6:") == 0);
    CHECK(e.find("unknown impact area 'safty'") != std::string::npos);
    CHECK(e.find("known: safety, privacy") != std::string::npos);
  }
  SECTION("unknown principle") {
    const std::string e = error_of(replaced(minimal, "ref=\"fairness\"", "ref=\"justice\""));
    CHECK(e.find("bad.xml:7:") == 0);
    CHECK(e.find("unknown principle 'justice'") != std::string::npos);
  }
  SECTION("unknown dilemma") {
    const std::string e =
        error_of(replaced(minimal, "<impacts>", "<dilemma ref=\"robot-rights\"/>\n  <impacts>"));
    CHECK(e.find("unknown dilemma 'robot-rights'") != std::string::npos);
    CHECK(std::regex_search(e, where));
  }
  SECTION("missing element") {
    const std::string e = error_of(replaced(minimal, "  <summary>S</summary>\n", ""));
    CHECK(e.find("bad.xml:2:") == 0);
    CHECK(e.find("has no <summary>") != std::string::npos);
  }
  SECTION("unknown element") {
    const std::string e = error_of(replaced(minimal, "<terms>", "<term>x</term><terms>"));
    CHECK(e.find("unknown element <term>") != std::string::npos);
  }
  SECTION("too few questions") {
    const std::string e = error_of(replaced(minimal, "<question>Two?</question>", ""));
    CHECK(e.find("1 questions: a scenario has 2 to 4") != std::string::npos);
  }
  SECTION("no required principle") {
    const std::string e = error_of(replaced(minimal, " required=\"true\"", ""));
    CHECK(e.find("no principle is marked required") != std::string::npos);
  }
  SECTION("a pose of the wrong size for its robot") {
    const std::string e = error_of(replaced(
        minimal, "<questions>",
        "<safety-exercise robot=\"twolink\" q=\"0 0 0\" direction=\"1 0 0\" region=\"chest\">"
        "<direction-name>d</direction-name></safety-exercise>\n  <questions>"));
    CHECK(std::regex_search(e, where));
    CHECK(e.find("q has 3 values; twolink has 2 joints") != std::string::npos);
  }
  SECTION("a direction outside the search plane") {
    const std::string e = error_of(replaced(
        minimal, "<questions>",
        "<safety-exercise robot=\"twolink\" q=\"0 0\" direction=\"0 1 0\" plane=\"x z\" "
        "region=\"chest\"><direction-name>d</direction-name></safety-exercise>\n  <questions>"));
    CHECK(e.find("direction must lie in the plane") != std::string::npos);
  }
}

TEST_CASE("the catalogue cross-checks exercises against thresholds and torque limits",
          "[scenario][errors]") {
  const std::string root = test::scratch_dir();
  std::filesystem::create_directories(root + "/data");
  std::filesystem::create_directories(root + "/scenarios");
  for (const char* f :
       {"vocabulary.xml", "force-thresholds.xml", "torque-limits.xml", "rubric.xml"})
    std::filesystem::copy_file(test::source(std::string("data/") + f), root + "/data/" + f);
  test::write(root + "/scenarios/mini.xml",
              replaced(minimal, "<questions>",
                       "<safety-exercise robot=\"twolink\" q=\"0 0\" direction=\"1 0 0\" "
                       "region=\"elbow\"><direction-name>d</direction-name></safety-exercise>\n"
                       "  <questions>"));
  try {
    load_catalogue(root);
    FAIL("an unknown region was accepted");
  } catch (const DataError& e) {
    const std::string m = e.what();
    CHECK(m.find(root + "/scenarios/mini.xml:13:") == 0);
    CHECK(m.find("region=\"elbow\" is not in force-thresholds.xml") != std::string::npos);
  }
}
