#include "prepare/substitution.h"

#include <cmath>
#include <cstdio>

namespace cuik {
namespace {

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;  // exact for the small n of equations
  return r;
}

// a * b, clearing exact when the product was rounded.
double Mul(double a, double b, bool& exact) {
  const double p = a * b;
  if (std::fma(a, b, -p) != 0.0) exact = false;
  return p;
}

double IntPow(double a, int n, bool& exact) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r = Mul(r, a, exact);
  return r;
}

double ApplyFunction(FactorKind kind, double v) {
  switch (kind) {
    case FactorKind::kPower:
      return v;
    case FactorKind::kSin:
      return std::sin(v);
    case FactorKind::kCos:
      return std::cos(v);
    case FactorKind::kTan:
      return std::tan(v);
    case FactorKind::kExp:
      return std::exp(v);
    case FactorKind::kPwp:
      return v < 0 ? v * v : 0.0;
  }
  return v;
}

std::string FormatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

// Multiplies every partial product by (alpha + beta*y)^n.
std::vector<Monomial> ExpandPower(const std::vector<Monomial>& partial, const Substitution& s,
                                  int n, bool& exact) {
  std::vector<Monomial> out;
  for (const Monomial& p : partial) {
    for (int k = 0; k <= n; ++k) {
      if (k > 0 && s.IsConstant()) break;
      const double c = Mul(Mul(Binomial(n, k), IntPow(s.alpha, n - k, exact), exact),
                           IntPow(s.beta, k, exact), exact);
      if (c == 0.0) continue;
      Monomial m{Mul(p.coefficient, c, exact), p.factors};
      if (k > 0) m.factors.push_back({s.y, FactorKind::kPower, k});
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace

AffineImage Substitution::Image() const {
  AffineImage a = AffineImage::Constant(alpha, alpha_enclosure);
  if (!IsConstant()) a.terms.push_back({y, beta, beta_enclosure});
  return a;
}

std::string Substitution::Describe(const std::vector<Variable>& variables) const {
  std::string out = variables[x].name + " = ";
  if (IsConstant()) return out + FormatNumber(alpha);
  std::string term = variables[y].name;
  const double mag = std::fabs(beta);
  if (mag != 1.0) term = FormatNumber(mag) + "*" + term;
  if (alpha == 0.0) return out + (beta < 0 ? "-" : "") + term;
  return out + FormatNumber(alpha) + (beta < 0 ? " - " : " + ") + term;
}

bool CanRewrite(const Substitution& s, FactorKind kind) {
  if (kind == FactorKind::kPower || s.IsConstant()) return true;
  // Only exact x = y or x = -y: the enclosures must be degenerate too.
  if (!(s.alpha_enclosure == Interval(0.0)) || !(s.beta_enclosure == Interval(s.beta)))
    return false;
  if (s.beta == 1.0) return true;
  const bool symmetric =
      kind == FactorKind::kSin || kind == FactorKind::kCos || kind == FactorKind::kTan;
  return symmetric && s.beta == -1.0;
}

std::vector<Monomial> Rewrite(const Monomial& m, const Substitution& s, bool& exact) {
  Monomial rest{m.coefficient, {}};
  std::vector<Factor> uses;
  for (const Factor& f : m.factors) (f.var == s.x ? uses : rest.factors).push_back(f);
  if (uses.empty()) return {m};
  std::vector<Monomial> partial{rest};
  for (const Factor& f : uses) {
    if (f.kind == FactorKind::kPower) {
      partial = ExpandPower(partial, s, f.exponent, exact);
      continue;
    }
    for (Monomial& p : partial) {
      if (s.IsConstant()) {
        exact = false;  // libm values are rounded
        p.coefficient *= IntPow(ApplyFunction(f.kind, s.alpha), f.exponent, exact);
        continue;
      }
      // x = -y: sin and tan are odd, cos is even (CanRewrite admitted nothing else).
      const bool odd = f.kind == FactorKind::kSin || f.kind == FactorKind::kTan;
      if (s.beta < 0 && odd && f.exponent % 2 == 1) p.coefficient = -p.coefficient;
      p.factors.push_back({s.y, f.kind, f.exponent});
    }
  }
  for (Monomial& p : partial) p.Canonicalize();
  return partial;
}

bool RewriteTerms(std::vector<Monomial>& terms, const Substitution& s, bool& exact) {
  bool changed = false;
  std::vector<Monomial> out;
  out.reserve(terms.size());
  for (const Monomial& m : terms) {
    std::vector<Monomial> r = Rewrite(m, s, exact);
    if (r.size() != 1 || r[0].factors != m.factors || r[0].coefficient != m.coefficient)
      changed = true;
    for (Monomial& p : r) out.push_back(std::move(p));
  }
  terms = std::move(out);
  return changed;
}

Interval CropRange(const Substitution& s, const Interval& range_x, const Interval& range_y) {
  return Intersect(range_y, (range_x - s.alpha_enclosure) / s.beta_enclosure);
}

}  // namespace cuik
