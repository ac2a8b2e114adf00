#include "prepare/workspace.h"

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

}  // namespace

Workspace::Workspace(const System& original, double eps)
    : system(original),
      status(original.variables.size(), VariableStatus::kAlive),
      scale(original.equations.size(), 1.0),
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
    case Comparison::kEqual: holds = std::fabs(eq.rhs) <= tol; break;
    case Comparison::kLessEqual: holds = eq.rhs >= -tol; break;
    case Comparison::kGreaterEqual: holds = eq.rhs <= tol; break;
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
    if (!RewriteTerms(eq.terms, s)) continue;
    eq.Normalize();
    UpdateScale(e);
    CheckConstant(e);
  }
  if (RewriteTerms(system.objective, s)) {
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
