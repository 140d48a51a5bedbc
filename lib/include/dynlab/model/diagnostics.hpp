// Errors and warnings about models: each names where (file:line:column), which link, and the law
// or rule broken.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "dynlab/model/robot.hpp"

namespace dynlab {

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  SourceLocation where;
  std::string link;     ///< link name, empty for robot-level findings
  std::string message;  ///< what is wrong and which law it breaks
  /// "file:line:col: error: link 'x': message"
  std::string str() const;
};

/// A model that cannot be used: malformed file, unknown element, non-physical parameters.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what) : std::runtime_error(what) {}
  explicit ModelError(const Diagnostic& d) : std::runtime_error(d.str()) {}
};

/// The largest magnitude any model parameter may have, in SI units (m, rad, kg, kg m^2, N m, ...).
/// No manipulator comes near it; larger numbers (a = 1e300) only overflow the dynamics.
inline constexpr double max_parameter_magnitude = 1e6;

/// Checks the physical laws a model must obey. Errors: negative mass, a non-symmetric or
/// non-positive-semi-definite inertia tensor, qlim lower > upper, non-finite numbers, a parameter beyond
/// max_parameter_magnitude, an empty chain or more than max_joints links. Warnings (usable but physically unrealisable data):
/// a tensor breaking the triangle inequality, zero mass with non-zero inertia.
std::vector<Diagnostic> validate(const Robot& robot);

/// Throws ModelError on the first error; returns the warnings (or throws on them when strict).
std::vector<Diagnostic> check_or_throw(const Robot& robot, bool strict);

}  // namespace dynlab
