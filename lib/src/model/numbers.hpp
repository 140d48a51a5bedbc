// Number parsing shared by the robot-file readers (internal to lib/src/model).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace dynlab::detail {

/// One number: every format strtod reads in the C locale (".2", "18.5e-3", "+1"), or a product or
/// quotient with pi ("pi/2", "-160*pi/180", "3*pi/4"). Rejects NaN, infinity and trailing text.
std::optional<double> parse_number(std::string_view text);

/// Whitespace-separated numbers (any amount of spaces, tabs or newlines between them).
std::optional<std::vector<double>> parse_numbers(std::string_view text);

}  // namespace dynlab::detail
