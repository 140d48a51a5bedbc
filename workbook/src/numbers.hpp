// The workbook's computed numbers: every value a chapter prints, computed by lib (or read from
// the worked examples) once per build, in one place, and the workbook's one way of printing them.
// A chapter's prose binds to these fields; it neither computes nor types a number of its own.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/model/model.hpp"

namespace dynlab::workbook {

/// Every number the workbook prints, computed once per build.
struct Numbers {
  Model puma, two;
  VecX qn, qz, qr;
  VecX tau_qn, tau_qn_nograv, G_qn, tau_qd1, qd1;
  Eigen::Vector2d lag_theta, lag_thetad, lag_thetadd;  ///< the twolink example's state
  MatX M_qn, M_rigid_qn, M_loaded, C_qn, q_traj, tau_traj;
  Vec6 base_wrench;           ///< Wb of the loaded arm at qn (the lecture's, after the payload)
  Vec6 base_wrench_unloaded;  ///< Wb at qn before the payload
  VecX tau_f_qd1;             ///< friction τ_f at q̇ = qd1 (the toolbox-dynamics chapter)
  VecX armature;              ///< G²Jm of every joint
  double loaded_mass = 0;
  double loaded_weight = 0;  ///< Σ m g of the loaded arm (N)
  double puma_g = 0;         ///< |g| of the Puma model (m/s²)
  Eigen::Vector2d statics_tau;   ///< τ = Jᵀ F_tip: the weight's moment (N·m)
  Eigen::Vector2d statics_hold;  ///< τ_hold = −τ: what the motors supply (N·m)
  Eigen::Vector2d raised_deg;  ///< the statics arm pointing straight up (degrees)
  Eigen::Vector2d raised_tau;  ///< its torques holding the load there (N·m)
  double body_turn_deg = 0;    ///< the rotating body's turn about z (degrees)
  const examples::StaticsArm& arm = examples::statics_arm();
  const examples::RotatingBody& body = examples::rotating_body();
  const examples::SolidBox& solid = examples::box();
  const examples::ToolboxSession& session = examples::toolbox_session();
  VecX qd_coriolis;
  Planar2rParameters p2;
  Planar2rTerms lag;
  MassProperties box;
  PointAccelerationTerms acc;

  Numbers();
};

/// The numbers of one build (computed on first use).
const Numbers& numbers();

// --- the workbook's way of printing a number: the one policy is workbook::number (expected.hpp)
// ---

/// A computed value with fixed `digits` decimals.
std::string num(double x, int digits = 4);
/// A parameter of a worked example as typed in prose: its shortest form, a true minus sign.
std::string par(double x);
/// Text written elsewhere (a grader case's note: "τ = [-196, -98]") with each hyphen-minus that
/// starts a number replaced by the true minus sign U+2212, as the workbook prints numbers.
std::string typeset_minus(const std::string& text);
/// "(x, y, z)" of a worked example's parameters.
std::string par3(const Vec3& v);
/// "(x, y, z)" of a computed vector, each with four decimals.
std::string vec3(const Vec3& v);
/// "0, 0, 1, 0, 0, 0" of a vector of parameters.
std::string row_text_commas(const VecX& v);
/// "a  b  c" of a computed vector.
std::string row_text(const VecX& v, int digits = 4);
std::vector<std::string> cells(const VecX& v, int digits = 4);
std::vector<std::vector<std::string>> matrix_cells(const MatX& m, int digits = 4);
/// Where an example's numbers come from, as a clause: "the courseware's choice: ...".
std::string origin(const examples::Provenance& p);
/// "jtraj(qz, qr, 10)" of the toolbox session.
std::string jtraj_call(const examples::ToolboxSession& s);
/// The same call as captions set it, markup with the poses' subscripts: "jtraj(q<sub>z</sub>, …)".
std::string jtraj_maths(const examples::ToolboxSession& s);

}  // namespace dynlab::workbook
