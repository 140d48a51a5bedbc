// The toolbox session's robot falling from qz (falling_arm.hpp).
#include "dynlab/examples/falling_arm.hpp"

#include "dynlab/examples/timed_trajectory.hpp"

namespace dynlab::examples {

const FallingArm& falling_arm() {
  static const FallingArm example = [] {
    const TimedTrajectory& motion = timed_trajectory();
    FallingArm e;
    e.robot = motion.robot;
    e.from = motion.from;  // qz: the arm horizontal, where gravity pulls hardest
    e.duration = motion.duration;
    e.samples = motion.samples;  // the same clock as the jtraj animation
    e.provenance = {Source::ours,
                    "the lecture runs no forward dynamics; release pose and duration are the "
                    "courseware's choice"};
    return e;
  }();
  return example;
}

}  // namespace dynlab::examples
