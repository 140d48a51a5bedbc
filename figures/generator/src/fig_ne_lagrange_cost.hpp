// Operation counts of Newton-Euler and Lagrange over n (fig_ne_lagrange_cost.cpp).
#pragma once

#include "common.hpp"

namespace dynlab::figures::detail {

/// The operations of one τ(q, q̇, q̈) on generated chains of n = 2..12 links, both algorithms on a
/// log axis, each labelled with its exact polynomial degree and log-log slope; the title names
/// the crossover or that there is none (lib's ne_lagrange_op_counts).
FigurePtr fig_ne_lagrange_cost(Context&);

}  // namespace dynlab::figures::detail
