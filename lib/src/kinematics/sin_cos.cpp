// Cody-Waite reduction by pi/2, then the Taylor series of sin and cos on |r| <= pi/4.
#include "dynlab/kinematics/sin_cos.hpp"

#include <cmath>

namespace dynlab {

namespace {

constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
// pi/2 = pio2_1 + pio2_2 + pio2_3, the first two with 33 significant bits, so that k * pio2_1 and
// k * pio2_2 are exact for |k| < 2^20 (Cody-Waite reduction).
constexpr double pio2_1 = 0x1.921fb544p+0, pio2_2 = 0x1.0b4611a6p-34,
                 pio2_3 = 0x1.3198a2e037073p-69;
constexpr double round_shift = 0x1.8p52;  // (x + 1.5 * 2^52) - 1.5 * 2^52 rounds x to an integer

}  // namespace

// __restrict__: the three arrays never overlap (the header's contract), so the loop below needs no
// run-time overlap check before it is vectorised.
void sin_cos(const double* __restrict__ x, double* __restrict__ s, double* __restrict__ c,
             int count) {
  bool in_range = true;
  for (int i = 0; i < count; ++i) in_range &= std::abs(x[i]) <= 1e5;
  if (!in_range) {  // NaN, infinity or a huge angle: libm
    for (int i = 0; i < count; ++i) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
    return;
  }
  for (int i = 0; i < count; ++i) {
    // x = k pi/2 + r with |r| <= pi/4; then the Taylor series of sin r and cos r to r^17 and r^18
    // (the first term left out is below 1e-19 on |r| <= pi/4).
    const double k = (x[i] * two_over_pi + round_shift) - round_shift;
    const int quadrant = static_cast<int>(k);
    const double r = ((x[i] - k * pio2_1) - k * pio2_2) - k * pio2_3;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    // sin r = r + r^3 ps(r^2), cos r = 1 - r^2/2 + r^4 pc(r^2), the polynomials in Estrin's
    // form (pairs, then pairs of pairs): a shorter dependency chain than Horner's.
    const double ps = ((-1.0 / 6 + r2 * (1.0 / 120)) + r4 * (-1.0 / 5040 + r2 * (1.0 / 362880))) +
                      r8 * ((-1.0 / 39916800 + r2 * (1.0 / 6227020800)) +
                            r4 * (-1.0 / 1307674368000 + r2 * (1.0 / 355687428096000)));
    const double pc =
        ((1.0 / 24 + r2 * (-1.0 / 720)) + r4 * (1.0 / 40320 + r2 * (-1.0 / 3628800))) +
        r8 * ((1.0 / 479001600 + r2 * (-1.0 / 87178291200)) +
              r4 * (1.0 / 20922789888000 + r2 * (-1.0 / 6402373705728000)));
    const double sin_r = r + r * r2 * ps;
    const double cos_r = 1.0 - (0.5 * r2 - r2 * r2 * pc);
    const bool swap = (quadrant & 1) != 0;  // sin(r + pi/2) = cos r, cos(r + pi/2) = -sin r
    const double sv = swap ? cos_r : sin_r, cv = swap ? sin_r : cos_r;
    s[i] = (quadrant & 2) != 0 ? -sv : sv;
    c[i] = ((quadrant + 1) & 2) != 0 ? -cv : cv;
  }
}

}  // namespace dynlab
