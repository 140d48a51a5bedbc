// The toolbox session's robot falling from qz (falling_arm.hpp).
#include "dynlab/examples/falling_arm.hpp"

#include <algorithm>

#include "dynlab/examples/timed_trajectory.hpp"
#include "dynlab/kinematics/fkine.hpp"

namespace dynlab::examples {

const FallingArm& falling_arm() {
  static const FallingArm example = [] {
    const TimedTrajectory& motion = timed_trajectory();
    FallingArm e;
    e.robot = motion.robot;
    e.from = motion.from;  // qz: the upper arm horizontal, where gravity pulls hardest
    e.duration = motion.duration;
    e.samples = motion.samples;  // the same clock as the jtraj animation
    e.coulomb_velocity = 1e-3;   // a stuck joint creeps < 1 mrad/s: < 0.1° over the fall
    e.floor_below_base = 0.6;    // the pedestal's height: the shoulder 0.6 m above the floor
    e.provenance = {Source::ours,
                    "the lecture runs no forward dynamics; release pose, duration, floor and the "
                    "Coulomb velocity scale are the courseware's choice"};
    return e;
  }();
  return example;
}

double floor_z(const Model& model, const FallingArm& e) {
  return model.robot().base.p.z() - e.floor_below_base;
}

double height_above_floor(const Model& model, const VecX& q, const FallingArm& e) {
  const ChainFrames f = chain_frames(model, q);
  double lowest = f.tool.p.z();
  for (int i = 0; i < f.n; ++i) lowest = std::min(lowest, f.link[static_cast<std::size_t>(i)].p.z());
  return lowest - floor_z(model, e);
}

FdynResult fall(const Model& model, const VecX& q0, const FallingArm& e) {
  FdynOptions o;  // gravity, friction and the motors' inertia on, as the toolbox's
  o.samples = e.samples;
  o.coulomb_velocity = e.coulomb_velocity;
  o.stop = [&](double, const VecX& q, const VecX&) { return height_above_floor(model, q, e); };
  const FdynResult first = fdyn(model, e.duration, q0, VecX::Zero(model.n()), nullptr, o);
  if (!first.stopped) return first;
  o.stop = nullptr;  // the same solution over [0, end], evenly sampled
  return fdyn(model, first.t(first.t.size() - 1), q0, VecX::Zero(model.n()), nullptr, o);
}

}  // namespace dynlab::examples
