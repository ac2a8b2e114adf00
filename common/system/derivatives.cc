#include "system/derivatives.h"

#include <algorithm>
#include <cmath>

namespace cuik {
namespace {

// The function g applied by a factor, its first and second derivative, over an interval.
Interval BaseValue(FactorKind k, const Interval& x) {
  switch (k) {
    case FactorKind::kPower: return x;
    case FactorKind::kSin: return Sin(x);
    case FactorKind::kCos: return Cos(x);
    case FactorKind::kTan: return Tan(x);
    case FactorKind::kExp: return Exp(x);
    case FactorKind::kPwp: return Pwp(x);
  }
  return x;
}
Interval BaseFirst(FactorKind k, const Interval& x) {
  switch (k) {
    case FactorKind::kPower: return Interval(1.0);
    case FactorKind::kSin: return Cos(x);
    case FactorKind::kCos: return -Sin(x);
    case FactorKind::kTan: return Interval(1.0) + Sqr(Tan(x));
    case FactorKind::kExp: return Exp(x);
    case FactorKind::kPwp: return Interval(2.0) * Intersect(Hull(x, Interval(0.0)), {-INFINITY, 0.0});
  }
  return Interval(0.0);
}
Interval BaseSecond(FactorKind k, const Interval& x) {
  switch (k) {
    case FactorKind::kPower: return Interval(0.0);
    case FactorKind::kSin: return -Sin(x);
    case FactorKind::kCos: return -Cos(x);
    case FactorKind::kTan: {
      const Interval t = Tan(x);
      return Interval(2.0) * t * (Interval(1.0) + Sqr(t));
    }
    case FactorKind::kExp: return Exp(x);
    case FactorKind::kPwp:
      if (x.hi < 0) return Interval(2.0);
      if (x.lo >= 0) return Interval(0.0);
      return {0.0, 2.0};
  }
  return Interval(0.0);
}

// (g(x)^n)' = n g^(n-1) g'
Interval FactorFirst(const Factor& f, const Interval& x) {
  const Interval g = BaseValue(f.kind, x);
  return Interval(f.exponent) * Pow(g, f.exponent - 1) * BaseFirst(f.kind, x);
}
// (g^n)'' = n(n-1) g^(n-2) g'^2 + n g^(n-1) g''
Interval FactorSecond(const Factor& f, const Interval& x) {
  const Interval g = BaseValue(f.kind, x);
  const Interval g1 = BaseFirst(f.kind, x);
  Interval r = Interval(f.exponent) * Pow(g, f.exponent - 1) * BaseSecond(f.kind, x);
  if (f.exponent >= 2)
    r = r + Interval(f.exponent * (f.exponent - 1.0)) * Pow(g, f.exponent - 2) * Sqr(g1);
  return r;
}
Interval FactorValue(const Factor& f, const Interval& x) { return Pow(BaseValue(f.kind, x), f.exponent); }

// Product of the factor values of m, skipping factors skip1 and skip2 (-1: none).
Interval ProductExcept(const Monomial& m, const Box& box, int skip1, int skip2) {
  Interval r(m.coefficient);
  for (int j = 0; j < static_cast<int>(m.factors.size()); ++j)
    if (j != skip1 && j != skip2) r = r * FactorValue(m.factors[j], box[m.factors[j].var]);
  return r;
}

}  // namespace

// Product rule: a variable may appear in several factors (x^2 * sin(x)).
Interval Derivative(const Monomial& m, int var, const Box& box) {
  Interval r(0.0);
  for (int k = 0; k < static_cast<int>(m.factors.size()); ++k) {
    const Factor& f = m.factors[k];
    if (f.var != var) continue;
    r = r + FactorFirst(f, box[f.var]) * ProductExcept(m, box, k, -1);
  }
  return r;
}

double Derivative(const Monomial& m, int var, const std::vector<double>& point) {
  Box box(point.size());
  for (const Factor& f : m.factors) box[f.var] = Interval(point[f.var]);
  const Interval d = Derivative(m, var, box);
  return d.Mid();
}

Interval SecondDerivative(const Monomial& m, int a, int b, const Box& box) {
  const int n = static_cast<int>(m.factors.size());
  Interval r(0.0);
  for (int k = 0; k < n; ++k) {
    const Factor& fk = m.factors[k];
    if (a == b && fk.var == a) r = r + FactorSecond(fk, box[fk.var]) * ProductExcept(m, box, k, -1);
    if (fk.var != a) continue;
    for (int l = 0; l < n; ++l) {
      const Factor& fl = m.factors[l];
      if (l == k || fl.var != b) continue;
      r = r + FactorFirst(fk, box[fk.var]) * FactorFirst(fl, box[fl.var]) * ProductExcept(m, box, k, l);
    }
  }
  return r;
}

Interval Derivative(const Equation& eq, int var, const Box& box) {
  Interval r(0.0);
  for (const Monomial& m : eq.terms) r = r + Derivative(m, var, box);
  return r;
}

double Derivative(const Equation& eq, int var, const std::vector<double>& point) {
  double r = 0.0;
  for (const Monomial& m : eq.terms) r += Derivative(m, var, point);
  return r;
}

Interval SecondDerivative(const Equation& eq, int a, int b, const Box& box) {
  Interval r(0.0);
  for (const Monomial& m : eq.terms) r = r + SecondDerivative(m, a, b, box);
  return r;
}

std::vector<int> VariablesOf(const Equation& eq) {
  std::vector<int> vars;
  for (const Monomial& m : eq.terms)
    for (const Factor& f : m.factors) vars.push_back(f.var);
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  return vars;
}

}  // namespace cuik
