#include "prune/lp_rows.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "system/derivatives.h"

namespace cuik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool IsLinearTerm(const Monomial& m) {
  return m.factors.size() == 1 && m.factors[0].kind == FactorKind::kPower &&
         m.factors[0].exponent == 1;
}

// The quadratic monomial a term is (x^2 or x*y with unit exponents), if any.
bool AsQuadratic(const Monomial& m, QuadraticMonomial& q) {
  if (m.factors.size() == 1 && m.factors[0].kind == FactorKind::kPower &&
      m.factors[0].exponent == 2) {
    q = {m.factors[0].var, m.factors[0].var};
    return true;
  }
  if (m.factors.size() == 2 && m.factors[0].kind == FactorKind::kPower &&
      m.factors[1].kind == FactorKind::kPower && m.factors[0].exponent == 1 &&
      m.factors[1].exponent == 1 && m.factors[0].var != m.factors[1].var) {
    q = {std::min(m.factors[0].var, m.factors[1].var),
         std::max(m.factors[0].var, m.factors[1].var)};
    return true;
  }
  return false;
}

void InsertSorted(std::vector<int>& v, int x) {
  auto it = std::lower_bound(v.begin(), v.end(), x);
  if (it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

bool UsedByRelaxation(EquationRole role) {
  return role == EquationRole::kSystem || role == EquationRole::kCoord ||
         role == EquationRole::kDummy || role == EquationRole::kNonDynamic;
}

LpRelaxationRows::LpRelaxationRows(const System& system, LpRowOptions options)
    : system_(system), options_(options), num_vars_(static_cast<int>(system.variables.size())) {
  used_var_.assign(num_vars_, false);
  for (const Equation& eq : system_.equations)
    if (UsedByRelaxation(eq.role)) PlanEquation(eq);
  // Equation rows may name any of their variables and auxiliary columns.
  for (EquationPlan& plan : plans_) {
    plan.columns = plan.vars;
    for (const auto& [k, c] : plan.quadratic) plan.columns.push_back(num_vars_ + k);
    std::sort(plan.columns.begin(), plan.columns.end());
    plan.columns.erase(std::unique(plan.columns.begin(), plan.columns.end()), plan.columns.end());
    max_row_length_ = std::max(max_row_length_, static_cast<int>(plan.columns.size()));
  }
  max_row_length_ = std::max(max_row_length_, 3);
  aux_of_var_.assign(num_vars_, {});
  int num_rows = static_cast<int>(plans_.size());
  for (size_t k = 0; k < aux_.size(); ++k) {
    aux_of_var_[aux_[k].var_a].push_back(num_vars_ + static_cast<int>(k));
    if (!aux_[k].IsSquare()) aux_of_var_[aux_[k].var_b].push_back(num_vars_ + static_cast<int>(k));
    num_rows += aux_[k].IsSquare() ? 3 : 4;
  }
  rows_.resize(num_rows);
  for (SparseLpRow& row : rows_) {
    row.cols.reserve(max_row_length_);
    row.coefs.reserve(max_row_length_);
  }
  col_bounds_.assign(num_columns(), Interval::Entire());
  center_.assign(num_vars_, Interval(0.0));
  acc_.assign(num_columns(), Interval(0.0));
  aux_in_use_.assign(aux_.size(), false);
  two_cols_.reserve(3);
}

int LpRelaxationRows::AuxIndex(const QuadraticMonomial& q) {
  auto it = std::find(aux_.begin(), aux_.end(), q);
  if (it != aux_.end()) return static_cast<int>(it - aux_.begin());
  aux_.push_back(q);
  return static_cast<int>(aux_.size()) - 1;
}

void LpRelaxationRows::PlanEquation(const Equation& eq) {
  EquationPlan plan;
  plan.eq = &eq;
  bool squares = false, products = false;
  for (size_t t = 0; t < eq.terms.size(); ++t) {
    const Monomial& m = eq.terms[t];
    QuadraticMonomial q;
    if (IsLinearTerm(m)) {
      plan.linear.emplace_back(m.factors[0].var, m.coefficient);
    } else if (AsQuadratic(m, q)) {
      plan.quadratic.emplace_back(AuxIndex(q), m.coefficient);
      InsertSorted(plan.quad_vars, q.var_a);
      InsertSorted(plan.quad_vars, q.var_b);
      (q.IsSquare() ? squares : products) = true;
    } else {
      plan.other_terms.push_back(static_cast<int>(t));
      for (const Factor& f : m.factors) InsertSorted(plan.other_vars, f.var);
    }
  }
  plan.vars = VariablesOf(eq);
  for (int v : plan.vars) used_var_[v] = true;
  if (squares && products) {
    plan.taylor_below = std::min(options_.lr2tm_q, options_.lr2tm_s);
  } else if (squares) {
    plan.taylor_below = options_.lr2tm_q;
  } else if (products) {
    plan.taylor_below = options_.lr2tm_s;
  }
  plans_.push_back(std::move(plan));
}

bool LpRelaxationRows::UsesTaylorRow(const EquationPlan& plan, const Box& box) const {
  if (plan.quad_vars.empty()) return false;
  double side = 0.0;
  for (int v : plan.quad_vars) side = std::max(side, box[v].Width());
  return side < plan.taylor_below;
}

// Mean-value enclosure at the centre c of the sum g of some terms (all of them when whole):
// g(x) - sum_v m_v x_v lies in g(c) - sum_v m_v c_v + sum_v (G_v - m_v)(X_v - c_v), with G the
// interval gradient over the box and m_v = mid(G_v) the row coefficients.
void LpRelaxationRows::AddTaylor(const Equation& eq, bool whole, std::span<const int> terms,
                                 std::span<const int> vars, const Box& box) {
  if (whole) {
    remainder_ += EvaluateLhs(eq, center_);
  } else {
    for (int t : terms) remainder_ += Evaluate(eq.terms[t], center_);
  }
  for (int v : vars) {
    Interval g(0.0);
    if (whole) {
      g = Derivative(eq, v, box);
    } else {
      for (int t : terms) g += Derivative(eq.terms[t], v, box);
    }
    double m = g.Mid();
    if (!std::isfinite(m)) m = 0.0;
    acc_[v] += Interval(m);
    remainder_ += (g - Interval(m)) * (box[v] - center_[v]) - Interval(m) * center_[v];
  }
}

bool LpRelaxationRows::Build(const Box& box) {
  for (int v = 0; v < num_vars_; ++v) {
    col_bounds_[v] = box[v];
    center_[v] = Interval(box[v].Mid());
  }
  for (size_t k = 0; k < aux_.size(); ++k) {
    const QuadraticMonomial& q = aux_[k];
    col_bounds_[num_vars_ + k] = q.IsSquare() ? Sqr(box[q.var_a]) : box[q.var_a] * box[q.var_b];
  }
  std::fill(aux_in_use_.begin(), aux_in_use_.end(), false);
  size_t r = 0;
  for (const EquationPlan& plan : plans_)
    if (!BuildEquationRow(plan, box, rows_[r++])) return false;
  for (size_t k = 0; k < aux_.size(); ++k) {
    const bool square = aux_[k].IsSquare();
    const bool ok = square ? BuildSquareRows(static_cast<int>(k), box, &rows_[r])
                           : BuildProductRows(static_cast<int>(k), box, &rows_[r]);
    if (!ok) return false;
    r += square ? 3 : 4;
  }
  return true;
}

bool LpRelaxationRows::BuildEquationRow(const EquationPlan& plan, const Box& box,
                                        SparseLpRow& row) {
  remainder_ = Interval(0.0);
  if (UsesTaylorRow(plan, box)) {
    AddTaylor(*plan.eq, true, {}, plan.vars, box);
  } else {
    for (const auto& [v, c] : plan.linear) acc_[v] += Interval(c);
    for (const auto& [k, c] : plan.quadratic) {
      acc_[num_vars_ + k] += Interval(c);
      aux_in_use_[k] = true;
    }
    if (!plan.other_terms.empty())
      AddTaylor(*plan.eq, false, plan.other_terms, plan.other_vars, box);
  }
  return Finish(plan.columns, AllowedRange(*plan.eq), row);
}

namespace {

// A free row constrains nothing. It is emptied rather than left with the previous box's
// coefficients: those would steer the simplex path, and so the duals and the safe bounds, by
// the history of the thread, and results would differ between thread and worker counts.
void MakeFree(SparseLpRow& row) {
  row.cols.clear();
  row.coefs.clear();
  row.bounds = Interval::Entire();
}

}  // namespace

// Rows of w = x^2 on X = [a, b]: w - s*x = (x - s/2)^2 - (s/2)^2, whose exact range over X is the
// row range. s = a + b gives the secant (upper side) and the midpoint tangent (lower side);
// s = 2a and s = 2b the end tangents.
bool LpRelaxationRows::BuildSquareRows(int k, const Box& box, SparseLpRow* rows) {
  const int v = aux_[k].var_a;
  const Interval& x = box[v];
  if (!aux_in_use_[k] || !x.IsBounded()) {
    for (int i = 0; i < 3; ++i) MakeFree(rows[i]);
    return true;
  }
  const int col = num_vars_ + k;
  return BuildSquareRow(col, v, x.lo + x.hi, box, true, rows[0]) &&
         BuildSquareRow(col, v, 2.0 * x.lo, box, false, rows[1]) &&
         BuildSquareRow(col, v, 2.0 * x.hi, box, false, rows[2]);
}

bool LpRelaxationRows::BuildSquareRow(int aux_col, int x, double s, const Box& box, bool upper,
                                      SparseLpRow& row) {
  remainder_ = Interval(0.0);
  acc_[aux_col] += Interval(1.0);
  acc_[x] += Interval(-s);
  const Interval half = Interval(s) * Interval(0.5);
  const Interval range = Sqr(box[x] - half) - Sqr(half);
  two_cols_.assign({x, aux_col});
  return Finish(two_cols_, upper ? range : Interval(range.lo, kInf), row);
}

// McCormick rows of w = x*y on X = [a, b], Y = [c, d]: w - p*x - q*y = (x - q)(y - p) - p*q,
// whose range over X x Y is the row range; (p, q) = (c, a) and (d, b) give the lower planes,
// (d, a) and (c, b) the upper ones.
bool LpRelaxationRows::BuildProductRows(int k, const Box& box, SparseLpRow* rows) {
  const int xv = aux_[k].var_a, yv = aux_[k].var_b;
  const Interval& x = box[xv];
  const Interval& y = box[yv];
  if (!aux_in_use_[k] || !x.IsBounded() || !y.IsBounded()) {
    for (int i = 0; i < 4; ++i) MakeFree(rows[i]);
    return true;
  }
  const int col = num_vars_ + k;
  return BuildPlaneRow(col, xv, y.lo, yv, x.lo, box, true, rows[0]) &&
         BuildPlaneRow(col, xv, y.hi, yv, x.hi, box, true, rows[1]) &&
         BuildPlaneRow(col, xv, y.hi, yv, x.lo, box, false, rows[2]) &&
         BuildPlaneRow(col, xv, y.lo, yv, x.hi, box, false, rows[3]);
}

bool LpRelaxationRows::BuildPlaneRow(int aux_col, int x, double p, int y, double q, const Box& box,
                                     bool lower, SparseLpRow& row) {
  remainder_ = Interval(0.0);
  acc_[aux_col] += Interval(1.0);
  acc_[x] += Interval(-p);
  acc_[y] += Interval(-q);
  const Interval range =
      (box[x] - Interval(q)) * (box[y] - Interval(p)) - Interval(p) * Interval(q);
  two_cols_.assign({x, y, aux_col});
  return Finish(two_cols_, lower ? Interval(range.lo, kInf) : Interval(-kInf, range.hi), row);
}

// Turns the accumulated lhs = sum acc_j z_j + remainder_ in target into a row
// lo <= sum a_j z_j <= hi with floating-point a_j: the part (acc_j - a_j) z_j, whole
// coefficients below epsilon and columns narrower than epsilon go into the remainder over the
// column bounds.
bool LpRelaxationRows::Finish(std::span<const int> columns, const Interval& target,
                              SparseLpRow& row) {
  row.cols.clear();
  row.coefs.clear();
  Interval image(0.0);
  for (int col : columns) {
    const Interval coef = acc_[col];
    acc_[col] = Interval(0.0);
    if (coef.lo == 0.0 && coef.hi == 0.0) continue;
    if (col_bounds_[col].Width() < options_.epsilon) {
      // A (nearly) fixed column only degrades the LP's conditioning: fold it into the bounds.
      remainder_ += coef * col_bounds_[col];
      continue;
    }
    double a = coef.Mid();
    if (!std::isfinite(a) || std::fabs(a) < options_.epsilon) a = 0.0;
    if (coef.lo != a || coef.hi != a) remainder_ += (coef - Interval(a)) * col_bounds_[col];
    if (a == 0.0) continue;
    row.cols.push_back(col);
    row.coefs.push_back(a);
    image += Interval(a) * col_bounds_[col];
  }
  // Sums of non-empty intervals are empty only through NaN (inf - inf): "unknown".
  if (remainder_.IsEmpty()) remainder_ = Interval::Entire();
  if (image.IsEmpty()) image = Interval::Entire();
  Interval bounds = target - remainder_;
  if (bounds.IsEmpty()) bounds = Interval::Entire();
  if (Intersect(image, bounds).IsEmpty()) return false;  // the row cannot hold on the box
  row.bounds = bounds.Contains(image) ? Interval::Entire() : bounds;
  return true;
}

void LpRelaxationRows::TightenVariable(int v, const Interval& range) {
  col_bounds_[v] = Intersect(col_bounds_[v], range);
  for (int col : aux_of_var_[v]) {
    const QuadraticMonomial& q = aux_[col - num_vars_];
    const Interval image =
        q.IsSquare() ? Sqr(col_bounds_[q.var_a]) : col_bounds_[q.var_a] * col_bounds_[q.var_b];
    col_bounds_[col] = Intersect(col_bounds_[col], image);
  }
}

}  // namespace cuik
