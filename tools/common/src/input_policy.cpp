#include "dynlab/cli/input_policy.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "dynlab/cli/cli.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::cli {

namespace {

/// Inputs at least this large (in SI units) can be what overflowed; smaller ones are not named.
constexpr double suspect_magnitude = 1e6;

struct NotedInput {
  std::string what;
  double largest = 0;  ///< the largest absolute value it held
};

/// The inputs this process has read: one command per process, so one list.
std::vector<NotedInput>& noted() {
  static std::vector<NotedInput> inputs;
  return inputs;
}

std::string overflow_culprit() {
  const NotedInput* top = nullptr;
  for (const NotedInput& in : noted())
    if (!top || in.largest > top->largest) top = &in;
  if (!top || top->largest < suspect_magnitude)
    return "the robot's parameters and the inputs give an overflow";
  return fmt::format("{} holds {}, too large to compute with", top->what, format_number(top->largest, NumberStyle::shortest()));
}

void check_option(const CLI::Option& option) {
  if (option.count() == 0 || option.get_type_size() == 0) return;  // not given, or a flag
  for (const std::string& value : option.results())
    if (value.find_first_not_of(" \t") == std::string::npos)
      throw UsageError(fmt::format("{}: empty value (leave the option out to get its default)",
                                   option.get_name()));
}

}  // namespace

int checked_count(double value, const std::string& what) {
  if (!(value >= 2) || value != std::floor(value))
    throw UsageError(fmt::format("{}: {} points: give a whole number of at least 2", what, format_number(value, NumberStyle::shortest())));
  if (value > max_samples)
    throw UsageError(fmt::format("{}: {} points: at most {} are computed", what, format_number(value, NumberStyle::shortest()), max_samples));
  return static_cast<int>(value);
}

void note_input(const std::string& what, const MatX& values) {
  noted().push_back({what, values.size() == 0 ? 0.0 : values.cwiseAbs().maxCoeff()});
}

void require_finite_result(const MatX& result) {
  if (!result.allFinite())
    throw UsageError("the result is not a finite number (NaN or infinity): " + overflow_culprit());
}

void require_no_empty_field(const std::string& text, const std::string& what) {
  bool field_has_number = false;
  for (const char c : text) {
    if (c == ',' || c == ';') {
      if (!field_has_number)
        throw UsageError(fmt::format("{}: \"{}\" has an empty field (a stray comma)", what, text));
      field_has_number = false;
    } else if (c != ' ' && c != '\t' && c != '\r') {
      field_has_number = true;
    }
  }
  if (!field_has_number && text.find_first_of(",;") != std::string::npos)
    throw UsageError(fmt::format("{}: \"{}\" has an empty field (a trailing comma)", what, text));
}

void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) check_option(*option);
  for (const CLI::App* sub : app.get_subcommands()) refuse_empty_values(*sub);
}

}  // namespace dynlab::cli
