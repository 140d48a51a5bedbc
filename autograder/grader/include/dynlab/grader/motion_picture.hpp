// The motion of a trajectory case in report.html (issues 18, 20): the robot moving along
// jtraj(q0, q1, t), lib's quintic at the case's times, as an animated PNG a browser plays (any PNG
// viewer shows its first frame), small and rendered once per motion (render_cache.hpp); where the
// grader has no 3D renderer (built without OSMesa, or DYNLAB_RENDER3D=off), a 2D side view of the
// poses with the sentence why.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynlab/grader/grade.hpp"

namespace dynlab::grader {

/// The animation's size and length: small enough to render for each distinct motion of a batch.
inline constexpr int motion_width = 320, motion_height = 240;
inline constexpr int motion_max_frames = 26;
/// The seconds the last frame stays before the motion starts again.
inline constexpr double motion_hold_s = 1.0;

/// The samples of t drawn as frames: 0, s, 2s, ... and the last, with the smallest stride s that
/// keeps them within max_frames (all of them when there are few enough).
std::vector<Eigen::Index> motion_samples(Eigen::Index samples, int max_frames = motion_max_frames);

/// Whether the case has a motion: inputs "robot", "q0", "q1" (one value per joint) and "t"
/// (at least two finite times, increasing).
bool has_motion(const CaseResult& c);

/// The HTML of the case's motion: an <img> of the APNG, frame k the robot at the sample
/// motion_samples()[k], shown until the next drawn sample (the last for motion_hold_s), with a
/// caption; or the side view and the note why. Empty when the case has no motion or drawing fails.
std::string motion_picture(const CaseResult& c);

}  // namespace dynlab::grader
