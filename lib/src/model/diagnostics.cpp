// Validation of a robot against the laws a physical model obeys (mass, inertia, limits, numbers).
#include "dynlab/model/diagnostics.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>

namespace dynlab {

std::string Diagnostic::str() const {
  std::string s = where.str();
  if (!s.empty()) s += ": ";
  s += severity == Severity::error ? "error: " : "warning: ";
  if (!link.empty()) s += "link '" + link + "': ";
  return s + message;
}

namespace {

bool finite(const Transform& T) { return T.R.allFinite() && T.p.allFinite(); }

struct NamedValue {
  const char* name;
  double value;
};

/// The first of the values beyond max_parameter_magnitude, if any.
std::optional<NamedValue> out_of_range(std::initializer_list<NamedValue> values) {
  for (const NamedValue& v : values)
    if (std::abs(v.value) > max_parameter_magnitude) return v;
  return std::nullopt;
}

std::string range_message(const NamedValue& v) {
  return fmt::format("{} = {:g} is beyond the physical range of a manipulator (|value| <= {:g} in "
                     "SI units)", v.name, v.value, max_parameter_magnitude);
}

template <typename Derived>
double largest(const Eigen::MatrixBase<Derived>& m) {
  return m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
}

bool is_rotation(const Mat3& R) {
  return (R * R.transpose() - Mat3::Identity()).norm() < 1e-9 && R.determinant() > 0;
}

class Checker {
 public:
  std::vector<Diagnostic> found;

  void error(const SourceLocation& where, const std::string& link, const std::string& message) {
    found.push_back({Severity::error, where, link, message});
  }
  void warning(const SourceLocation& where, const std::string& link, const std::string& message) {
    found.push_back({Severity::warning, where, link, message});
  }

  void link(const Link& l) {
    const LinkDynamics& d = l.dyn;
    const bool numbers_finite =
        std::isfinite(l.dh.theta) && std::isfinite(l.dh.d) && std::isfinite(l.dh.a) &&
        std::isfinite(l.dh.alpha) && std::isfinite(l.offset) && finite(l.pre) && finite(l.post) &&
        std::isfinite(d.m) && d.r.allFinite() && d.I.allFinite() && std::isfinite(d.Jm) &&
        std::isfinite(d.B) && std::isfinite(d.Tc_pos) && std::isfinite(d.Tc_neg) &&
        std::isfinite(d.G) &&
        (!l.qlim || (std::isfinite(l.qlim->lower) && std::isfinite(l.qlim->upper)));
    if (!numbers_finite) {
      error(l.where, l.name, "a parameter is not a finite number (NaN or infinity)");
      return;
    }
    if (!in_range(l)) return;
    if (l.convention == Convention::general && (!is_rotation(l.pre.R) || !is_rotation(l.post.R)))
      error(l.where, l.name, "a joint transform's rotation is not orthonormal with determinant +1");
    if (d.m < 0)
      error(l.where, l.name,
            fmt::format("negative mass m = {:g} kg: mass is never negative", d.m));
    if (d.Jm < 0 || d.B < 0)
      error(l.where, l.name, "negative motor inertia Jm or viscous friction B: both are >= 0");
    if (l.qlim && l.qlim->lower > l.qlim->upper)
      error(l.where, l.name,
            fmt::format("joint limits lower {:g} > upper {:g}", l.qlim->lower, l.qlim->upper));
    inertia(l, d);
  }

  /// True when every parameter of l is within max_parameter_magnitude; else one error naming it.
  bool in_range(const Link& l) {
    const LinkDynamics& d = l.dyn;
    const double qlim = l.qlim ? std::max(std::abs(l.qlim->lower), std::abs(l.qlim->upper)) : 0.0;
    const std::optional<NamedValue> v = out_of_range(
        {{"theta", l.dh.theta}, {"d", l.dh.d}, {"a", l.dh.a}, {"alpha", l.dh.alpha},
         {"offset", l.offset}, {"a joint transform's translation", largest(l.pre.p)},
         {"a joint transform's translation", largest(l.post.p)}, {"mass m", d.m},
         {"COM r", largest(d.r)}, {"inertia I", largest(d.I)}, {"Jm", d.Jm}, {"B", d.B},
         {"Tc", d.Tc_pos}, {"Tc", d.Tc_neg}, {"G", d.G}, {"qlim", qlim}});
    if (v) error(l.where, l.name, range_message(*v));
    return !v;
  }

  void inertia(const Link& l, const LinkDynamics& d) {
    const double scale = 1e-12 * (1.0 + d.I.cwiseAbs().maxCoeff());
    if ((d.I - d.I.transpose()).cwiseAbs().maxCoeff() > scale) {
      error(l.where, l.name, "inertia tensor is not symmetric (I must equal its transpose)");
      return;
    }
    Eigen::SelfAdjointEigenSolver<Mat3> eig(d.I);
    const Vec3 p = eig.eigenvalues();  // ascending
    if (p(0) < -scale) {
      error(l.where, l.name,
            fmt::format("inertia tensor is not positive semi-definite (principal moment {:g} < 0): "
                        "kinetic energy would be negative", p(0)));
      return;
    }
    // One warning per link: a massless link's tensor breaks the triangle inequality as well.
    if (d.m == 0 && p(2) > 0)
      warning(l.where, l.name,
              "zero mass with a non-zero inertia tensor: no rigid body has it (it models a "
              "rotor's inertia); used as given");
    else if (p(0) + p(1) < p(2) - scale)
      warning(l.where, l.name,
              fmt::format("inertia tensor breaks the triangle inequality of principal moments "
                          "({:g} + {:g} = {:g} < {:g}): no rigid body has it; used as given",
                          p(0), p(1), p(0) + p(1), p(2)));
  }
};

}  // namespace

std::vector<Diagnostic> validate(const Robot& robot) {
  Checker check;
  const SourceLocation& where = robot.where;
  if (robot.links.empty()) check.error(where, "", "the robot has no links");
  if (robot.n() > max_joints)
    check.error(where, "", fmt::format("{} links: dynlab handles at most {}", robot.n(), max_joints));
  if (!finite(robot.base) || !finite(robot.tool) || !robot.gravity.allFinite())
    check.error(where, "", "base, tool or gravity has a non-finite number");
  else if (!is_rotation(robot.base.R) || !is_rotation(robot.tool.R))
    check.error(where, "", "the base or tool rotation is not orthonormal with determinant +1");
  else if (const std::optional<NamedValue> v =
               out_of_range({{"gravity", largest(robot.gravity)},
                             {"the base translation", largest(robot.base.p)},
                             {"the tool translation", largest(robot.tool.p)}}))
    check.error(where, "", range_message(*v));
  for (const Link& l : robot.links) check.link(l);
  for (const NamedConfiguration& c : robot.configurations) {
    if (c.q.size() != robot.n())
      check.error(where, "", fmt::format("configuration '{}' has {} values for {} joints", c.name,
                                         c.q.size(), robot.n()));
    else if (!c.q.allFinite())
      check.error(where, "", fmt::format("configuration '{}' has a non-finite value", c.name));
    else if (largest(c.q) > max_parameter_magnitude)
      check.error(where, "", fmt::format("configuration '{}' has a value beyond {:g}", c.name,
                                         max_parameter_magnitude));
  }
  return check.found;
}

std::vector<Diagnostic> check_or_throw(const Robot& robot, bool strict) {
  std::vector<Diagnostic> warnings;
  for (Diagnostic& d : validate(robot)) {
    if (d.severity == Severity::error) throw ModelError(d);
    if (strict) {
      d.severity = Severity::error;
      d.message += " (an error with --strict)";
      throw ModelError(d);
    }
    warnings.push_back(std::move(d));
  }
  return warnings;
}

}  // namespace dynlab
