// Internal: which field of the worked examples each parameter of student-variants.xml sets.
#pragma once

#include <string>

#include "dynlab/examples/worked_examples.hpp"

namespace dynlab::examples::detail {

struct VariantField {
  const char* example;
  const char* name;
  const char* unit;  ///< as the file states it: m, kg, kg m^2 or deg
  void (*set)(Examples&, double value);  ///< value in SI units (rad for deg)
};

/// Every parameter a ranges file may name; nullptr for an unknown one.
const VariantField* find_variant_field(const std::string& example, const std::string& name);

/// The checks a ranges file must state.
inline constexpr const char* variant_checks[] = {"max_condition_statics_arm", "max_condition_newton_euler_arm",
                                                 "max_condition_lagrange_arm"};

}  // namespace dynlab::examples::detail
