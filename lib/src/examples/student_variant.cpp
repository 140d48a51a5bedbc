// A student's own worked examples, drawn by the keyed PRF within the stated ranges (see the header).
#include "dynlab/examples/student_variant.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "dynlab/examples/keyed_prf.hpp"
#include "variant_fields.hpp"

namespace dynlab::examples {

namespace {

constexpr int max_attempts = 32;

/// One value of p for (secret, id, attempt): min + k step with k uniform in [0, count), as the
/// nearest double to its decimal (what a student types).
double draw(std::string_view secret, const std::string& id, int attempt, const VariantParameter& p) {
  const std::string message = fmt::format("dynlab-student-variant/1\n{}\n{}.{}\n{}", id, p.example, p.name, attempt);
  const std::uint64_t k = prf_u64(secret, message) % static_cast<std::uint64_t>(p.count());  // bias < count / 2⁶⁴
  const double value = std::strtod(fmt::format("{:.9g}", p.min + static_cast<double>(k) * p.step).c_str(), nullptr);
  return p.unit == "deg" ? value * M_PI / 180 : value;
}

/// What follows from the drawn numbers, and where they come from.
void finish(Examples& e, const std::string& id, const VariantRanges& ranges) {
  e.student = id;
  e.box.about = -e.box.size / 2;  // still a corner
  e.rotating_body.body.R = rpy_to_matrix(e.rotating_body.rpy);
  const std::string note = "drawn for student " + id + " within " + ranges.file;
  for (Provenance* p : {&e.rotating_body.provenance, &e.box.provenance, &e.statics_arm.arm, &e.statics_arm.load,
                        &e.newton_euler_arm.provenance, &e.toolbox_session.provenance, &e.lagrange_arm.provenance})
    *p = {Source::student, note};
  e.toolbox_session.provenance.note = "the lecture's toolbox session on mdl_puma560, with a payload " + note;
}

}  // namespace

Examples student_examples(std::string_view secret, const std::string& id, const VariantRanges& ranges) {
  check_student_id(id);
  std::vector<std::string> problems;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    Examples e = lecture_examples();
    for (const VariantParameter& p : ranges.parameters)
      detail::find_variant_field(p.example, p.name)->set(e, draw(secret, id, attempt, p));
    finish(e, id, ranges);
    problems = variant_problems(e, ranges);
    if (problems.empty()) return e;
  }
  throw std::runtime_error(fmt::format("{}: no valid variant for student {} in {} draws; the last: {}", ranges.file, id,
                                       max_attempts, problems.front()));
}

unsigned student_seed(std::string_view secret, const std::string& id) {
  check_student_id(id);
  return static_cast<unsigned>(prf_u64(secret, "dynlab-student-seed/1\n" + id) >> 32);
}

}  // namespace dynlab::examples
