// The toolbox session's qz -> qr with a clock (timed_trajectory.hpp).
#include "dynlab/examples/timed_trajectory.hpp"

namespace dynlab::examples {

VecX TimedTrajectory::times(double seconds) const {
  return VecX::LinSpaced(samples, 0.0, seconds);
}

const TimedTrajectory& timed_trajectory() {
  static const TimedTrajectory example = [] {
    const ToolboxSession& session = toolbox_session();
    TimedTrajectory e;
    e.robot = session.robot;
    e.from = session.jtraj_from;
    e.to = session.jtraj_to;
    e.duration = 2.0;
    e.samples = 51;
    e.durations = {0.25, 0.5, 1.0, 2.0, 4.0};
    e.path = session.provenance;
    e.timing = {
        Source::ours,
        "the lecture's jtraj(qz, qr, 10) has none; the durations are the courseware's choice"};
    return e;
  }();
  return example;
}

}  // namespace dynlab::examples
