// τ = J_Pᵀ W for a wrench at a point of link k (statics_on_link.hpp).
#include "dynlab/dynamics/statics_on_link.hpp"

#include <stdexcept>
#include <string>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jacobian.hpp"

namespace dynlab {

VecX statics_on_link(const Model& model, const VecX& q, int k, const Vec3& point,
                     const Vec6& wrench) {
  if (k < 0 || k >= model.n())
    throw std::invalid_argument("statics_on_link: link " + std::to_string(k) + " is not 0.." +
                                std::to_string(model.n() - 1));
  if (!wrench.allFinite() || !point.allFinite())
    throw std::invalid_argument("statics_on_link: a non-finite point or wrench");
  const ChainFrames frames = chain_frames(model, q);
  const auto i = static_cast<std::size_t>(k);
  // The point from link frame k (DH) to body frame k, the frame point_jacobian takes.
  const Vec3 in_body = frames.body[i].inverse() * (frames.link[i] * point);
  return point_jacobian(model, frames, k, in_body).transpose() * wrench;
}

}  // namespace dynlab
