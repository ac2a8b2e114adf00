#include "prepare/elimination.h"

#include <cmath>
#include <optional>

namespace cuik {
namespace {

const Monomial* FindTerm(const Equation& eq, const std::vector<Factor>& factors) {
  for (const Monomial& m : eq.terms)
    if (m.factors == factors) return &m;
  return nullptr;
}

// r = a - c*b, true only when r is the exact result.
bool ExactAxpy(double a, double c, double b, double& r) {
  const double p = c * b;
  if (!std::isfinite(p) || std::fma(c, b, -p) != 0.0) return false;
  r = a - p;
  const double bv = r - a;  // TwoSum error of a + (-p)
  const double err = (a - (r - bv)) + (-p - bv);
  return std::isfinite(r) && err == 0.0;
}

// B - c*A, when it cancels A's non-linear monomials exactly and shortens B.
std::optional<Equation> Reduce(const Equation& a, const Equation& b) {
  const Monomial* pivot = nullptr;
  for (const Monomial& m : a.terms)
    if (!IsLinearTerm(m)) {
      pivot = &m;
      break;
    }
  if (pivot == nullptr) return std::nullopt;
  const Monomial* in_b = FindTerm(b, pivot->factors);
  if (in_b == nullptr) return std::nullopt;
  const double c = in_b->coefficient / pivot->coefficient;
  for (const Monomial& m : a.terms) {
    if (IsLinearTerm(m)) continue;
    const Monomial* mb = FindTerm(b, m.factors);
    if (mb == nullptr || std::fma(c, m.coefficient, -mb->coefficient) != 0.0) return std::nullopt;
  }
  Equation out = b;
  out.terms.clear();
  for (const Monomial& m : b.terms) {
    const Monomial* ma = FindTerm(a, m.factors);
    if (ma == nullptr) {
      out.terms.push_back(m);
    } else if (IsLinearTerm(m)) {
      Monomial r{0.0, m.factors};
      if (!ExactAxpy(m.coefficient, c, ma->coefficient, r.coefficient)) return std::nullopt;
      if (r.coefficient != 0.0) out.terms.push_back(std::move(r));
    }
  }
  for (const Monomial& m : a.terms) {
    if (FindTerm(b, m.factors) != nullptr) continue;
    Monomial r{0.0, m.factors};
    if (!ExactAxpy(0.0, c, m.coefficient, r.coefficient)) return std::nullopt;
    out.terms.push_back(std::move(r));
  }
  if (!ExactAxpy(b.rhs, c, a.rhs, out.rhs)) return std::nullopt;
  if (out.terms.size() >= b.terms.size()) return std::nullopt;
  return out;
}

// One sweep over all ordered pairs; returns true when some equation changed.
bool ReducePass(Workspace& ws) {
  bool changed = false;
  for (int i = 0; i < ws.size(); ++i) {
    if (!IsSubstitutionSource(ws.system.equations[i])) continue;
    for (int j = 0; j < ws.size(); ++j) {
      const Equation& a = ws.system.equations[i];
      const Equation& b = ws.system.equations[j];
      if (i == j || !IsSubstitutionSource(b) || a.terms.size() > b.terms.size()) continue;
      std::optional<Equation> reduced = Reduce(a, b);
      if (!reduced) continue;
      changed = true;
      ws.system.equations[j] = std::move(*reduced);
      ws.tainted[j] = ws.tainted[j] || ws.tainted[i];
      ws.UpdateScale(j);
      if (!ws.CheckConstant(j)) continue;
      if (ws.inconsistent) return false;
      if (j < i) --i;  // the pivot moved down with the erasure
      --j;
    }
  }
  return changed;
}

}  // namespace

void ReduceSharedNonlinearParts(Workspace& ws) {
  // Each reduction removes at least one term, so this ends.
  while (!ws.inconsistent && ReducePass(ws)) {
  }
}

}  // namespace cuik
