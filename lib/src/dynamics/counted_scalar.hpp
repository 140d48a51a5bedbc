// A counting scalar (issue "Newton-Euler against Lagrange, cost"): a double that tallies every
// multiplication, addition (subtraction included), division and trigonometric call made on it,
// so that lib's own algorithms, instantiated on it, report what they compute by running. A
// sign flip and a comparison are not counted (they are no arithmetic); an operation between two
// plain doubles (model constants) is not seen, since it is not made on a Counted. Private to
// lib/src/dynamics (op_count.cpp and the templates it instantiates).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "dynlab/dynamics/op_count.hpp"

namespace dynlab::op_count_detail {

/// The running tally of this thread; op_count.cpp resets it around one counted run.
inline thread_local OpCount tally;

struct Counted {
  double v = 0;
  Counted() = default;
  Counted(double value) : v(value) {}  // NOLINT: implicit, a model constant mixes in as in double

  Counted& operator+=(const Counted& b) { return *this = *this + b; }
  Counted& operator-=(const Counted& b) { return *this = *this - b; }
  Counted& operator*=(const Counted& b) { return *this = *this * b; }
  Counted& operator/=(const Counted& b) { return *this = *this / b; }

  friend Counted operator+(const Counted& a, const Counted& b) {
    ++tally.additions;
    return {a.v + b.v};
  }
  friend Counted operator-(const Counted& a, const Counted& b) {
    ++tally.additions;
    return {a.v - b.v};
  }
  friend Counted operator*(const Counted& a, const Counted& b) {
    ++tally.multiplications;
    return {a.v * b.v};
  }
  friend Counted operator/(const Counted& a, const Counted& b) {
    ++tally.divisions;
    return {a.v / b.v};
  }
  friend Counted operator-(const Counted& a) { return {-a.v}; }
  friend Counted operator+(const Counted& a) { return a; }
  friend bool operator<(const Counted& a, const Counted& b) { return a.v < b.v; }
  friend bool operator>(const Counted& a, const Counted& b) { return a.v > b.v; }
  friend bool operator<=(const Counted& a, const Counted& b) { return a.v <= b.v; }
  friend bool operator>=(const Counted& a, const Counted& b) { return a.v >= b.v; }
  friend bool operator==(const Counted& a, const Counted& b) { return a.v == b.v; }
  friend bool operator!=(const Counted& a, const Counted& b) { return a.v != b.v; }
};

inline Counted cos(const Counted& x) {
  ++tally.trig;
  return {std::cos(x.v)};
}
inline Counted sin(const Counted& x) {
  ++tally.trig;
  return {std::sin(x.v)};
}
inline Counted sqrt(const Counted& x) {
  ++tally.divisions;  // not called by the counted algorithms; counted with the divisions if it were
  return {std::sqrt(x.v)};
}
inline Counted abs(const Counted& x) { return {std::abs(x.v)}; }
inline bool isfinite(const Counted& x) { return std::isfinite(x.v); }
inline double value_of(const Counted& x) { return x.v; }

}  // namespace dynlab::op_count_detail

namespace Eigen {

template <>
struct NumTraits<dynlab::op_count_detail::Counted> : GenericNumTraits<double> {
  using Real = dynlab::op_count_detail::Counted;
  using NonInteger = dynlab::op_count_detail::Counted;
  using Nested = dynlab::op_count_detail::Counted;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1 };
  enum { ReadCost = 1, AddCost = 1, MulCost = 1 };
  static Real epsilon() { return GenericNumTraits<double>::epsilon(); }
  static Real dummy_precision() { return 1e-12; }
  static Real highest() { return GenericNumTraits<double>::highest(); }
  static Real lowest() { return GenericNumTraits<double>::lowest(); }
  static int digits10() { return GenericNumTraits<double>::digits10(); }
};

/// A Counted mixes with a double (a model constant) as a double does, giving a Counted.
template <class BinaryOp>
struct ScalarBinaryOpTraits<dynlab::op_count_detail::Counted, double, BinaryOp> {
  using ReturnType = dynlab::op_count_detail::Counted;
};
template <class BinaryOp>
struct ScalarBinaryOpTraits<double, dynlab::op_count_detail::Counted, BinaryOp> {
  using ReturnType = dynlab::op_count_detail::Counted;
};

}  // namespace Eigen
