// The assignments the grader knows: their files, functions, outputs and tolerances, points, and
// the lecture equation each function implements (named in feedback).
#pragma once

#include <string>
#include <vector>

namespace dynlab::grader {

/// How the elements of an output are named to a student, in the lecture's 1-based names.
enum class Layout {
  per_link,    ///< one 3-vector per link, in that link's frame: "v̇ of link 2, z"
  per_joint,   ///< one value per joint: "τ₂"
  components,  ///< one 3-vector: "ᴬV̇_Q y"
  matrix,      ///< rows and columns: "M(1,2)"
  scalar,      ///< one number: "k"
};

/// One output of a function, compared with an explicit tolerance: |a - e| <= abs + rel |e|.
struct OutputSpec {
  std::string name;  ///< key in the harness's outputs ("tau", "omega", ...)
  double abs_tol = 1e-6;
  double rel_tol = 1e-6;
  std::string equation;  ///< the lecture equation, for feedback
  std::string symbol;    ///< the lecture's symbol ("v̇", "τ"), for feedback
  Layout layout = Layout::matrix;
  std::string unit;      ///< SI, as the harness reports it ("m/s²", "N·m"); empty where none is given
  bool angular = false;  ///< a rate of turning or a moment (drawn as a double-headed arrow)
};

/// The one tolerance test of the grader: |actual - expected| <= abs_tol + rel_tol |expected|
/// (false for NaN).
bool within_tolerance(const OutputSpec& spec, double expected, double actual);

struct FunctionSpec {
  std::string name;      ///< the harness adapter and the student's function
  double points = 10;    ///< shared by its cases in proportion to their weights
  std::vector<OutputSpec> outputs;
};

struct Assignment {
  std::string name;    ///< folder name under exercises/, solutions/, autograder/cases/
  std::string stem;    ///< file stem: exercises/<name>/<stem>.cpp
  std::string title;
  bool uses_dynamics_harness = false;  ///< the harness links lib's dynamics (for the adapter)
  std::vector<FunctionSpec> functions;
  std::vector<std::string> files() const { return {stem + ".cpp"}; }
  const FunctionSpec& function(const std::string& function_name) const;
};

const std::vector<Assignment>& assignments();
/// Throws std::invalid_argument listing the known names.
const Assignment& find_assignment(const std::string& name);

/// The spec of one output of one function of an assignment; null when there is none.
const OutputSpec* find_output(const Assignment& assignment, const std::string& function, const std::string& output);

/// The spec of a Newton-Euler trace quantity ("v_dot", "n"): the output of outward_pass or
/// inward_pass that rne's trace reports link by link; null for another name.
const OutputSpec* trace_output(const std::string& quantity);

}  // namespace dynlab::grader
