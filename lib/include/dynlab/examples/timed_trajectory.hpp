// The toolbox session's trajectory with a clock (lecture: "control signals (torques) for our robot
// to stick to a predefined trajectory"): jtraj(qz, qr, t) with t in seconds, so that q̇ and q̈ are
// real rates and the torques along it have all four terms Mq̈, Cq̇, G and F. The lecture gives the
// path (qz to qr) but no duration: the durations are the courseware's choice.
//
// Example:
//   const examples::TimedTrajectory& e = examples::timed_trajectory();
//   jtraj(qz, qr, e.times(e.duration));   // 51 samples over 2 s
#pragma once

#include <string>
#include <vector>

#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/types.hpp"

namespace dynlab::examples {

struct TimedTrajectory {
  std::string robot, from, to;    ///< the toolbox session's robot and its jtraj's poses
  double duration = 0;            ///< s, the lesson's and the figure's motion
  int samples = 0;                ///< points from 0 to duration
  std::vector<double> durations;  ///< s, the sweep that shows how the peak moves with duration
  Provenance path, timing;        ///< where the poses and where the durations come from
  /// `samples` times from 0 to `seconds`.
  VecX times(double seconds) const;
};
const TimedTrajectory& timed_trajectory();

}  // namespace dynlab::examples
