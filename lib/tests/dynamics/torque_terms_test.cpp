#include "dynlab/dynamics/torque_terms.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "dynlab/dynamics/newton_euler.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {

/// The lecture's jtraj(qz, qr) of the Puma, `samples` points over `duration` seconds.
Trajectory lecture_motion(double duration, int samples) {
  const Robot& puma = test::robot("puma560");
  return jtraj(*puma.configuration("qz"), *puma.configuration("qr"),
               VecX::LinSpaced(samples, 0, duration));
}

/// A motion of every joint, with boundary velocities, so that every term is non-zero.
Trajectory random_motion(const Model& m, unsigned seed) {
  return jtraj(test::random_q(m, seed), test::random_q(m, seed + 1), VecX::LinSpaced(25, 0.0, 1.5),
               test::random_vector(m.n(), 0.5, seed + 2),
               test::random_vector(m.n(), 0.5, seed + 3));
}

}  // namespace

TEST_CASE("the four terms sum to rne along the trajectory", "[torque_terms]") {
  for (const char* name : {"puma560", "twolink"}) {
    const Model& m = test::model(name);
    for (unsigned seed : {1u, 7u}) {
      const Trajectory tr = random_motion(m, seed);
      const TorqueTerms terms = torque_terms(m, tr);
      INFO(name << " seed " << seed);
      // CRBA, the Coriolis matrix, gravload and friction against one Newton-Euler pass.
      CHECK_CLOSE(terms.total, rne_trajectory(m, tr.q, tr.qd, tr.qdd),
                  (test::Tolerance{1e-9, 1e-9}));
      CHECK(terms.inertial.cwiseAbs().maxCoeff() > 1e-3);
      CHECK(terms.coriolis.cwiseAbs().maxCoeff() > 1e-3);
      if (std::string(name) == "puma560")  // twolink has no friction
        CHECK(terms.friction.cwiseAbs().maxCoeff() > 1e-3);
    }
  }
}

TEST_CASE("each term is its own part of rne", "[torque_terms]") {
  const Model& m = test::model("puma560");
  const Trajectory tr = random_motion(m, 3);
  const TorqueTerms terms = torque_terms(m, tr);
  const MatX Z = MatX::Zero(tr.q.rows(), m.n());
  RneOptions no_friction;
  no_friction.friction = false;
  RneOptions moving_only = no_friction;
  moving_only.gravity = Vec3::Zero();
  const test::Tolerance tol{1e-9, 1e-9};
  CHECK_CLOSE(terms.gravity, rne_trajectory(m, tr.q, Z, Z, no_friction), tol);
  CHECK_CLOSE(terms.inertial, rne_trajectory(m, tr.q, Z, tr.qdd, moving_only), tol);
  CHECK_CLOSE(terms.coriolis, rne_trajectory(m, tr.q, tr.qd, Z, moving_only), tol);
  CHECK_CLOSE(terms.friction,
              rne_trajectory(m, tr.q, tr.qd, Z) - rne_trajectory(m, tr.q, tr.qd, Z, no_friction),
              tol);
}

TEST_CASE("a row of the terms depends on its sample alone", "[torque_terms]") {
  const Model& m = test::model("puma560");
  const Trajectory tr = random_motion(m, 11);
  const TorqueTerms all = torque_terms(m, tr);
  Trajectory two;  // samples 4 and 17 by themselves
  two.t = VecX(2);
  two.t << tr.t(4), tr.t(17);
  two.q = MatX(2, m.n());
  two.qd = two.q;
  two.qdd = two.q;
  for (int r = 0; r < 2; ++r) {
    const Eigen::Index k = r ? 17 : 4;
    two.q.row(r) = tr.q.row(k);
    two.qd.row(r) = tr.qd.row(k);
    two.qdd.row(r) = tr.qdd.row(k);
  }
  const TorqueTerms part = torque_terms(m, two);
  for (const TorqueTerm which : torque_term_order) {
    CHECK_CLOSE(part.term(which).row(0), all.term(which).row(4), (test::Tolerance{0, 0}));
    CHECK_CLOSE(part.term(which).row(1), all.term(which).row(17), (test::Tolerance{0, 0}));
  }
}

TEST_CASE("twice the duration: the same poses, a quarter of M q̈ and C q̇, the same G",
          "[torque_terms]") {
  const Model& m = test::model("puma560");
  const TorqueTerms fast = torque_terms(m, lecture_motion(1.0, 21));
  const TorqueTerms slow = torque_terms(m, lecture_motion(2.0, 21));
  const test::Tolerance tol{1e-10, 1e-10};
  CHECK_CLOSE(slow.inertial, fast.inertial / 4, tol);  // q̈ ~ 1/T²
  CHECK_CLOSE(slow.coriolis, fast.coriolis / 4, tol);  // q̇q̇ ~ 1/T²
  CHECK_CLOSE(slow.gravity, fast.gravity, tol);
}

TEST_CASE("the peak torque, its joint and its term are found", "[torque_terms]") {
  const Model& m = test::model("puma560");
  const TorqueTerms terms = torque_terms(m, lecture_motion(2.0, 51));
  const PeakTorque peak = peak_torque(terms);
  // It is the largest |τ| of the table, and no sample or joint has a larger one.
  CHECK(std::abs(peak.tau) == terms.total.cwiseAbs().maxCoeff());
  CHECK(peak.tau == terms.total(peak.sample, peak.joint));
  CHECK(peak.t == terms.t(peak.sample));
  // Its term is the largest in τ's direction.
  const double sign = peak.tau < 0 ? -1 : 1;
  for (const TorqueTerm which : torque_term_order)
    CHECK(sign * terms.term(which)(peak.sample, peak.joint) <= sign * peak.term_value);
  CHECK(peak.term_value == terms.term(peak.term)(peak.sample, peak.joint));
  // The lecture's motion moves joints 2 and 3 only; over 2 s the shoulder holds the arm up.
  CHECK(peak.joint == 1);
  CHECK(peak.term == TorqueTerm::gravity);
  // Over 0.3 s the same path needs its largest torque to accelerate the arm.
  const PeakTorque quick = peak_torque(torque_terms(m, lecture_motion(0.3, 51)));
  CHECK(quick.term == TorqueTerm::inertial);
  CHECK(std::abs(quick.tau) > std::abs(peak.tau));
}

TEST_CASE("torque_terms refuses a malformed trajectory", "[torque_terms]") {
  const Model& m = test::model("puma560");
  Trajectory tr = lecture_motion(1.0, 5);
  Trajectory narrow = tr;
  narrow.qd = narrow.qd.leftCols(5).eval();
  CHECK_THROWS_AS(torque_terms(m, narrow), std::invalid_argument);
  Trajectory short_t = tr;
  short_t.t = short_t.t.head(3).eval();
  CHECK_THROWS_AS(torque_terms(m, short_t), std::invalid_argument);
  tr.qdd(2, 1) = NAN;
  CHECK_THROWS_AS(torque_terms(m, tr), std::invalid_argument);
  CHECK_THROWS_AS(peak_torque(TorqueTerms{}), std::invalid_argument);
}
