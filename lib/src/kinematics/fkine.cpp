// Forward kinematics: compose the link transforms outward from the base (the toolbox's fkine).
#include "dynlab/kinematics/fkine.hpp"
#include "compose.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace dynlab {

void check_size(const Model& model, const VecX& v, const char* what) {
  if (v.size() != model.n())
    throw std::invalid_argument(fmt::format("{} has {} values; {} has {} joints", what, v.size(),
                                            model.robot().name, model.n()));
  if (!v.allFinite())
    throw std::invalid_argument(fmt::format("{} has a non-finite value (NaN or infinity)", what));
}

void chain_frames(const Model& model, const VecX& q, ChainFrames& out) {
  check_size(model, q, "q");
  out.n = model.n();
  out.base = model.base();
  JointAngles angle;
  joint_angles(model, q, angle);
  Transform T = model.base();
  for (int i = 0; i < model.n(); ++i) {
    Transform X;  // ^{i-1}_{i}T
    parent_from_body(model.body(i), angle[i], X);
    T = compose(T, X);
    out.body[static_cast<std::size_t>(i)] = T;
    out.link[static_cast<std::size_t>(i)] = compose(T, model.body(i).X_link);
  }
  out.tool = compose(T, model.tool_from_last_body());
}

ChainFrames chain_frames(const Model& model, const VecX& q) {
  ChainFrames frames;
  chain_frames(model, q, frames);
  return frames;
}

Transform fkine(const Model& model, const VecX& q) { return chain_frames(model, q).tool; }

}  // namespace dynlab
