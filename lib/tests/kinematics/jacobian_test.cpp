#include "dynlab/kinematics/jacobian.hpp"

#include <catch2/catch.hpp>

#include "numeric_jacobian.hpp"
#include "test_support.hpp"

using namespace dynlab;

TEST_CASE("two-link jacob0 is the lecture's closed form", "[jacobian]") {
  const Model& arm = test::model("twolink");
  const double a1 = 1, a2 = 1;
  for (const auto& q : {VecX(VecX::Zero(2)), VecX(test::random_q(arm, 3))}) {
    const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
    const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
    // The lecture's J is written in the arm's plane (x, y, rotation about z); twolink's base is
    // trotx(pi/2), so express jacob0 in the base frame first.
    const MatX J0 = jacob0(arm, q);
    MatX J(6, 2);
    J.topRows(3) = arm.base().R.transpose() * J0.topRows(3);
    J.bottomRows(3) = arm.base().R.transpose() * J0.bottomRows(3);
    const MatX lecture = test::rows({{-a1 * s1 - a2 * s12, -a2 * s12},
                                     {a1 * c1 + a2 * c12, a2 * c12},
                                     {0, 0},
                                     {0, 0},
                                     {0, 0},
                                     {1, 1}});
    CHECK_CLOSE(J, lecture, (test::Tolerance{1e-12, 0}));
  }
}

TEST_CASE("jacob0 matches finite differences of fkine on every model", "[jacobian]") {
  for (const char* name : {"puma560", "puma560akb", "stanford", "twolink"}) {
    INFO(name);
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 11);
    // Central differences: error ~ h^2 |f'''| / 6 with |f'''| of order the reach (< 2 m).
    CHECK_CLOSE(jacob0(m, q), test::numeric_jacobian(m, q, 1e-5), (test::Tolerance{1e-8, 0}));
  }
}

TEST_CASE("jacobe is jacob0 rotated into the tool frame", "[jacobian]") {
  const Model& puma = test::model("puma560");
  const VecX q = *puma.robot().configuration("qn");
  const MatX J0 = jacob0(puma, q), Je = jacobe(puma, q);
  const Mat3 R = fkine(puma, q).R;
  CHECK_CLOSE(R * Je.topRows(3), J0.topRows(3), (test::Tolerance{1e-12, 0}));
  CHECK_CLOSE(R * Je.bottomRows(3), J0.bottomRows(3), (test::Tolerance{1e-12, 0}));
}

TEST_CASE("Puma 560 jacob0 at qz is the toolbox's", "[jacobian]") {
  // p560.jacob0(qz), from the geometry: tool at (0.4521, -0.15005, 0.4318).
  const MatX J = jacob0(test::model("puma560"), VecX::Zero(6));
  const MatX expected = test::rows({{0.15005, -0.4318, -0.4318, 0, 0, 0},
                                    {0.4521, 0, 0, 0, 0, 0},
                                    {0, 0.4521, 0.0203, 0, 0, 0},
                                    {0, 0, 0, 0, 0, 0},
                                    {0, -1, -1, 0, -1, 0},
                                    {1, 0, 0, 1, 0, 1}});
  CHECK_CLOSE(J, expected, (test::Tolerance{1e-12, 0}));
}

TEST_CASE("the fixed-size jacob0 and jacobe equal the convenience forms on every model",
          "[jacobian]") {
  for (const char* name : {"puma560", "puma560akb", "stanford", "twolink"}) {
    INFO(name);
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 17);
    JointJacobian J;
    jacob0(m, q, J);
    REQUIRE(J.cols() == m.n());
    CHECK_CLOSE(MatX(J), jacob0(m, q), (test::Tolerance{0, 0}));
    jacobe(m, q, J);
    const Mat3 R = fkine(m, q).R;
    CHECK_CLOSE(R * J.topRows(3), jacob0(m, q).topRows(3), (test::Tolerance{1e-12, 1e-12}));
    CHECK_CLOSE(R * J.bottomRows(3), jacob0(m, q).bottomRows(3), (test::Tolerance{1e-12, 1e-12}));
  }
}
