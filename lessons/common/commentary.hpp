// Sentences that describe a lesson's result, derived from the result itself: which component of
// the base wrench carries the weight, which joint carries the most, what share of a torque is
// friction. They are true for any robot, pose and gravity the lesson is given (the Puma's "f_z"
// and "joints 2 and 3" are only what they say for the Puma at rest).
#pragma once

#include <string>

#include "dynlab/model/model.hpp"
#include "dynlab/types.hpp"

namespace dynlab::lesson {

/// The base's share of the weight: "f_z = 230.0445 N = m g (total link mass 23.4500 kg ...)" at
/// rest, or "no gravity: ..." — from the base wrench the lesson computed. Both the wrench and
/// gravity_0 (the base's upward acceleration) are in frame {0}.
std::string base_load(const Vec6& base_wrench, const Vec3& gravity_0, double total_mass, bool at_rest);

/// Along a trajectory of gravity torques (one row per step): the joint that carries the most at the
/// start, and whether its torque falls or rises by the end; "no gravity torque..." when all zero.
std::string heaviest_joint(const MatX& torques);

/// Joint `joint` (0-based) turning alone at speed: its torque's friction share ("entirely
/// friction" when friction is all of it, else "N % friction") and the joints the motion loads through the velocity terms.
std::string spin_breakdown(const VecX& tau, const VecX& friction_torque, int joint);

/// The unit of a per-joint quantity: `revolute` ("N·m") when every joint is revolute, else e.g.
/// "N·m (N for joint 3)" naming the prismatic joints, whose entries are in `prismatic` ("N").
std::string joint_units(const Model& model, const std::string& revolute, const std::string& prismatic);

/// The unit of joint i's entry (0-based): `revolute` or `prismatic` by its type.
std::string joint_unit(const Model& model, int joint, const std::string& revolute, const std::string& prismatic);

}  // namespace dynlab::lesson
