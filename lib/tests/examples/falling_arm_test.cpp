// The falling arm of the fdyn-fall figure: full friction in bounded work, the floor as its end,
// and the regularisation's effect bounded by halving the velocity scale.
#include "dynlab/examples/falling_arm.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "dynlab/dynamics/energy_audit.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
const examples::FallingArm& arm() { return examples::falling_arm(); }
const Model& puma() { return test::model(arm().robot); }
VecX start() { return *puma().robot().configuration(arm().from); }
const FdynResult& the_fall() {
  static const FdynResult run = examples::fall(puma(), start());
  return run;
}
}  // namespace

TEST_CASE("the falling arm keeps the toolbox's Coulomb friction and ends on or above the floor",
          "[examples][falling_arm]") {
  const FdynResult& r = the_fall();
  const Eigen::Index last = r.t.size() - 1;
  REQUIRE(r.t.size() == arm().samples);  // evenly resampled to the animation's frames
  CHECK(puma().body(1).Tc_pos_link > 0);  // the model's Coulomb friction is not removed
  const double end = r.t(last);
  INFO("the fall ends at " << end << " s; lowest point " << examples::height_above_floor(puma(), r.q.row(last).transpose())
                           << " m above the floor; " << r.evaluations << " evaluations of q̈");
  CHECK(end <= arm().duration);
  for (Eigen::Index s = 0; s < last; ++s)
    CHECK(examples::height_above_floor(puma(), r.q.row(s).transpose()) > 0);
  // On the floor at the end if the event stopped it (to the integrator's tolerance, the second run's
  // steps differ from the first's), else the full duration.
  if (end < arm().duration)
    CHECK(std::abs(examples::height_above_floor(puma(), r.q.row(last).transpose())) < 1e-6);
  const EnergyAudit a = energy_audit(puma(), r);
  INFO("W " << r.friction_work(last) << " J, drift " << a.drift << " J, bound " << a.bound << " J");
  CHECK(a.conserved());  // E(t) = E0 + W(t)
}

TEST_CASE("halving the Coulomb velocity scale moves the fall by less than the bound stated",
          "[examples][falling_arm]") {
  // The regularisation changes the friction only while |q̇| < v_s: stuck joints creep at < v_s (so
  // < v_s T in angle), sliding joints pass through the band in ~v_s·M/Tc. Halving v_s must move
  // every joint's angle by less than v_s T at every sample of the same clock — the effect on what
  // the figure draws, ≤ 2 mrad (0.1°). Measured: see the INFO line.
  examples::FallingArm fine = arm();
  fine.coulomb_velocity = 0.5 * arm().coulomb_velocity;
  fine.floor_below_base = 1e3;  // no event: the two runs share one clock
  examples::FallingArm coarse = fine;
  coarse.coulomb_velocity = arm().coulomb_velocity;
  const FdynResult a = examples::fall(puma(), start(), coarse);
  const FdynResult b = examples::fall(puma(), start(), fine);
  REQUIRE(a.t.size() == b.t.size());
  const double moved = (a.q - b.q).cwiseAbs().maxCoeff();
  INFO("largest change " << moved << " rad; bound " << arm().coulomb_velocity * arm().duration << " rad");
  CHECK(moved < arm().coulomb_velocity * arm().duration);
}
