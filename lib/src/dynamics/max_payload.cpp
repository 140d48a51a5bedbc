// The largest point-mass payload at the tool within joint torque bounds (max_payload.hpp).
#include "dynlab/dynamics/max_payload.hpp"

#include <stdexcept>

#include "dynlab/dynamics/gravity.hpp"

namespace dynlab {

PayloadLimit max_payload(const Model& model, const VecX& q, const TorqueBounds& bounds) {
  const Vec3 g = model.robot().gravity;  // the base's upward acceleration: the tool pushes along it
  if (!(g.norm() > 0)) throw std::invalid_argument("max_payload: the robot has no gravity");
  const DirectionalForceLimit limit = max_static_force(model, q, bounds, g, gravload(model, q));
  PayloadLimit out;
  out.mass = limit.force / g.norm();
  out.limiting_joint = limit.limiting_joint;
  out.tau = limit.tau;
  return out;
}

}  // namespace dynlab
