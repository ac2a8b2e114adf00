#include "interval/interval.h"

#include <numbers>

namespace cuik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// Products with the interval convention 0 * inf = 0.
double MulDown(double a, double b) { return (a == 0.0 || b == 0.0) ? 0.0 : RoundDown(a * b); }
double MulUp(double a, double b) { return (a == 0.0 || b == 0.0) ? 0.0 : RoundUp(a * b); }

double WidenDown(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = RoundDown(x);
  return x;
}
double WidenUp(double x, int ulps) {
  for (int i = 0; i < ulps; ++i) x = RoundUp(x);
  return x;
}

// a^n for a >= 0 by repeated multiplication rounded in one direction.
double PowNonNegative(double a, int n, bool up) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r = up ? MulUp(r, a) : MulDown(r, a);
  return r;
}

// Bounds of a libm result, widened for its error; clamped to the function's known range.
Interval LibmEnclosure(double lo_value, double hi_value, double range_lo, double range_hi) {
  return {std::max(range_lo, WidenDown(lo_value, kTranscendentalUlps)),
          std::min(range_hi, WidenUp(hi_value, kTranscendentalUlps))};
}

// True when some point a + 2*pi*k (k integer) may lie in [lo, hi]; errs towards true.
bool MayContainPeriodicPoint(double lo, double hi, double a) {
  const double tol = 1e-12 * std::max(1.0, std::max(std::fabs(lo), std::fabs(hi)));
  const double k = std::ceil((lo - a - tol) / (2 * kPi));
  return a + 2 * kPi * k <= hi + tol;
}

// Relative widening for results that went through an inexact exponent or a multiple of pi.
Interval WidenRelative(const Interval& x, double rel) {
  if (x.IsEmpty()) return x;
  return {RoundDown(x.lo - rel * std::max(1.0, std::fabs(x.lo))),
          RoundUp(x.hi + rel * std::max(1.0, std::fabs(x.hi)))};
}

}  // namespace

Interval operator+(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return {RoundDown(a.lo + b.lo), RoundUp(a.hi + b.hi)};
}

Interval operator-(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  return {RoundDown(a.lo - b.hi), RoundUp(a.hi - b.lo)};
}

Interval operator-(const Interval& a) {
  if (a.IsEmpty()) return a;
  return {-a.hi, -a.lo};
}

Interval operator*(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  if (a.lo == a.hi && b.lo == b.hi) return {MulDown(a.lo, b.lo), MulUp(a.lo, b.lo)};
  const double lo = std::min({MulDown(a.lo, b.lo), MulDown(a.lo, b.hi), MulDown(a.hi, b.lo),
                              MulDown(a.hi, b.hi)});
  const double hi = std::max({MulUp(a.lo, b.lo), MulUp(a.lo, b.hi), MulUp(a.hi, b.lo),
                              MulUp(a.hi, b.hi)});
  return {lo, hi};
}

Interval operator/(const Interval& a, const Interval& b) {
  if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
  if (b.lo <= 0.0 && b.hi >= 0.0) return Interval::Entire();
  auto div_down = [](double x, double y) {
    if (x == 0.0) return 0.0;
    if (std::isinf(y)) return std::isinf(x) ? -kInf : 0.0;
    return RoundDown(x / y);
  };
  auto div_up = [](double x, double y) {
    if (x == 0.0) return 0.0;
    if (std::isinf(y)) return std::isinf(x) ? kInf : 0.0;
    return RoundUp(x / y);
  };
  const double lo = std::min({div_down(a.lo, b.lo), div_down(a.lo, b.hi), div_down(a.hi, b.lo),
                              div_down(a.hi, b.hi)});
  const double hi = std::max({div_up(a.lo, b.lo), div_up(a.lo, b.hi), div_up(a.hi, b.lo),
                              div_up(a.hi, b.hi)});
  return {lo, hi};
}

Interval Sqr(const Interval& x) { return Pow(x, 2); }

Interval Pow(const Interval& x, int n) {
  if (x.IsEmpty()) return x;
  if (n == 0) return {1.0, 1.0};
  if (n == 1) return x;
  if (n % 2 == 1) {
    // Odd powers are monotone increasing.
    const double lo = x.lo >= 0 ? PowNonNegative(x.lo, n, false) : -PowNonNegative(-x.lo, n, true);
    const double hi = x.hi >= 0 ? PowNonNegative(x.hi, n, true) : -PowNonNegative(-x.hi, n, false);
    return {lo, hi};
  }
  const double mig = x.Mignitude();
  const double mag = x.Magnitude();
  return {PowNonNegative(mig, n, false), PowNonNegative(mag, n, true)};
}

Interval Sqrt(const Interval& x) {
  const Interval y = Intersect(x, {0.0, kInf});
  if (y.IsEmpty()) return Interval::Empty();
  return {std::max(0.0, RoundDown(std::sqrt(y.lo))), RoundUp(std::sqrt(y.hi))};
}

Interval Root(const Interval& x, int n) {
  if (n == 1) return x;
  if (n == 2) return Sqrt(x);
  auto root_of_non_negative = [n](double a) { return std::pow(a, 1.0 / n); };
  if (n % 2 == 0) {
    const Interval y = Intersect(x, {0.0, kInf});
    if (y.IsEmpty()) return y;
    Interval r{root_of_non_negative(y.lo), root_of_non_negative(y.hi)};
    r = WidenRelative(r, 1e-13);
    r.lo = std::max(r.lo, 0.0);
    return r;
  }
  if (x.IsEmpty()) return x;
  auto odd_root = [&](double a) { return a >= 0 ? root_of_non_negative(a) : -root_of_non_negative(-a); };
  return WidenRelative({odd_root(x.lo), odd_root(x.hi)}, 1e-13);
}

Interval Sin(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= 2 * kPi) return {-1.0, 1.0};
  const double a = std::sin(x.lo);
  const double b = std::sin(x.hi);
  Interval r = LibmEnclosure(std::min(a, b), std::max(a, b), -1.0, 1.0);
  if (MayContainPeriodicPoint(x.lo, x.hi, kPi / 2)) r.hi = 1.0;
  if (MayContainPeriodicPoint(x.lo, x.hi, -kPi / 2)) r.lo = -1.0;
  return r;
}

Interval Cos(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= 2 * kPi) return {-1.0, 1.0};
  const double a = std::cos(x.lo);
  const double b = std::cos(x.hi);
  Interval r = LibmEnclosure(std::min(a, b), std::max(a, b), -1.0, 1.0);
  if (MayContainPeriodicPoint(x.lo, x.hi, 0.0)) r.hi = 1.0;
  if (MayContainPeriodicPoint(x.lo, x.hi, kPi)) r.lo = -1.0;
  return r;
}

Interval Tan(const Interval& x) {
  if (x.IsEmpty()) return x;
  if (!x.IsBounded() || x.Width() >= kPi) return Interval::Entire();
  // A pole at pi/2 + k*pi inside x makes the image unbounded.
  if (MayContainPeriodicPoint(x.lo, x.hi, kPi / 2) || MayContainPeriodicPoint(x.lo, x.hi, -kPi / 2))
    return Interval::Entire();
  return LibmEnclosure(std::tan(x.lo), std::tan(x.hi), -kInf, kInf);
}

Interval Exp(const Interval& x) {
  if (x.IsEmpty()) return x;
  return LibmEnclosure(std::exp(x.lo), std::exp(x.hi), 0.0, kInf);
}

Interval Pwp(const Interval& x) {
  if (x.IsEmpty()) return x;
  return Sqr(Intersect(x, {-kInf, 0.0})) + Interval(0.0);  // the positive part maps to 0
}

Interval Abs(const Interval& x) {
  if (x.IsEmpty()) return x;
  return {x.Mignitude(), x.Magnitude()};
}

Interval InversePowInto(const Interval& y, int n, const Interval& x) {
  if (y.IsEmpty() || x.IsEmpty()) return Interval::Empty();
  if (n == 0) return y.Contains(1.0) ? x : Interval::Empty();
  if (n % 2 == 1) return Intersect(x, Root(y, n));
  const Interval r = Root(y, n);  // non-negative part
  if (r.IsEmpty()) return r;
  return Hull(Intersect(x, r), Intersect(x, -r));
}

Interval InverseSinInto(const Interval& y, const Interval& x) {
  const Interval yy = Intersect(y, {-1.0, 1.0});
  if (yy.IsEmpty() || x.IsEmpty()) return Interval::Empty();
  if (!x.IsBounded() || x.Width() >= kPi) return x;
  // Find the monotone branch [k*pi - pi/2, k*pi + pi/2] holding x, if any.
  const double k = std::floor((x.Mid() + kPi / 2) / kPi);
  const Interval branch = WidenRelative({k * kPi - kPi / 2, k * kPi + kPi / 2}, 1e-15);
  if (!(branch.lo + 1e-9 <= x.lo && x.hi <= branch.hi - 1e-9)) return x;
  Interval t;
  if (static_cast<long long>(k) % 2 == 0) {
    t = LibmEnclosure(std::asin(yy.lo), std::asin(yy.hi), -kInf, kInf);
  } else {
    t = LibmEnclosure(std::asin(-yy.hi), std::asin(-yy.lo), -kInf, kInf);
  }
  const Interval shifted = WidenRelative(t + Interval(k * kPi), 1e-15 * (1.0 + std::fabs(k)));
  return Intersect(x, shifted);
}

Interval InverseCosInto(const Interval& y, const Interval& x) {
  const Interval yy = Intersect(y, {-1.0, 1.0});
  if (yy.IsEmpty() || x.IsEmpty()) return Interval::Empty();
  if (!x.IsBounded() || x.Width() >= kPi) return x;
  // Monotone branches of cos are [k*pi, (k+1)*pi].
  const double k = std::floor(x.Mid() / kPi);
  const Interval branch = WidenRelative({k * kPi, (k + 1) * kPi}, 1e-15);
  if (!(branch.lo + 1e-9 <= x.lo && x.hi <= branch.hi - 1e-9)) return x;
  Interval t;
  if (static_cast<long long>(k) % 2 == 0) {
    t = LibmEnclosure(std::acos(yy.hi), std::acos(yy.lo), -kInf, kInf);
  } else {
    t = LibmEnclosure(std::acos(-yy.lo), std::acos(-yy.hi), -kInf, kInf);
  }
  const Interval shifted = WidenRelative(t + Interval(k * kPi), 1e-15 * (1.0 + std::fabs(k)));
  return Intersect(x, shifted);
}

Interval InverseExpInto(const Interval& y, const Interval& x) {
  const Interval yy = Intersect(y, {0.0, kInf});
  if (yy.IsEmpty() || x.IsEmpty()) return Interval::Empty();
  const double lo = yy.lo <= 0.0 ? -kInf : WidenDown(std::log(yy.lo), kTranscendentalUlps);
  const double hi = std::isinf(yy.hi) ? kInf : WidenUp(std::log(yy.hi), kTranscendentalUlps);
  return Intersect(x, {lo, hi});
}

std::ostream& operator<<(std::ostream& os, const Interval& x) {
  return os << '[' << x.lo << ',' << x.hi << ']';
}

}  // namespace cuik
