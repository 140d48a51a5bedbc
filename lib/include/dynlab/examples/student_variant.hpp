// Every student their own robot: a per-student set of worked examples (worked_examples.hpp),
// drawn by a keyed PRF (keyed_prf.hpp: HMAC-SHA256 of the course secret and the student ID)
// within the physical ranges of a data file, lib/data/student-variants.xml. The draw changes the
// two-link arm's lengths, link mass, load and pose, the box's mass, sides and turn, the point on
// the rotating body and the body's turn, the Newton-Euler arm's pose, the toolbox session's
// payload and the Lagrange arm's masses, lengths, centres of mass and inertias; everything else
// stays the lecture's. A set is kept only when lib's validation passes
// and M is well-conditioned at the poses used (the file's <check> bounds); otherwise the next
// draw (attempt 1, 2, ...) is taken.
//
// Example:
//   const CourseSecret s = course_secret("");
//   select_examples(student_examples(s.key, "s1234567"));  // once, at startup in main
//   statics_arm().torques();  // this student's τ
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples {

/// One parameter's range: drawn from min, min + step, ..., up to max (in its unit; angles are
/// stated in deg and stored in rad).
struct VariantParameter {
  std::string example, name, unit;
  double min = 0, max = 0, step = 0;
  int count() const;  ///< how many values it can take
};

struct VariantRanges {
  std::string file;  ///< where the ranges were read from
  std::vector<VariantParameter> parameters;
  std::map<std::string, double> checks;  ///< max_condition_statics_arm, _newton_euler_arm, _lagrange_arm
};

/// Parses a ranges file. Throws XmlError / std::invalid_argument naming FILE:LINE:COLUMN for
/// malformed XML, an unknown example, parameter or check, a unit other than the parameter's,
/// a non-finite or non-positive step, min > max, more than 100000 values, or a missing check.
VariantRanges parse_variant_ranges(std::string_view text, const std::string& file);

/// lib/data/student-variants.xml as it was when lib was built.
const VariantRanges& shipped_variant_ranges();

/// Refuses (std::invalid_argument) an ID that is not 1 to 64 of A-Z a-z 0-9 . _ - starting with
/// a letter or digit: an ID names a folder and a file, and is printed in the workbook.
void check_student_id(const std::string& id);

/// The student's set: the lecture's, with the ranges' parameters drawn for (secret, id), and
/// every provenance Source::student. Throws std::runtime_error when 32 draws give no valid set
/// (ranges that cannot be satisfied).
Examples student_examples(std::string_view secret, const std::string& id,
                          const VariantRanges& ranges = shipped_variant_ranges());

/// What is physically wrong with a set, one sentence each; empty when it is valid: lib's
/// validate() on the statics arm, the Newton-Euler arm, the box (as one body), the Lagrange arm
/// (lib's planar_2r_robot) and the toolbox robot with its payload, and cond(M) at the statics
/// arm's theta, the Newton-Euler arm's q and the Lagrange arm's case poses.
std::vector<std::string> variant_problems(const Examples& examples, const VariantRanges& ranges);

/// The 2-norm condition number of M (without motor inertia) at the poses used.
double statics_arm_condition(const StaticsArm& arm);
double newton_euler_arm_condition(const NewtonEulerArm& arm);
/// The Lagrange arm's: the larger of cond(M) at θ = (0, 0) and at qn = (π/6, −π/6), its cases' poses.
double lagrange_arm_condition(const LagrangeArm& arm);

/// The seed of the student's random cases (the grader's case generator), from the same PRF.
unsigned student_seed(std::string_view secret, const std::string& id);

}  // namespace dynlab::examples
