// The Lagrange chapter's section on cost: Newton-Euler against Lagrange (cost.cpp).
#pragma once

#include "../writer.hpp"

namespace dynlab::workbook {

/// Operation counts of both algorithms over n (lib's ne_lagrange_op_counts), what they show and
/// the figure ne-lagrange-cost.
void cost_section(Writer& w, Document& d, const Numbers& n);

}  // namespace dynlab::workbook
