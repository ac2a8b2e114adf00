// Helpers to build System objects by hand in the LP tests (no parser in this test binary).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "system/system.h"

namespace cuik::testing {

/// Adds a variable and returns its index.
inline int AddVariable(System& s, const std::string& name, Interval range,
                       VariableKind kind = VariableKind::kSystem) {
  Variable v;
  v.name = name;
  v.range = range;
  v.kind = kind;
  s.variables.push_back(v);
  return static_cast<int>(s.variables.size()) - 1;
}

/// coefficient * prod x_var^exponent (power factors only).
inline Monomial Poly(double coefficient, std::vector<std::pair<int, int>> powers) {
  Monomial m;
  m.coefficient = coefficient;
  for (auto [var, e] : powers) m.factors.push_back({var, FactorKind::kPower, e});
  return m;
}

/// coefficient * kind(x_var)^exponent.
inline Monomial Func(double coefficient, FactorKind kind, int var, int exponent = 1) {
  Monomial m;
  m.coefficient = coefficient;
  m.factors.push_back({var, kind, exponent});
  return m;
}

/// Appends the normalised equation `terms cmp rhs`.
inline void AddEquation(System& s, std::vector<Monomial> terms, Comparison cmp, double rhs,
                        EquationRole role = EquationRole::kSystem) {
  Equation eq;
  eq.terms = std::move(terms);
  eq.cmp = cmp;
  eq.rhs = rhs;
  eq.role = role;
  eq.Normalize();
  s.equations.push_back(std::move(eq));
}

/// The initial box of a system.
inline Box InitialBox(const System& s) {
  Box b;
  for (const Variable& v : s.variables) b.push_back(v.range);
  return b;
}

}  // namespace cuik::testing
