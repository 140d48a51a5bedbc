// The robot description: a serial chain of links as a robot file states it (Robotics Toolbox
// conventions, ../shared/puma560-parameters.md). Plain data; compile it into a Model to compute.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynlab/types.hpp"

namespace dynlab {

enum class JointType { revolute, prismatic };

/// How a link's kinematics was written. Every kind compiles to A = pre * motion(q) * post.
enum class Convention {
  standard_dh,  ///< A = Rz(theta) Tz(d) Tx(a) Rx(alpha); link frame at the distal joint
  modified_dh,  ///< A = Rx(alpha) Tx(a) Rz(theta) Tz(d) (Craig); link frame on its own joint
  general,      ///< pre and post given directly (URDF); the joint moves about / along z
};

/// Denavit-Hartenberg parameters. For a revolute joint theta = q + offset; for a prismatic joint
/// d = q + offset, and the stored theta (or d) is the fixed one.
struct DhParameters {
  double theta = 0, d = 0, a = 0, alpha = 0;
};

struct JointLimits {
  double lower = 0, upper = 0;
};

/// Where a model element was written, for error messages (file:line:column).
struct SourceLocation {
  std::string file;
  int line = 0, column = 0;
  std::string str() const;  ///< "file:line:column", or "file" when line is unknown
};

/// The dynamics of one link: the fields of the toolbox's `Link.dyn` display.
struct LinkDynamics {
  double m = 0;           ///< mass (kg)
  Vec3 r = Vec3::Zero();  ///< centre of mass in the link frame (m)
  /// Inertia tensor about the COM in link-frame axes (kg m^2), the lecture's convention:
  /// diagonal Ixx Iyy Izz, off-diagonal -Ixy -Ixz -Iyz with Ixy = integral of x y rho dV.
  Mat3 I = Mat3::Zero();
  double Jm = 0;      ///< motor rotor inertia (kg m^2, motor side)
  double B = 0;       ///< viscous friction (N m s/rad, motor side)
  double Tc_pos = 0;  ///< Coulomb friction for qd > 0 (N m, motor side), the toolbox's Tc(1)
  double Tc_neg = 0;  ///< Coulomb friction for qd < 0 (N m, motor side), the toolbox's Tc(2)
  double G = 0;       ///< gear ratio, motor angle / link angle (only |G| and G^2 matter)
};

struct Link {
  std::string name;
  JointType type = JointType::revolute;
  Convention convention = Convention::standard_dh;
  DhParameters dh;                  ///< meaningful for the two DH conventions
  Transform pre, post;              ///< for Convention::general (derived for DH by kinematic_parts)
  double offset = 0;                ///< joint coordinate offset: motion uses q + offset
  std::optional<JointLimits> qlim;  ///< joint limits (rad or m)
  LinkDynamics dyn;
  SourceLocation where;             ///< where the link was defined
};

struct NamedConfiguration {
  std::string name;   ///< the name in commands and the lecture: "qr"
  VecX q;
  std::string title{};  ///< what the pose is, in words a student reads: "ready, arm up" (may be empty)
};

struct Robot {
  std::string name;          ///< the model's name in commands: "puma560"
  std::string title;         ///< the name a student reads: "Puma 560" (empty: `name`)
  std::string manufacturer;
  std::string comment;  ///< free text: where the parameters come from
  std::vector<Link> links;
  Transform base, tool;
  Vec3 gravity = Vec3(0, 0, 9.81);  ///< acceleration the base must have to cancel gravity (world)
  std::vector<NamedConfiguration> configurations;
  SourceLocation where;  ///< the file it came from

  int n() const { return static_cast<int>(links.size()); }
  /// The robot's name in prose, captions and titles: its `title`, or its `name` if it has none.
  const std::string& display_name() const { return title.empty() ? name : title; }
  /// The named configuration, or nullptr if there is none of that name.
  const VecX* configuration(std::string_view config_name) const;
};

/// The split of a link's transform A = pre * motion(q + offset) * post, for any convention.
struct KinematicParts {
  Transform pre, post;
};
KinematicParts kinematic_parts(const Link& link);

/// The joint's own motion: Rz(q) for a revolute joint, Tz(q) for a prismatic one.
Transform joint_motion(JointType type, double q);

/// The link transform A_j(q) = pre * motion(q + offset) * post (the toolbox's Link.A).
Transform link_transform(const Link& link, double q);

/// Replace the last link's mass and centre of mass, as the toolbox's payload(m, p) does (it does
/// not add; the inertia tensor stays).
Robot with_payload(Robot robot, double mass, const Vec3& com);

const char* to_string(JointType type);
const char* to_string(Convention convention);

}  // namespace dynlab
