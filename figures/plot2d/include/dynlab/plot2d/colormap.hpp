// Colour maps for heat maps. The diverging map is centred at zero: 0 maps to the neutral colour,
// negative values to blue and positive ones to red, with lightness falling symmetrically (the
// interpolation is in CIELAB), so equal magnitudes look equally strong and the pair stays
// distinguishable with colour-vision deficiencies.
//
// Example:
//   DivergingColormap map;                 // blue – near-white – red
//   Color c = map.at(-0.2, 1.0);           // value −0.2 on a scale of ±1: a light blue
#pragma once

#include "dynlab/plot2d/style.hpp"

namespace dynlab::plot2d {

/// A three-point diverging colour map: `negative` at −1, `neutral` at 0, `positive` at +1.
class DivergingColormap {
 public:
  /// The default: dark blue (#2166AC), near-white (#F7F7F7), dark red (#B2182B).
  DivergingColormap();
  /// A custom map. Example: `DivergingColormap(okabe_ito::blue, white, okabe_ito::vermillion)`.
  DivergingColormap(const Color& negative, const Color& neutral, const Color& positive);

  /// The colour of `t` in [−1, 1] (clamped; NaN gives mid-grey): `map(0.0)` is `neutral()`.
  Color operator()(double t) const;
  /// The colour of `value` on a symmetric scale ±`limit` (limit ≤ 0 treats every value as 0):
  /// `map.at(tau, 50.0)`.
  Color at(double value, double limit) const;
  /// The colour at zero: `map.neutral()`.
  const Color& neutral() const { return neutral_; }

 private:
  Color negative_{};
  Color neutral_{};
  Color positive_{};
};

/// A sequential map for one-signed data: `low` at 0, `high` at 1, interpolated in CIELAB through
/// a middle colour, so lightness falls evenly from the smallest value to the largest.
class SequentialColormap {
 public:
  /// The default: pale yellow (#FFFFD9), teal (#41B6C4), dark blue (#081D58) — readable in grey.
  SequentialColormap();
  SequentialColormap(const Color& low, const Color& middle, const Color& high);
  /// The colour of `t` in [0, 1] (clamped; NaN gives mid-grey).
  Color operator()(double t) const;
  /// The colour of `value` on the scale [lo, hi] (lo == hi gives the middle colour).
  Color at(double value, double lo, double hi) const;

 private:
  Color low_{}, middle_{}, high_{};
};

}  // namespace dynlab::plot2d
