// A rigorous lower bound on the optimum of a linear program from any approximate dual vector
// (Neumaier & Shcherbina, "Safe bounds in linear and mixed-integer programming", 2003). The LP
// solver's floating-point optimum is never trusted: only this bound reaches the box.
#pragma once

#include <span>
#include <vector>

#include "interval/interval.h"

namespace cuik {

/// One row `bounds.lo <= sum_k coefs[k] * z[cols[k]] <= bounds.hi` of a linear program. The
/// coefficients are taken as exact reals (they are the doubles the LP solver was given).
struct SparseLpRow {
  std::vector<int> cols;                 ///< column indices (0-based, distinct)
  std::vector<double> coefs;             ///< coefficient of each column, same length as cols
  Interval bounds = Interval::Entire();  ///< row range; an infinite side means "unbounded"
};

/// Lower bound of min c^T z s.t. rows, z in col_bounds, valid for every feasible z: from the
/// identity c^T z = y^T (A z) + (c - A^T y)^T z, it is inf(y^T row_bounds) +
/// inf((c - A^T y)^T col_bounds) in outward-rounded arithmetic. Any y gives a valid bound; a
/// component of y that would multiply an infinite row bound is replaced by 0 (which is another
/// valid choice of y), a reduced cost of the wrong sign on an infinite column bound gives -inf.
/// Returns +inf when the box or a row range is empty (the LP is then trivially infeasible).
/// `reduced` is caller-owned scratch (resized to the number of columns, no allocation once big
/// enough).
double SafeLowerBound(std::span<const SparseLpRow> rows, std::span<const Interval> col_bounds,
                      std::span<const double> objective, std::span<const double> duals,
                      std::vector<Interval>& reduced);

/// Farkas test: true when, for this y, no z in col_bounds satisfies all rows, i.e. the bound of
/// the zero objective (SafeLowerBound with c = 0) is > 0. Used to certify infeasibility with the
/// duals of the elastic LP.
bool ProvesInfeasible(std::span<const SparseLpRow> rows, std::span<const Interval> col_bounds,
                      std::span<const double> duals, std::vector<Interval>& reduced);

}  // namespace cuik
