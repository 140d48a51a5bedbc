// The torques along the timed trajectory, stacked by term per joint (fig_torque_terms.cpp).
#pragma once

#include "common.hpp"

namespace dynlab::figures::detail {

/// τ(t) of jtraj(qz, qr) over the example's duration, one panel per moving joint: G, then + F,
/// + M q̈, + C q̇ = τ as stacked curves, the peak torque marked and named with its term.
FigurePtr fig_torque_terms(Context&);

}  // namespace dynlab::figures::detail
