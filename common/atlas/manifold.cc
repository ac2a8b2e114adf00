#include "atlas/manifold.h"

#include <cmath>

namespace cuik::atlas {
namespace {

double Base(FactorKind kind, double x) {
  switch (kind) {
    case FactorKind::kPower: return x;
    case FactorKind::kSin: return std::sin(x);
    case FactorKind::kCos: return std::cos(x);
    case FactorKind::kTan: return std::tan(x);
    case FactorKind::kExp: return std::exp(x);
    case FactorKind::kPwp: return x < 0 ? x * x : 0.0;
  }
  return x;
}

// d base / dx, given base b = Base(kind, x).
double BaseDerivative(FactorKind kind, double x, double b) {
  switch (kind) {
    case FactorKind::kPower: return 1.0;
    case FactorKind::kSin: return std::cos(x);
    case FactorKind::kCos: return -std::sin(x);
    case FactorKind::kTan: return 1.0 + b * b;
    case FactorKind::kExp: return b;
    case FactorKind::kPwp: return x < 0 ? 2 * x : 0.0;
  }
  return 1.0;
}

double IntPow(double b, int e) {
  double r = 1.0;
  for (int i = 0; i < e; ++i) r *= b;
  return r;
}

double FactorValue(const Factor& f, const Eigen::Ref<const Eigen::VectorXd>& x) {
  return IntPow(Base(f.kind, x(f.var)), f.exponent);
}

// Monomials have few factors; evaluating them on the stack avoids any allocation.
constexpr int kMaxInlineFactors = 16;

}  // namespace

ManifoldEquations::ManifoldEquations(const System& system) : matrix_(system) {
  std::vector<bool> circular;
  for (const Variable& v : system.variables) {
    ranges_.emplace_back(v.range.lo, v.range.hi);
    circular.push_back(v.circular);
  }
  topology_ = Topology(circular);
  for (const Equation& eq : system.equations) {
    const bool role_ok = eq.role == EquationRole::kSystem || eq.role == EquationRole::kCoord ||
                         eq.role == EquationRole::kDummy;
    if (role_ok && eq.IsEquality()) {
      Append(eq, equalities_);
    } else if (!eq.IsEquality() && eq.role != EquationRole::kVelocity) {
      Append(eq, inequalities_);
    }
  }
}

void ManifoldEquations::Append(const Equation& eq, Rows& rows) {
  for (const Monomial& m : eq.terms) {
    rows.coefficient.push_back(m.coefficient);
    for (const Factor& f : m.factors) rows.factors.push_back(f);
    rows.term_start.push_back(static_cast<int>(rows.factors.size()));
  }
  rows.row_start.push_back(static_cast<int>(rows.coefficient.size()));
  rows.rhs.push_back(eq.rhs);
  rows.cmp.push_back(eq.cmp);
}

double ManifoldEquations::Lhs(const Rows& rows, int r, const Eigen::Ref<const Eigen::VectorXd>& x) {
  double sum = 0.0;
  for (int t = rows.row_start[r]; t < rows.row_start[r + 1]; ++t) {
    double v = rows.coefficient[t];
    for (int i = rows.term_start[t]; i < rows.term_start[t + 1]; ++i) {
      v *= FactorValue(rows.factors[i], x);
    }
    sum += v;
  }
  return sum;
}

void ManifoldEquations::Residuals(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  Eigen::Ref<Eigen::VectorXd> f) const {
  const int n = scalar_rows();
  for (int r = 0; r < n; ++r) f(r) = Lhs(equalities_, r, x) - equalities_.rhs[r];
  if (matrix_.rows() > 0) matrix_.Residuals(x, f.tail(matrix_.rows()));
}

void ManifoldEquations::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::VectorXd> f,
                                 Eigen::Ref<Eigen::MatrixXd> j) const {
  const Rows& q = equalities_;
  const int n_scalar = scalar_rows();
  j.topRows(n_scalar).setZero();
  if (matrix_.rows() > 0) matrix_.Evaluate(x, f.tail(matrix_.rows()), j.bottomRows(matrix_.rows()));
  double value[kMaxInlineFactors];
  double slope[kMaxInlineFactors];
  for (int r = 0; r < n_scalar; ++r) {
    double sum = 0.0;
    for (int t = q.row_start[r]; t < q.row_start[r + 1]; ++t) {
      const int first = q.term_start[t];
      const int n = q.term_start[t + 1] - first;
      const double c = q.coefficient[t];
      if (n > kMaxInlineFactors) {  // never generated in practice; recompute instead of storing
        double v = c;
        for (int i = 0; i < n; ++i) v *= FactorValue(q.factors[first + i], x);
        sum += v;
        for (int i = 0; i < n; ++i) {
          const Factor& fa = q.factors[first + i];
          const double b = Base(fa.kind, x(fa.var));
          double d = c * fa.exponent * IntPow(b, fa.exponent - 1) * BaseDerivative(fa.kind, x(fa.var), b);
          for (int k = 0; k < n; ++k)
            if (k != i) d *= FactorValue(q.factors[first + k], x);
          j(r, fa.var) += d;
        }
        continue;
      }
      double v = c;
      for (int i = 0; i < n; ++i) {
        const Factor& fa = q.factors[first + i];
        const double xv = x(fa.var);
        const double b = Base(fa.kind, xv);
        const double bp = fa.exponent == 1 ? 1.0 : IntPow(b, fa.exponent - 1);
        value[i] = bp * b;
        slope[i] = fa.exponent * bp * BaseDerivative(fa.kind, xv, b);
        v *= value[i];
      }
      sum += v;
      // Product rule without dividing by factor values (which may be zero).
      for (int i = 0; i < n; ++i) {
        double d = c * slope[i];
        for (int k = 0; k < n; ++k)
          if (k != i) d *= value[k];
        j(r, q.factors[first + i].var) += d;
      }
    }
    f(r) = sum - q.rhs[r];
  }
}

void ManifoldEquations::Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::Ref<Eigen::MatrixXd> j) const {
  Eigen::VectorXd f(rows());
  Evaluate(x, f, j);
}

bool ManifoldEquations::InDomain(const Eigen::Ref<const Eigen::VectorXd>& x, double epsilon) const {
  for (int i = 0; i < ambient_dim(); ++i)
    if (!(x(i) >= ranges_[i].first - epsilon && x(i) <= ranges_[i].second + epsilon) &&
        !(std::isfinite(x(i)) && topology_.circular(i)))
      return false;
  const Rows& q = inequalities_;
  for (int r = 0; r + 1 < static_cast<int>(q.row_start.size()); ++r) {
    const double lhs = Lhs(q, r, x);
    if (q.cmp[r] == Comparison::kLessEqual && lhs > q.rhs[r] + epsilon) return false;
    if (q.cmp[r] == Comparison::kGreaterEqual && lhs < q.rhs[r] - epsilon) return false;
  }
  return true;
}

}  // namespace cuik::atlas
