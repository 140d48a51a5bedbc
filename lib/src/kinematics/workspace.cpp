// The sampled workspace: chain_frames over the joint ranges, the outermost point per direction.
#include "dynlab/kinematics/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/model/joint_range.hpp"

namespace dynlab {
namespace {

constexpr int az_bins = 16, el_bins = 8;  // directions seen from the base
constexpr int levels = 9;                 // grid levels per gridded joint
constexpr int grid_joints = 3;            // the joints that place the wrist
constexpr int random_samples = 256;

/// A fixed-seed linear congruential generator: reproducible on every platform, u in [0, 1).
class Uniform {
 public:
  double operator()() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) / 9007199254740992.0;  // 53 bits / 2^53
  }

 private:
  std::uint64_t state_ = 0x2545F4914F6CDD1DULL;
};

/// The direction bin of d (from the base): azimuth atan2(y, x), elevation asin(z / |d|).
int direction_bin(const Vec3& d) {
  const double len = d.norm();
  const double az = std::atan2(d.y(), d.x());
  const double el = len > 1e-12 ? std::asin(std::clamp(d.z() / len, -1.0, 1.0)) : 0;
  const int a = std::clamp(static_cast<int>((az + M_PI) / (2 * M_PI) * az_bins), 0, az_bins - 1);
  const int e = std::clamp(static_cast<int>((el + M_PI / 2) / M_PI * el_bins), 0, el_bins - 1);
  return a * el_bins + e;
}

}  // namespace

WorkspaceSample sample_workspace(const Model& model) {
  const int n = model.n();
  const Vec3 base = model.base().p;
  std::vector<JointLimits> range(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    range[static_cast<std::size_t>(i)] = joint_range(model.robot().links[static_cast<std::size_t>(i)]);
  std::vector<Vec3> best(az_bins * el_bins);
  std::vector<double> best_d(az_bins * el_bins, -1);
  WorkspaceSample out;
  auto consider = [&](const Vec3& p) {
    const double len = (p - base).norm();
    out.reach = std::max(out.reach, len);
    const auto b = static_cast<std::size_t>(direction_bin(p - base));
    if (len > best_d[b]) best_d[b] = len, best[b] = p;
  };
  const int gridded = std::min(n, grid_joints);
  int grid_samples = 1;
  for (int i = 0; i < gridded; ++i) grid_samples *= levels;
  Uniform uniform;
  VecX q(n);
  ChainFrames frames;
  for (int sample = 0; sample < grid_samples + random_samples; ++sample) {
    int code = sample;
    for (int i = 0; i < n; ++i) {
      double u;
      if (sample < grid_samples && i < gridded) {
        u = static_cast<double>(code % levels) / (levels - 1);
        code /= levels;
      } else {
        u = uniform();
      }
      q(i) = joint_range_at(range[static_cast<std::size_t>(i)], u);
    }
    chain_frames(model, q, frames);
    for (int i = 0; i < n; ++i) consider(frames.body[static_cast<std::size_t>(i)].p);
    consider(frames.tool.p);
  }
  for (std::size_t b = 0; b < best.size(); ++b)
    if (best_d[b] >= 0) out.points.push_back(best[b]);
  return out;
}

}  // namespace dynlab
