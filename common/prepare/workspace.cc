#include "prepare/workspace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace cuik {
namespace {

bool IsFullCircle(const Interval& r) {
  return r.lo <= -std::numbers::pi && r.hi >= std::numbers::pi;
}

std::string EquationPrefix(const Equation& eq) {
  const std::string where = ToString(eq.where);
  return where.empty() ? std::string("equation: ") : where + ": ";
}

// True when a + b is exact (TwoSum error zero).
bool SumIsExact(double a, double b) {
  const double r = a + b;
  const double bv = r - a;
  return std::isfinite(r) && (a - (r - bv)) + (b - bv) == 0.0;
}

// Whether Equation::Normalize will merge eq's terms (and fold constants) without rounding.
bool MergeIsExact(const Equation& eq) {
  std::vector<Monomial> merged;
  double rhs = eq.rhs;
  for (Monomial m : eq.terms) {
    m.Canonicalize();
    if (m.factors.empty()) {
      if (!SumIsExact(rhs, -m.coefficient)) return false;
      rhs -= m.coefficient;
      continue;
    }
    auto same = std::find_if(merged.begin(), merged.end(),
                             [&](const Monomial& o) { return o.factors == m.factors; });
    if (same == merged.end()) {
      merged.push_back(std::move(m));
    } else {
      if (!SumIsExact(same->coefficient, m.coefficient)) return false;
      same->coefficient += m.coefficient;
    }
  }
  return true;
}

}  // namespace

Workspace::Workspace(const System& original, double eps)
    : system(original),
      status(original.variables.size(), VariableStatus::kAlive),
      scale(original.equations.size(), 1.0),
      tainted(original.equations.size(), false),
      epsilon(eps) {
  images.reserve(original.variables.size());
  for (size_t i = 0; i < original.variables.size(); ++i)
    images.push_back(AffineImage::Identity(static_cast<int>(i)));
  for (int e = 0; e < size(); ++e) UpdateScale(e);
}

void Workspace::Fail(const std::string& why) {
  if (inconsistent) return;
  inconsistent = true;
  inconsistency = why;
}

void Workspace::UpdateScale(int e) {
  const Equation& eq = system.equations[e];
  double s = std::max(scale[e], std::fabs(eq.rhs));
  for (const Monomial& m : eq.terms) s = std::max(s, std::fabs(m.coefficient));
  scale[e] = s;
}

bool Workspace::CheckConstant(int e) {
  const Equation& eq = system.equations[e];
  if (!eq.terms.empty()) return false;
  // 0 cmp rhs: violated by more than the rounding the substitutions may have introduced?
  const double tol = epsilon * scale[e];
  bool holds = true;
  switch (eq.cmp) {
    case Comparison::kEqual:
      holds = std::fabs(eq.rhs) <= tol;
      break;
    case Comparison::kLessEqual:
      holds = eq.rhs >= -tol;
      break;
    case Comparison::kGreaterEqual:
      holds = eq.rhs <= tol;
      break;
  }
  if (!holds) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "0 %s %.12g", ToString(eq.cmp), eq.rhs);
    Fail(EquationPrefix(eq) + "the equation simplifies to " + buf + ": the system has no solution");
  }
  EraseEquation(e);
  return true;
}

void Workspace::EraseEquation(int e) {
  system.equations.erase(system.equations.begin() + e);
  scale.erase(scale.begin() + e);
  tainted.erase(tainted.begin() + e);
}

void Workspace::Apply(const Substitution& s, const std::string& origin) {
  std::vector<Variable>& vars = system.variables;
  const std::string what = s.Describe(vars);
  if (s.IsConstant()) {
    if (Intersect(s.alpha_enclosure, vars[s.x].range).IsEmpty())
      Fail(origin + ": " + what + " lies outside the range of " + vars[s.x].name +
           ": the system has no solution");
  } else {
    Interval& ry = vars[s.y].range;
    const Interval cropped = CropRange(s, vars[s.x].range, ry);
    if (cropped.IsEmpty())
      Fail(origin + ": " + what + " leaves no value of " + vars[s.y].name +
           " in range: the system has no solution");
    if (!(cropped == ry) && vars[s.y].circular && !IsFullCircle(cropped))
      vars[s.y].circular = false;  // a cropped angle no longer wraps around
    ry = cropped;
  }
  for (int e = size() - 1; e >= 0; --e) {
    Equation& eq = system.equations[e];
    bool exact = s.exact;
    if (!RewriteTerms(eq.terms, s, exact)) continue;
    if (!exact || !MergeIsExact(eq)) tainted[e] = true;
    eq.Normalize();
    UpdateScale(e);
    CheckConstant(e);
  }
  bool objective_exact = true;  // the objective only orders boxes: rounding is harmless
  if (RewriteTerms(system.objective, s, objective_exact)) {
    Equation folded;
    folded.terms = system.objective;
    folded.Normalize();
    system.objective = std::move(folded.terms);
    system.objective_constant -= folded.rhs;
  }
  const AffineImage image = s.Image();
  for (size_t i = 0; i < images.size(); ++i)
    if (status[i] == VariableStatus::kEliminated) images[i].Compose(s.x, image);
  images[s.x] = image;
  status[s.x] = VariableStatus::kEliminated;
}

}  // namespace cuik
