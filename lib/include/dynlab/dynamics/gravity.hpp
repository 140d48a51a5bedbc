// The gravity term G(q) of Q = M q̈ + C q̇ + F + G + JᵀW (lecture: "Gravity term"):
// rne(q, 0, 0), as the toolbox's gravload(), computed by a gravity-only Newton-Euler pass
// (gravity.cpp: at rest ω = ω̇ = 0, so only (3), (5), (7), (8), (9) are left).
//
// Example (dynlab gravload --robot puma560 --q qn): -0.0000 31.6399 6.0351 0.0000 0.0283 0.
// Cost: one outward and one inward pass, O(n); the JointVec form makes no heap allocation.
#pragma once

#include <optional>

#include "dynlab/model/model.hpp"

namespace dynlab {

/// G(q) into a fixed-capacity vector (no heap allocation). gravity: world frame, default the
/// robot's. Throws std::invalid_argument on a wrong size or a non-finite value.
void gravload(const Model& model, const VecX& q, JointVec& G,
              const std::optional<Vec3>& gravity = std::nullopt);

/// Convenience form (allocates the result).
VecX gravload(const Model& model, const VecX& q, const std::optional<Vec3>& gravity = std::nullopt);

}  // namespace dynlab
