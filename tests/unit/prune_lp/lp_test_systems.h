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

#include <random>

namespace cuik::testing {

/// A random system with a planted solution: integer coefficients, solution coordinates multiples
/// of 1/8, polynomial equations with the exact rhs (every product and sum is exact in double),
/// sin/cos equations as a pair of inequalities around the interval value at the solution.
struct PlantedSystem {
  System system;                 ///< the equations
  std::vector<double> solution;  ///< the planted point (one entry per variable)
};

/// Draws one planted system; `trig` allows sin/cos terms, `dummies` adds x^2 - d = 0 equations.
inline PlantedSystem RandomPlantedSystem(std::mt19937& rng, bool trig, bool dummies) {
  PlantedSystem ps;
  System& s = ps.system;
  std::uniform_int_distribution<int> num_vars(2, 4), eighths(-12, 12), coef(-4, 4);
  const int n = num_vars(rng);
  for (int i = 0; i < n; ++i) {
    AddVariable(s, "x" + std::to_string(i), {-3, 3});
    ps.solution.push_back(eighths(rng) / 8.0);
  }
  auto var = [&] { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto nonzero = [&] {
    int c = 0;
    while (c == 0) c = coef(rng);
    return static_cast<double>(c);
  };
  const int m = std::uniform_int_distribution<int>(1, n + 1)(rng);
  for (int e = 0; e < m; ++e) {
    std::vector<Monomial> terms;
    const int num_terms = std::uniform_int_distribution<int>(1, 4)(rng);
    bool has_trig = false;
    for (int t = 0; t < num_terms; ++t) {
      const int kind = std::uniform_int_distribution<int>(0, trig ? 7 : 5)(rng);
      const int a = var(), b = var();
      switch (kind) {
        case 0:
          terms.push_back(Poly(nonzero(), {{a, 1}}));
          break;
        case 1:
          terms.push_back(Poly(nonzero(), {{a, 2}}));
          break;
        case 2:
        case 3:
          terms.push_back(Poly(nonzero(), {{a, 1}, {b, 1}}));
          break;
        case 4:
          terms.push_back(Poly(nonzero(), {{a, 2}, {b, 1}}));
          break;
        case 5:
          terms.push_back(Poly(nonzero(), {{a, 1}}));
          break;
        case 6:
          terms.push_back(Func(nonzero(), FactorKind::kSin, a));
          has_trig = true;
          break;
        default:
          terms.push_back(Func(nonzero(), FactorKind::kCos, a));
          has_trig = true;
          break;
      }
    }
    Equation probe;
    probe.terms = terms;
    probe.Normalize();
    if (probe.terms.empty()) continue;
    if (has_trig) {
      Box at;
      for (double x : ps.solution) at.push_back(Interval(x));
      const Interval value = EvaluateLhs(probe, at);
      AddEquation(s, terms, Comparison::kLessEqual, value.hi);
      AddEquation(s, terms, Comparison::kGreaterEqual, value.lo);
    } else {
      const double rhs = EvaluateLhs(probe, ps.solution);  // exact, see above
      const int cmp = std::uniform_int_distribution<int>(0, 3)(rng);
      AddEquation(s, terms,
                  cmp == 1   ? Comparison::kLessEqual
                  : cmp == 2 ? Comparison::kGreaterEqual
                             : Comparison::kEqual,
                  rhs);
    }
  }
  if (dummies && n > 0) {
    const int x = var();
    const int d = AddVariable(s, "dummy_x_2", {0, 9}, VariableKind::kDummy);
    ps.solution.push_back(ps.solution[x] * ps.solution[x]);
    AddEquation(s, {Poly(1, {{x, 2}}), Poly(-1, {{d, 1}})}, Comparison::kEqual, 0,
                EquationRole::kDummy);
  }
  return ps;
}

/// A random box containing point, with sides drawn over many scales (including degenerate sides
/// and sides with the point on their boundary).
inline Box RandomBoxAround(std::mt19937& rng, const std::vector<double>& point) {
  static constexpr double kScales[] = {0.0, 1e-7, 1e-4, 0.01, 0.05, 0.2, 0.5, 1.0, 3.0};
  std::uniform_int_distribution<int> scale(0, 8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Box box;
  for (double p : point) {
    const double below = kScales[scale(rng)] * u(rng);
    const double above = kScales[scale(rng)] * u(rng);
    box.push_back({p - below, p + above});  // rounding keeps p inside: p - r <= p <= p + r
  }
  return box;
}

}  // namespace cuik::testing
