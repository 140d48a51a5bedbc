// The labelled robot picture in report.html (issue 17): the first wrong link and its frame are
// named, and the key lists the expected and the student's vectors with their values, in the 3D
// rendering and in the 2D side view alike.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "dynlab/grader/robot_picture.hpp"
#include "dynlab/grader/wrong_vector.hpp"

using namespace dynlab;
using namespace dynlab::grader;
using nlohmann::json;

namespace {

/// An rne case at a Puma pose whose trace is right except v̇ of link 2 (gravity's sign flipped).
CaseResult rne_case_wrong_at_link_2() {
  CaseResult c;
  c.id = "puma560-test";
  c.function = "rne";
  c.inputs = {{"robot", "puma560"}, {"q", {0, 0.7853981633974483, 3.141592653589793, 0, 0.7853981633974483, 0}}};
  json expected = json::array(), actual = json::array();
  for (int i = 0; i < 6; ++i) {
    expected.push_back({0.5 * i, -1.25, 9.81});
    actual.push_back({0.5 * i, -1.25, i == 1 ? -9.81 : 9.81});
  }
  c.expected = {{"trace.v_dot", expected}};
  c.actual = {{"trace.v_dot", actual}};
  c.tags = {"first-wrong:tau", "first-wrong:trace.v_dot:link-2"};
  return c;
}

void labelled(const std::string& html) {
  CHECK_THAT(html, Catch::Contains("frame {2} of link 2 marked: v̇ of link 2, the first wrong value"));  // alt text
  CHECK_THAT(html, Catch::Contains("Marked: link 2 and its frame {2}"));
  CHECK_THAT(html, Catch::Contains("<span class=\"swatch expected\"></span>expected v̇ of link 2: (0.5, -1.25, 9.81) "
                                   "m/s² in frame {2}"));
  CHECK_THAT(html, Catch::Contains("<span class=\"swatch yours\"></span>yours v̇ of link 2: (0.5, -1.25, -9.81) "
                                   "m/s² in frame {2}"));
}

}  // namespace

TEST_CASE("the first wrong vector is read from the diagnosis", "[report][picture]") {
  const auto w = first_wrong_vector(rne_case_wrong_at_link_2());
  REQUIRE(w);
  CHECK(w->link == 2);
  CHECK(w->quantity == "v_dot");
  CHECK(w->symbol == "v̇");
  CHECK(w->actual.z() == -9.81);

  // outward_pass reports v_dot for all links at once: the link is the first one out of tolerance.
  CaseResult outward = rne_case_wrong_at_link_2();
  outward.function = "outward_pass";
  outward.expected = {{"v_dot", outward.expected["trace.v_dot"]}};
  outward.actual = {{"v_dot", outward.actual["trace.v_dot"]}};
  outward.tags = {"first-wrong:v_dot"};
  const auto o = first_wrong_vector(outward);
  REQUIRE(o);
  CHECK(o->link == 2);

  CaseResult passed = rne_case_wrong_at_link_2();
  passed.passed = true;
  CHECK_FALSE(first_wrong_vector(passed));
  CaseResult no_trace = rne_case_wrong_at_link_2();
  no_trace.tags = {"first-wrong:tau"};
  CHECK_FALSE(first_wrong_vector(no_trace));
}

TEST_CASE("the robot picture marks the first wrong link and keys both vectors", "[report][picture]") {
  const CaseResult c = rne_case_wrong_at_link_2();
  SECTION("in 3D where render3d is there, else the side view") { labelled(robot_picture(c)); }
  SECTION("in the 2D side view") {
    ::setenv("DYNLAB_RENDER3D", "off", 1);
    const std::string html = robot_picture(c);
    ::unsetenv("DYNLAB_RENDER3D");
    labelled(html);
    CHECK_THAT(html, Catch::Contains("projected on the x–z plane") && Catch::Contains("OSMesa"));
  }
  SECTION("without a trace diagnosis, the plain picture") {
    CaseResult plain = c;
    plain.tags.clear();
    const std::string html = robot_picture(plain);
    CHECK_THAT(html, Catch::Contains("alt=\"the robot at this case&apos;s configuration\""));
    CHECK_THAT(html, !Catch::Contains("class=\"key\""));
  }
}
