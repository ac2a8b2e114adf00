// Small helpers to write systems by hand in the preparation tests (no parser in this library).
#pragma once

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "system/system.h"

namespace cuik::testing {

/// Appends variable `name` and returns its index.
inline int AddVar(System& s, const std::string& name, Interval range,
                  VariableKind kind = VariableKind::kSystem) {
  Variable v;
  v.name = name;
  v.range = range;
  v.kind = kind;
  s.variables.push_back(v);
  return static_cast<int>(s.variables.size()) - 1;
}

/// coefficient * product of x_var^exponent.
inline Monomial Mono(double coefficient, std::initializer_list<std::pair<int, int>> powers = {}) {
  Monomial m{coefficient, {}};
  for (auto [var, exponent] : powers) m.factors.push_back({var, FactorKind::kPower, exponent});
  m.Canonicalize();
  return m;
}

/// coefficient * fn(var)^exponent.
inline Monomial FunctionTerm(double coefficient, FactorKind fn, int var, int exponent = 1) {
  return Monomial{coefficient, {Factor{var, fn, exponent}}};
}

/// Appends the (normalised) equation sum(terms) cmp rhs at line `line`.
inline void AddEq(System& s, std::vector<Monomial> terms, double rhs,
                  Comparison cmp = Comparison::kEqual, EquationRole role = EquationRole::kSystem,
                  int line = 0) {
  Equation eq;
  eq.terms = std::move(terms);
  eq.rhs = rhs;
  eq.cmp = cmp;
  eq.role = role;
  eq.where = {"test.cuik", line == 0 ? static_cast<int>(s.equations.size()) + 1 : line, 1};
  eq.Normalize();
  s.equations.push_back(std::move(eq));
}

}  // namespace cuik::testing
