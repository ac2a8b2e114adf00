// Outward-rounded interval arithmetic: every operation returns an interval that contains the exact
// real result for all points of its operands.
//
// Why nextafter and not fesetround: the solver runs on many threads and calls GLPK and libm, which
// assume round-to-nearest. Each elementary operation is computed in round-to-nearest (error at most
// half an ulp) and then widened by one ulp on each side, which is rigorous for + - * / sqrt. For
// libm's transcendental functions (sin, cos, exp, ..., documented by glibc to be within 1-2 ulp on
// x86-64) the result is widened by kTranscendentalUlps ulps.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <ostream>

namespace cuik {

/// Ulps added on each side of a libm result to bound its error.
inline constexpr int kTranscendentalUlps = 4;

/// Next double towards +inf (identity on +inf and NaN). Bit arithmetic on the IEEE-754 encoding:
/// this sits on the hot path of every interval operation, and libm's nextafter is a call.
inline double RoundUp(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +inf, NaN
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  uint64_t bits = std::bit_cast<uint64_t>(x);
  bits += (x > 0) ? 1 : -1;  // away from zero for positives, towards zero for negatives
  return std::bit_cast<double>(bits);
}
/// Next double towards -inf (identity on -inf and NaN).
inline double RoundDown(double x) { return -RoundUp(-x); }

/// A closed interval [lo, hi] of reals; empty when lo > hi (or either bound is NaN).
struct Interval {
  double lo = 0.0;  ///< lower bound (may be -inf)
  double hi = 0.0;  ///< upper bound (may be +inf)

  constexpr Interval() = default;
  /// The degenerate interval [x, x].
  constexpr Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor)
  constexpr Interval(double l, double h) : lo(l), hi(h) {}

  /// The canonical empty interval.
  static constexpr Interval Empty() {
    return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  }
  /// The whole real line.
  static constexpr Interval Entire() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }

  /// True when the interval contains no real.
  bool IsEmpty() const { return !(lo <= hi); }
  /// hi - lo rounded up (inf for unbounded intervals, 0 for empty ones).
  double Width() const { return IsEmpty() ? 0.0 : RoundUp(hi - lo); }
  /// Midpoint (finite whenever the interval is non-empty; 0 for the entire line).
  double Mid() const;
  /// Half the width, rounded up.
  double Radius() const { return IsEmpty() ? 0.0 : RoundUp(0.5 * Width()); }
  /// Largest absolute value in the interval.
  double Magnitude() const { return std::max(std::fabs(lo), std::fabs(hi)); }
  /// Smallest absolute value in the interval.
  double Mignitude() const { return (lo <= 0.0 && hi >= 0.0) ? 0.0 : std::min(std::fabs(lo), std::fabs(hi)); }
  /// True when x lies in the interval.
  bool Contains(double x) const { return lo <= x && x <= hi; }
  /// True when other lies inside this interval.
  bool Contains(const Interval& other) const { return other.IsEmpty() || (lo <= other.lo && other.hi <= hi); }
  /// True when other lies strictly inside this interval.
  bool ContainsInInterior(const Interval& other) const { return lo < other.lo && other.hi < hi; }
  /// True when both bounds are finite.
  bool IsBounded() const { return std::isfinite(lo) && std::isfinite(hi); }
};

inline double Interval::Mid() const {
  if (lo == -std::numeric_limits<double>::infinity() && hi == std::numeric_limits<double>::infinity()) return 0.0;
  if (lo == -std::numeric_limits<double>::infinity()) return -std::numeric_limits<double>::max();
  if (hi == std::numeric_limits<double>::infinity()) return std::numeric_limits<double>::max();
  double m = 0.5 * lo + 0.5 * hi;  // avoids overflow of lo + hi
  return std::clamp(m, lo, hi);
}

inline bool operator==(const Interval& a, const Interval& b) { return a.lo == b.lo && a.hi == b.hi; }

/// Intersection (possibly empty).
inline Interval Intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}
/// Smallest interval containing both.
inline Interval Hull(const Interval& a, const Interval& b) {
  if (a.IsEmpty()) return b;
  if (b.IsEmpty()) return a;
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a, const Interval& b);
Interval operator-(const Interval& a);
Interval operator*(const Interval& a, const Interval& b);
/// Division; the entire line when b contains 0 (the hull of the two-piece result).
Interval operator/(const Interval& a, const Interval& b);

inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) { return a = a * b; }

/// x^2, tighter than x*x when x spans 0.
Interval Sqr(const Interval& x);
/// x^n for an integer n >= 0.
Interval Pow(const Interval& x, int n);
/// Square root of the non-negative part of x (empty if x < 0).
Interval Sqrt(const Interval& x);
/// The real n-th root image of x^(1/n): for even n of the non-negative part, for odd n of all of x.
Interval Root(const Interval& x, int n);
Interval Sin(const Interval& x);
Interval Cos(const Interval& x);
/// tan; the entire line when x meets a pole.
Interval Tan(const Interval& x);
Interval Exp(const Interval& x);
/// pwp(x) = x^2 for x < 0, else 0 (a C^1 penalty used by the original's criteria).
Interval Pwp(const Interval& x);
/// |x|.
Interval Abs(const Interval& x);

/// Projection of y = x^n onto x: the smallest interval inside x containing every point of x whose
/// n-th power lies in y.
Interval InversePowInto(const Interval& y, int n, const Interval& x);
/// Projection of y = sin(x) (or cos) onto x, as a hull inside x; x unchanged when not helpful.
Interval InverseSinInto(const Interval& y, const Interval& x);
Interval InverseCosInto(const Interval& y, const Interval& x);
/// Projection of y = exp(x) onto x.
Interval InverseExpInto(const Interval& y, const Interval& x);

std::ostream& operator<<(std::ostream& os, const Interval& x);

}  // namespace cuik
