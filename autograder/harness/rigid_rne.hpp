// The rigid-body rne the harness hands to the students' functions that take an inverse-dynamics
// callable (equations-of-motion, trajectory-torques): the student's object file may not call lib's
// dynamics itself (the grader checks), so the harness gives it lib's rne without motors or
// friction, with gravity given in frame {0}.
#pragma once

#include <functional>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab::harness {

/// τ = rne(q, q̇, q̈) of m's rigid links; gravity is the base's upward acceleration in frame {0}.
inline std::function<VecX(const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& gravity)> rigid_rne_of(
    const Model& m) {
  return [&m](const VecX& q, const VecX& qd, const VecX& qdd, const Vec3& gravity) {
    RneOptions rigid;
    rigid.gravity = m.base().R * gravity;  // given in frame {0}; RneOptions takes the world frame
    rigid.friction = false;
    rigid.motor_inertia = false;
    return rne(m, q, qd, qdd, rigid);
  };
}

}  // namespace dynlab::harness
