// The diverging colour map, interpolated in CIELAB so lightness changes evenly.
#include "dynlab/plot2d/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dynlab::plot2d {

namespace {

using Lab = std::array<double, 3>;

// D65 white point.
constexpr double xn = 0.95047, yn = 1.0, zn = 1.08883;

double to_linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double from_linear(double c) {
  double v = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
  return std::clamp(v, 0.0, 1.0);
}
double f(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}
double f_inv(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d ? t * t * t : 3 * d * d * (t - 4.0 / 29.0);
}

Lab to_lab(const Color& c) {
  double r = to_linear(c.r), g = to_linear(c.g), b = to_linear(c.b);
  double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  double fx = f(x / xn), fy = f(y / yn), fz = f(z / zn);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Color from_lab(const Lab& lab, double alpha) {
  double fy = (lab[0] + 16) / 116;
  double x = xn * f_inv(fy + lab[1] / 500), y = yn * f_inv(fy), z = zn * f_inv(fy - lab[2] / 200);
  double r = 3.2404542 * x - 1.5371385 * y - 0.4985314 * z;
  double g = -0.9692660 * x + 1.8760108 * y + 0.0415560 * z;
  double b = 0.0556434 * x - 0.2040259 * y + 1.0572252 * z;
  return {from_linear(r), from_linear(g), from_linear(b), alpha};
}

Color lab_mix(const Color& a, const Color& b, double t) {
  Lab la = to_lab(a), lb = to_lab(b);
  Lab m{la[0] + (lb[0] - la[0]) * t, la[1] + (lb[1] - la[1]) * t, la[2] + (lb[2] - la[2]) * t};
  return from_lab(m, a.a + (b.a - a.a) * t);
}

}  // namespace

DivergingColormap::DivergingColormap()
    : DivergingColormap(Color::hex(0x2166AC), Color::hex(0xF7F7F7), Color::hex(0xB2182B)) {}

DivergingColormap::DivergingColormap(const Color& negative, const Color& neutral,
                                     const Color& positive)
    : negative_(negative), neutral_(neutral), positive_(positive) {}

Color DivergingColormap::operator()(double t) const {
  if (std::isnan(t)) return Color::hex(0x999999);
  t = std::clamp(t, -1.0, 1.0);
  if (t == 0) return neutral_;
  return t < 0 ? lab_mix(neutral_, negative_, -t) : lab_mix(neutral_, positive_, t);
}

Color DivergingColormap::at(double value, double limit) const {
  if (std::isnan(value)) return (*this)(value);
  if (!(limit > 0)) return neutral_;
  return (*this)(value / limit);
}

SequentialColormap::SequentialColormap()
    : SequentialColormap(Color::hex(0xFFFFD9), Color::hex(0x41B6C4), Color::hex(0x081D58)) {}

SequentialColormap::SequentialColormap(const Color& low, const Color& middle, const Color& high)
    : low_(low), middle_(middle), high_(high) {}

Color SequentialColormap::operator()(double t) const {
  if (std::isnan(t)) return Color::hex(0x999999);
  t = std::clamp(t, 0.0, 1.0);
  return t < 0.5 ? lab_mix(low_, middle_, 2 * t) : lab_mix(middle_, high_, 2 * t - 1);
}

Color SequentialColormap::at(double value, double lo, double hi) const {
  if (std::isnan(value)) return (*this)(value);
  if (!(hi > lo)) return (*this)(0.5);
  return (*this)((value - lo) / (hi - lo));
}

}  // namespace dynlab::plot2d
