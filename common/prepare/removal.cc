#include "prepare/removal.h"

namespace cuik {
namespace {

void MarkMatrix(const MatrixEquation& eq, std::vector<bool>& used) {
  for (const auto& product : eq.products)
    for (const MatrixFactor& f : product) {
      for (int v : f.vars)
        if (v >= 0) used[v] = true;
      if (f.scale_var >= 0) used[f.scale_var] = true;
    }
}

void MarkTerms(const std::vector<Monomial>& terms, std::vector<bool>& used) {
  for (const Monomial& m : terms)
    for (const Factor& f : m.factors) used[f.var] = true;
}

bool Uses(const Equation& eq, int var) {
  for (const Monomial& m : eq.terms)
    for (const Factor& f : m.factors)
      if (f.var == var) return true;
  return false;
}

}  // namespace

VariableUse ComputeUse(const Workspace& ws) {
  const size_t n = ws.system.variables.size();
  VariableUse use{std::vector<bool>(n, false), std::vector<bool>(n, false)};
  for (const Equation& eq : ws.system.equations) {
    MarkTerms(eq.terms, use.any);
    if (eq.role != EquationRole::kDummy) MarkTerms(eq.terms, use.non_dummy);
  }
  for (const MatrixEquation& eq : ws.system.matrix_equations) MarkMatrix(eq, use.non_dummy);
  MarkTerms(ws.system.objective, use.non_dummy);
  for (size_t i = 0; i < n; ++i) {
    if (ws.status[i] != VariableStatus::kEliminated) continue;
    for (const AffineTerm& t : ws.images[i].terms) use.non_dummy[t.var] = true;
  }
  for (size_t i = 0; i < n; ++i) use.any[i] = use.any[i] || use.non_dummy[i];
  return use;
}

void DropVelocityEquations(Workspace& ws) {
  for (int e = ws.size() - 1; e >= 0; --e)
    if (ws.system.equations[e].role == EquationRole::kVelocity) ws.EraseEquation(e);
  std::erase_if(ws.system.matrix_equations,
                [](const MatrixEquation& m) { return m.role == EquationRole::kVelocity; });
}

void RemoveUnused(Workspace& ws) {
  for (bool changed = true; changed;) {
    changed = false;
    const VariableUse use = ComputeUse(ws);
    for (size_t i = 0; i < ws.system.variables.size(); ++i) {
      if (ws.status[i] != VariableStatus::kAlive) continue;
      const VariableKind kind = ws.system.variables[i].kind;
      if (kind == VariableKind::kSystem) continue;
      const bool needed = kind == VariableKind::kDummy ? use.non_dummy[i] : use.any[i];
      if (needed) continue;
      ws.status[i] = VariableStatus::kRemoved;
      ws.images[i] = AffineImage{};
      ws.images[i].free = true;
      const int var = static_cast<int>(i);
      for (int e = ws.size() - 1; e >= 0; --e)
        if (ws.system.equations[e].role == EquationRole::kDummy &&
            Uses(ws.system.equations[e], var))
          ws.EraseEquation(e);
      changed = true;
    }
  }
}

}  // namespace cuik
