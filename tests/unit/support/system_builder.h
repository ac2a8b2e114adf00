// Building test systems by hand (tests have no parser dependency for their systems).
#pragma once

#include <utility>
#include <vector>

#include "system/system.h"

namespace cuik::test {

/// Appends `sum(terms) cmp rhs` with the given role, normalised.
inline void AddEq(System& s, std::vector<Monomial> terms, Comparison cmp, double rhs,
                  EquationRole role = EquationRole::kSystem) {
  Equation eq;
  eq.terms = std::move(terms);
  eq.cmp = cmp;
  eq.rhs = rhs;
  eq.role = role;
  eq.Normalize();
  s.equations.push_back(eq);
}

}  // namespace cuik::test
