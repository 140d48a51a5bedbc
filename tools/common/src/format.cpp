#include "dynlab/cli/format.hpp"

#include "dynlab/cli/input_policy.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::cli {

std::string toolbox_number(double value, int decimals) {
  require_finite_result(MatX::Constant(1, 1, value));
  return format_number(value, NumberStyle::toolbox(decimals));
}

std::string toolbox_matrix(const MatX& m, int decimals) {
  require_finite_result(m);
  return format_columns(m, NumberStyle::toolbox(decimals));
}

std::string toolbox_assignment(const std::string& name, const MatX& m, int decimals) {
  return name + " =\n\n" + toolbox_matrix(m, decimals) + "\n";
}

nlohmann::json json_rows(const MatX& m) {
  require_finite_result(m);
  return to_json_rows(m);
}

nlohmann::json json_row(const VecX& v) { return json_rows(v.transpose()); }

nlohmann::json json_vector(const VecX& v) {
  require_finite_result(v);
  return to_json_vector(v);
}

}  // namespace dynlab::cli
