// The courseware's worked examples, each defined once with where its numbers come from. Lessons,
// figures and the workbook read their parameters from here (a change of mass or g moves all of
// them at once) and evaluate them with lib's mathematics; nothing here computes anything new.
// This is teaching data, one layer above lib's dynamics: lib's model, kinematics and dynamics
// never include it.
//
// Example:
//   const examples::StaticsArm& arm = examples::statics_arm();
//   arm.tip_force();   // (0, −98) N: the lecture's 10 kg at g = 9.8 m/s²
//   arm.torques();     // (−196, −98) N·m with the courseware's l₁ = l₂ = 1 m
#pragma once

#include <string>

#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/model/robot.hpp"
#include "dynlab/types.hpp"

namespace dynlab::examples {

/// Where a number of an example comes from.
enum class Source {
  lecture,  ///< printed in Lecture 14
  toolbox,  ///< the Robotics Toolbox (its models or the lecture's toolbox session)
  ours,     ///< chosen by the courseware; the lecture gives none
  student,  ///< drawn for one student within stated ranges (student_variant.hpp)
};

/// "the lecture's", "the Robotics Toolbox's", "the courseware's choice", "this student's own".
const char* to_string(Source source);

/// One group of parameters and its origin, said in a sentence a reader can be shown.
struct Provenance {
  Source source = Source::ours;
  std::string note;  ///< e.g. "the lecture gives the formulas without numbers"
};

/// A point Q fixed on a rotating body {B} (lecture: "Acceleration of a Rigid Body"): an arm on a
/// turntable that turns and speeds up, on a cart that accelerates; a wheel {C} spins on the arm.
struct RotatingBody {
  Vec3 rpy = Vec3::Zero();          ///< ᴬ_BR as roll, pitch, yaw (rad)
  FrameMotion body;                 ///< {B} in {A}: R = rpy_to_matrix(rpy), Ω, Ω̇, V̇_BORG
  PointMotion point;                ///< Q in {B} (fixed in the body: no velocity, no acceleration)
  Vec3 wheel_omega = Vec3::Zero();  ///< ᴮΩ_C (rad/s, in {B})
  Vec3 wheel_omegadot = Vec3::Zero();  ///< ᴮΩ̇_C (rad/s², in {B})
  Provenance provenance;
};
const RotatingBody& rotating_body();

/// A solid box of uniform density (lecture: "Mass Distribution"), its tensor moved to a corner
/// (the parallel-axis theorem) and turned by `rpy`.
struct SolidBox {
  double mass = 0;           ///< kg
  Vec3 size = Vec3::Zero();  ///< sides a, b, c along x, y, z (m)
  Vec3 about =
      Vec3::Zero();  ///< the point of the parallel-axis theorem, in the box's centre frame (m)
  Vec3 rpy = Vec3::Zero();  ///< the axes the tensor is rotated to (rad)
  Provenance provenance;
  /// lib's solid_box for these parameters.
  MassProperties mass_properties() const;
};
const SolidBox& box();

/// The planar two-link arm holding a weight at its tip (lecture: "Static Forces - Example").
struct StaticsArm {
  double l1 = 0, l2 = 0;  ///< link lengths (m)
  double link_mass = 0;   ///< each link's own mass (kg); not part of the static example
  Provenance arm;         ///< where l₁, l₂ and the link masses come from
  double load_mass = 0;   ///< kg held at the tip
  double g = 0;           ///< m/s²
  Eigen::Vector2d theta = Eigen::Vector2d::Zero();  ///< θ₁, θ₂ (rad)
  Provenance load;                                  ///< where the mass, g and the pose come from
  /// F_tip = (0, −m g) (N): the weight, in the arm's plane.
  Eigen::Vector2d tip_force() const;
  /// lib's planar_2r_statics: τ = Jᵀ F_tip (N·m) at theta.
  Eigen::Vector2d torques() const;
  /// The arm as mdl_twolink models it: point masses link_mass at the links' middles, in a
  /// vertical plane (standard DH along x, base acceleration g ŷ), without the load.
  Robot robot() const;
};
const StaticsArm& statics_arm();

/// The lecture's toolbox session on the Puma 560 (lecture: "Rigid-Body Equations of Motions"):
/// the robot, the pose every term is evaluated at, the trajectory, the Coriolis velocity and the
/// payload of its commands, e.g. p560.inertia(qn), jtraj(qz, qr, 10), p560.payload(2.5, [0 0 0.1]).
struct ToolboxSession {
  std::string robot;          ///< lib's model name
  std::string configuration;  ///< the named pose of rne, gravload, inertia, coriolis
  std::string jtraj_from, jtraj_to;
  int jtraj_steps = 0;
  int coriolis_joint = 0;              ///< q̇ = e_j (0-based) for p560.coriolis(qn, qd)
  double payload_mass = 0;             ///< kg
  Vec3 payload_offset = Vec3::Zero();  ///< m, in the last link's frame
  Provenance provenance;
};
const ToolboxSession& toolbox_session();

/// The small arm the Newton-Euler data-flow figure is drawn for (lecture: "The Newton-Euler
/// Formulation"): three revolute links in a vertical plane (standard DH, links along x), each a
/// uniform rod, gravity in the plane pulling along −y, at one moving state.
struct NewtonEulerArm {
  Vec3 lengths = Vec3::Zero();  ///< a₁, a₂, a₃ (m)
  Vec3 masses = Vec3::Zero();   ///< m₁, m₂, m₃ (kg)
  double g = 0;                 ///< m/s²
  Vec3 q = Vec3::Zero(), qd = Vec3::Zero(), qdd = Vec3::Zero();  ///< rad, rad/s, rad/s²
  Provenance provenance;
  /// The arm as a robot lib's algorithms take: rods about their middles, base acceleration g ŷ.
  Robot robot() const;
};
const NewtonEulerArm& newton_euler_arm();

/// The planar two-link arm the Lagrangian formulation is worked for (lecture: "Lagrangian
/// Formulation of Manipulator Dynamics", the textbook's arm): the lagrange assignment's fixed
/// cases. The lecture's set reads mdl_twolink's numbers (m1 = m2 = 1 kg, l1 = 1 m,
/// lc1 = lc2 = 0.5 m, I1 = I2 = 0, g = 9.81 m/s²).
struct LagrangeArm {
  Planar2rParameters parameters;
  Provenance provenance;
};
const LagrangeArm& lagrange_arm();

/// Every worked example at once: the lecture's set, or one student's (student_variant.hpp).
struct Examples {
  RotatingBody rotating_body;
  SolidBox box;
  StaticsArm statics_arm;
  ToolboxSession toolbox_session;
  NewtonEulerArm newton_euler_arm;
  LagrangeArm lagrange_arm;
  std::string student;  ///< the student ID the set was drawn for; empty for the lecture's
};

/// The lecture's set: the numbers above, as the lecture and the courseware define them.
const Examples& lecture_examples();

/// The set the accessors above read: the lecture's until select_examples is called. A room calls
/// it once, at startup in main, before it reads any example (references handed out stay valid and
/// read the new set). Not thread-safe: nothing may read an example while it runs.
const Examples& selected_examples();
void select_examples(const Examples& examples);

}  // namespace dynlab::examples
