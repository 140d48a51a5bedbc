// Output as the toolbox prints it (aligned columns, dynlab's one number policy: 4 decimals, "0"
// for exact zeros, never "-0.0000"), and as JSON (a matrix is an array of rows; a vector is one
// row). Both are thin names over the support layer's number_format and eigen_json. Each refuses
// a matrix holding NaN or infinity (require_finite_result: exit 2, naming the input that overflowed).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "dynlab/types.hpp"

namespace dynlab::cli {

/// One number as MATLAB's "format short" shows it: dynlab's format_number with `decimals`.
std::string toolbox_number(double value, int decimals = 4);
/// A matrix as the toolbox prints it: right-aligned columns, two spaces of indent.
std::string toolbox_matrix(const MatX& m, int decimals = 4);
/// "name =\n\n<matrix>\n" as MATLAB echoes an assignment.
std::string toolbox_assignment(const std::string& name, const MatX& m, int decimals = 4);

/// [[row 1], [row 2], ...] (dynlab's to_json_rows); a column vector gives one row per element.
nlohmann::json json_rows(const MatX& m);
/// [[x1, x2, ...]]: a vector as a 1 × n matrix.
nlohmann::json json_row(const VecX& v);
/// [x1, x2, ...]: a flat array (dynlab's to_json_vector).
nlohmann::json json_vector(const VecX& v);

}  // namespace dynlab::cli
