#include "prune/lp_safe_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cuik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The multiplier actually used for a row: 0 where y_i times the row range has no finite lower
// bound (or is undefined), so that such rows drop out of both sums.
double EffectiveDual(const SparseLpRow& row, double y) {
  if (y == 0.0 || !std::isfinite(y)) return 0.0;
  if (std::isnan(row.bounds.lo) || std::isnan(row.bounds.hi)) return 0.0;
  const double side = y > 0.0 ? row.bounds.lo : row.bounds.hi;
  return std::isfinite(side) ? y : 0.0;
}

// Directed products and sums that stay exact when the floating-point result is exact (checked
// with FMA / TwoSum error terms), so that reduced costs which cancel exactly are exactly 0 and an
// unbounded column with a zero reduced cost does not spoil the bound. Near underflow, where the
// error terms are not exact, they widen unconditionally.
constexpr double kTiny = 1e-290;
constexpr double kHuge = 1e300;

double MulDownTight(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;  // interval convention 0 * inf = 0
  const double p = a * b;
  if (!std::isfinite(p) || std::fabs(p) < kTiny) return RoundDown(p);
  return std::fma(a, b, -p) < 0.0 ? RoundDown(p) : p;
}
double MulUpTight(double a, double b) {
  if (a == 0.0 || b == 0.0) return 0.0;
  const double p = a * b;
  if (!std::isfinite(p) || std::fabs(p) < kTiny) return RoundUp(p);
  return std::fma(a, b, -p) > 0.0 ? RoundUp(p) : p;
}
// The rounding error of s = fl(a + b), exact when nothing overflows.
double SumError(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}
double AddDownTight(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return s;
  if (std::fabs(a) > kHuge || std::fabs(b) > kHuge) return RoundDown(s);
  return SumError(a, b, s) < 0.0 ? RoundDown(s) : s;
}
double AddUpTight(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return s;
  if (std::fabs(a) > kHuge || std::fabs(b) > kHuge) return RoundUp(s);
  return SumError(a, b, s) > 0.0 ? RoundUp(s) : s;
}
// Lower end of the product of the intervals [d.lo, d.hi] and b.
double ProductLow(const Interval& d, const Interval& b) {
  return std::min({MulDownTight(d.lo, b.lo), MulDownTight(d.lo, b.hi), MulDownTight(d.hi, b.lo),
                   MulDownTight(d.hi, b.hi)});
}

// Lower-rounded accumulation; fails once a term is -inf or undefined.
bool AddDown(double& acc, double term) {
  if (std::isnan(term) || term == -kInf) return false;
  acc = AddDownTight(acc, term);
  return !std::isnan(acc);
}

}  // namespace

double SafeLowerBound(std::span<const SparseLpRow> rows, std::span<const Interval> col_bounds,
                      std::span<const double> objective, std::span<const double> duals,
                      std::vector<Interval>& reduced) {
  const size_t num_cols = col_bounds.size();
  for (const Interval& b : col_bounds) {
    if (std::isnan(b.lo) || std::isnan(b.hi)) return -kInf;
    if (b.lo > b.hi) return kInf;  // empty box: nothing is feasible
  }
  reduced.resize(num_cols);
  for (size_t j = 0; j < num_cols; ++j)
    reduced[j] = Interval(j < objective.size() ? objective[j] : 0.0);

  double bound = 0.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const SparseLpRow& row = rows[i];
    if (row.bounds.lo > row.bounds.hi) return kInf;  // an empty row range: infeasible LP
    const double y = EffectiveDual(row, i < duals.size() ? duals[i] : 0.0);
    if (y == 0.0) continue;
    if (!AddDown(bound, ProductLow(Interval(y), row.bounds))) return -kInf;
    for (size_t k = 0; k < row.cols.size(); ++k) {
      Interval& d = reduced[row.cols[k]];  // d -= a * y
      d.lo = AddDownTight(d.lo, -MulUpTight(row.coefs[k], y));
      d.hi = AddUpTight(d.hi, -MulDownTight(row.coefs[k], y));
    }
  }
  for (size_t j = 0; j < num_cols; ++j) {
    const Interval& d = reduced[j];
    if (d.lo == 0.0 && d.hi == 0.0) continue;
    if (std::isnan(d.lo) || std::isnan(d.hi)) return -kInf;
    if (!AddDown(bound, ProductLow(d, col_bounds[j]))) return -kInf;
  }
  return bound;
}

bool ProvesInfeasible(std::span<const SparseLpRow> rows, std::span<const Interval> col_bounds,
                      std::span<const double> duals, std::vector<Interval>& reduced) {
  return SafeLowerBound(rows, col_bounds, {}, duals, reduced) > 0.0;
}

}  // namespace cuik
