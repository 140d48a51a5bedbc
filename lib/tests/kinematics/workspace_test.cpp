// sample_workspace: reproducible, every point within the reach, and the reach of the two-link arm
// is its stretched length l1 + l2 (the grid samples q2 = 0).
#include <catch2/catch.hpp>

#include <algorithm>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/workspace.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("sample_workspace is reproducible and bounded by its reach", "[workspace]") {
  for (const char* name : {"puma560", "stanford", "twolink"}) {
    INFO(name);
    const Model& m = test::model(name);
    const WorkspaceSample a = sample_workspace(m), b = sample_workspace(m);
    REQUIRE(!a.points.empty());
    CHECK(a.points.size() <= 16u * 8u);
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t k = 0; k < a.points.size(); ++k) CHECK(a.points[k] == b.points[k]);
    double farthest = 0;
    for (const Vec3& p : a.points) farthest = std::max(farthest, (p - m.base().p).norm());
    CHECK(farthest == a.reach);  // the farthest point is kept in its own bin
    // fkine at the zero pose is one reachable point: never beyond the reach.
    CHECK((fkine(m, VecX::Zero(m.n())).p - m.base().p).norm() <= a.reach * (1 + 1e-12));
  }
}

TEST_CASE("twolink's sampled reach is the stretched arm, l1 + l2", "[workspace]") {
  // |p_tool| <= l1 + l2 with equality only at q2 = 0, which the grid samples; q = 0 stretches it.
  const Model& two = test::model("twolink");
  const double stretched = (fkine(two, VecX::Zero(2)).p - two.base().p).norm();
  CHECK(sample_workspace(two).reach == Approx(stretched).margin(1e-12).epsilon(1e-12));
}
