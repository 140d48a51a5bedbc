// Model answer: the toolbox session's second half, from the parameters p560.links(i).dyn prints.
//   τ_f = −|G| (B |G| q̇ + Tc),  payload: m_n = m, r_n = p,  Wb = [Σ m g; Σ p_C × m g] at rest,
//   τ_W = J_eᵀ W,  G²Jm,  itorque = (M + diag(G²Jm)) q̈.
#include "toolbox_dynamics.hpp"

#include <cmath>

namespace dynlab::exercise {

VecX friction_torque(const Robot& robot, const VecX& qd) {
  VecX tau_f(qd.size());
  for (Eigen::Index i = 0; i < qd.size(); ++i) {
    const LinkDynamics& d = robot.links[static_cast<std::size_t>(i)].dyn;
    const double Tc = qd(i) > 0 ? d.Tc_pos : qd(i) < 0 ? d.Tc_neg : 0.0;  // Coulomb: the sign of q̇
    const double G = std::abs(d.G);
    tau_f(i) = 0.0 - G * (d.B * G * qd(i) + Tc);  // the motor's, through the gearbox (0 − …: no −0 at rest)
  }
  return tau_f;
}

Robot payload(Robot robot, double m, const Vec3& p) {
  LinkDynamics& last = robot.links.back().dyn;
  last.m = m;  // replaced, as the toolbox does: the payload is the last link's new mass
  last.r = p;
  return robot;
}

Vec6 base_wrench_at_rest(const Model& model, const VecX& q) {
  const ChainFrames frames = chain_frames(model, q);
  const Transform base_from_world = frames.base.inverse();
  const Vec3 g = model.gravity_base();
  Vec6 Wb = Vec6::Zero();
  for (int i = 0; i < model.n(); ++i) {
    const LinkDynamics& d = model.robot().links[static_cast<std::size_t>(i)].dyn;
    const Vec3 p_C = base_from_world * (frames.link[static_cast<std::size_t>(i)] * d.r);  // in {0}
    Wb.head<3>() += d.m * g;
    Wb.tail<3>() += p_C.cross(d.m * g);
  }
  return Wb;
}

VecX external_wrench_torque(const Model& model, const VecX& q, const Vec6& W) {
  return jacobe(model, q).transpose() * W;  // W is in the end-effector frame, so is J_e
}

VecX motor_inertia(const Robot& robot) {
  VecX Jm_link(static_cast<Eigen::Index>(robot.links.size()));
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const LinkDynamics& d = robot.links[i].dyn;
    Jm_link(static_cast<Eigen::Index>(i)) = d.G * d.G * d.Jm;  // the rotor turns G times as fast
  }
  return Jm_link;
}

VecX inertial_torque(const MatX& M, const Robot& robot, const VecX& qdd) {
  const MatX M_motor = M + MatX(motor_inertia(robot).asDiagonal());
  return M_motor * qdd;
}

}  // namespace dynlab::exercise
