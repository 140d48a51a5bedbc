// Transforms composed and applied inline, for lib's own loops (jacob0, jacobe, fkine, the
// Coriolis matrix). Transform's operators do the same, out of line in types.cpp, so that the
// header every student file includes stays cheap to compile (issue 20); called once per link
// in a loop of a few hundred nanoseconds, the call cost jacob0 0.111 -> 0.182 x KDL.
//
// Example: T = compose(T, X);  (T = T X, the pose of frame {i} in the base frame)
#pragma once

#include "dynlab/types.hpp"

namespace dynlab {

/// a b: x_a = a (b x_b).
[[gnu::always_inline]] inline Transform compose(const Transform& a, const Transform& b) {
  return {a.R * b.R, a.R * b.p + a.p};
}

/// T x: the point x of T's child frame, in its parent frame.
[[gnu::always_inline]] inline Vec3 apply(const Transform& T, const Vec3& x) { return T.R * x + T.p; }

}  // namespace dynlab
