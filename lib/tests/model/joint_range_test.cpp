// joint_range: a robot file's limits win; without them every room gets the same default.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/model/joint_range.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("joint_range returns the file's limits when it has them", "[joint_range]") {
  for (const char* name : {"puma560", "stanford"}) {
    INFO(name);
    for (const Link& link : test::robot(name).links) {
      INFO(link.name);
      REQUIRE(link.qlim);
      const JointLimits r = joint_range(link);
      CHECK(r.lower == link.qlim->lower);
      CHECK(r.upper == link.qlim->upper);
    }
  }
}

TEST_CASE("joint_range falls back to one default per joint type", "[joint_range]") {
  Link revolute;
  revolute.type = JointType::revolute;
  Link prismatic;
  prismatic.type = JointType::prismatic;
  const JointLimits r = joint_range(revolute), p = joint_range(prismatic);
  CHECK(r.lower == default_revolute_range().lower);
  CHECK(r.upper == default_revolute_range().upper);
  CHECK(p.lower == default_prismatic_range().lower);
  CHECK(p.upper == default_prismatic_range().upper);
  // One full turn, and a travel that stays clear of d = 0.
  CHECK(r.upper - r.lower == Approx(2 * M_PI).margin(1e-12).epsilon(0));
  CHECK(p.lower > 0);
  CHECK(p.upper > p.lower);
  // twolink gives no limits: its joints get the revolute default.
  for (const Link& link : test::robot("twolink").links) CHECK(joint_range(link).upper == r.upper);
}

TEST_CASE("joint_range_at walks the range from lower to upper", "[joint_range]") {
  const JointLimits range{-1.0, 3.0};
  CHECK(joint_range_at(range, 0) == -1.0);
  CHECK(joint_range_at(range, 1) == 3.0);
  CHECK(joint_range_at(range, 0.25) == Approx(0.0).margin(1e-15).epsilon(0));
}
