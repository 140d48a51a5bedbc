// Exercise: the toolbox session's second half (lecture: "Friction", "Payload effect", "Base Force",
// and the J(q)ᵀW term of Q = M(q)q̈ + C(q,q̇)q̇ + F(q̇) + G(q) + J(q)ᵀW), on the robot's parameters
// as the toolbox prints them with p560.links(1).dyn: m, r, I on the link side; Jm, B, Tc and the
// gear ratio G on the motor side. Read them from robot.links[i].dyn (dynlab/model/robot.hpp).
#pragma once

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "exercise.hpp"

namespace dynlab::exercise {

/// τ_f: the friction torque on each joint at velocity q̇ (n values, N·m), viscous and Coulomb
/// through the gear ratio: τ_f = −|G| (B |G| q̇ + Tc), with Tc = Tc+ for q̇ > 0, Tc− for q̇ < 0
/// and no Coulomb friction at rest. The equations of motion carry F(q̇) = −τ_f.
VecX friction_torque(const Robot& robot, const VecX& qd);

/// The toolbox's payload(m, p): the robot with a payload of mass m (kg) whose centre of mass is
/// p (m) in the last link's frame. It replaces the last link's mass and centre of mass (it does
/// not add to them); the inertia tensor stays. Do it by hand, not with lib's with_payload.
Robot payload(Robot robot, double m, const Vec3& p);

/// Wb = [f; n]: the wrench the base exerts on link 1 when the arm is held at rest at q, in frame
/// {0}, the moment about {0}'s origin (the toolbox's [Q, Wb] = rne(q, qz, qz)). At rest it
/// carries the whole weight: f = Σ mᵢ g, n = Σ p_Cᵢ × mᵢ g, with g the robot's gravity vector
/// in frame {0} (model.gravity_base(), upward) and p_Cᵢ link i's centre of mass in frame {0}.
Vec6 base_wrench_at_rest(const Model& model, const VecX& q);

/// The J(q)ᵀW term: the joint torques that a wrench W = [F; M] which the end-effector exerts on
/// the environment adds to rne's τ, W in the end-effector frame (the toolbox's 'fext'; moment
/// about that frame's origin). n values, N·m. The robots of this exercise have no tool
/// transform, so the end-effector frame is the last link's frame n.
VecX external_wrench_torque(const Model& model, const VecX& q, const Vec6& W);

/// G²Jm: each motor's rotor inertia seen from its link through the gearbox (n values, kg m²).
VecX motor_inertia(const Robot& robot);

/// The toolbox's itorque(q, q̈): the inertial torque M q̈ with the motors' inertia on M's
/// diagonal, (M + diag(G²Jm)) q̈, given the rigid-body inertia matrix M (n × n) at q.
VecX inertial_torque(const MatX& M, const Robot& robot, const VecX& qdd);

}  // namespace dynlab::exercise
