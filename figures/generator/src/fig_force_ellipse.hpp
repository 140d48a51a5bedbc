// The force ellipse of the two-link arm at a bent pose (fig_force_ellipse.cpp).
#pragma once

#include "common.hpp"

namespace dynlab::figures::detail {

/// The arm, and at its tip the forces that ‖τ‖ ≤ 1 N·m balances, with both semi-axes named.
FigurePtr fig_force_ellipse(Context&);

}  // namespace dynlab::figures::detail
