// sin and cos of many angles at once, for the joint angles of one state (parent_from_body.hpp's
// joint_angles): one loop that the compiler vectorises, instead of one libm sincos per joint
// (glibc's is correctly rounded but costs about 17 ns here, a fifth of it spent saving and
// restoring the SSE rounding mode). Within 1 ulp of glibc's for |x| <= 100, 2 ulp to 1e5
// (sin_cos_test.cpp measures it); libm beyond 1e5, for NaN and for infinity.
#pragma once

namespace dynlab {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < count; x, s and c must not overlap.
void sin_cos(const double* x, double* s, double* c, int count);

}  // namespace dynlab
