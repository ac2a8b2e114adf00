#include "singular/add_jacobian.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace cuik::singular {
namespace {

// d/dx of one factor f(x)^e as monomial factors times a coefficient (exponent e >= 1).
void FactorDerivative(const Factor& f, double* coefficient, std::vector<Factor>* out) {
  const int e = f.exponent;
  *coefficient *= e;
  if (e > 1) out->push_back(Factor{f.var, f.kind, e - 1});
  switch (f.kind) {
    case FactorKind::kPower:
      break;
    case FactorKind::kSin:
      out->push_back(Factor{f.var, FactorKind::kCos, 1});
      break;
    case FactorKind::kCos:
      *coefficient = -*coefficient;
      out->push_back(Factor{f.var, FactorKind::kSin, 1});
      break;
    default:
      throw std::invalid_argument(
          "tan, exp and pwp factors cannot be differentiated in monomial form");
  }
}

std::string FreshName(const System& system, std::string name) {
  while (system.FindVariable(name) >= 0) name += "_";
  return name;
}

}  // namespace

std::vector<Monomial> DifferentiateMonomial(const Monomial& m, int var) {
  std::vector<Monomial> out;
  for (size_t k = 0; k < m.factors.size(); ++k) {
    if (m.factors[k].var != var) continue;
    Monomial d;
    d.coefficient = m.coefficient;
    for (size_t o = 0; o < m.factors.size(); ++o)
      if (o != k) d.factors.push_back(m.factors[o]);
    FactorDerivative(m.factors[k], &d.coefficient, &d.factors);
    d.Canonicalize();
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Monomial> DifferentiateEquation(const Equation& eq, int var) {
  Equation sum;
  for (const Monomial& m : eq.terms)
    for (Monomial& d : DifferentiateMonomial(m, var)) sum.terms.push_back(std::move(d));
  sum.Normalize();
  // A constant derivative folds into rhs with the opposite sign: bring it back as a term.
  if (sum.rhs != 0.0) sum.terms.push_back(Monomial{-sum.rhs, {}});
  return sum.terms;
}

std::vector<int> DifferentiableRows(const System& system) {
  std::vector<int> rows;
  for (size_t e = 0; e < system.equations.size(); ++e) {
    const Equation& eq = system.equations[e];
    if (eq.IsEquality() && (eq.role == EquationRole::kSystem || eq.role == EquationRole::kCoord ||
                            eq.role == EquationRole::kDummy))
      rows.push_back(static_cast<int>(e));
  }
  return rows;
}

JacobianExtension AddJacobian(const System& system, const std::vector<int>& kept,
                              const std::vector<int>& rows) {
  if (rows.empty()) throw std::invalid_argument("add-jacobian: no equation to differentiate");
  const int n = static_cast<int>(system.variables.size());
  std::vector<bool> is_kept(n, false);
  for (int v : kept) {
    if (v < 0 || v >= n) throw std::invalid_argument("add-jacobian: kept variable out of range");
    is_kept[v] = true;
  }
  JacobianExtension out;
  out.system = system;
  out.rows = rows;
  out.kept = kept;
  out.base_equations = static_cast<int>(system.equations.size());
  std::set<int> used;
  for (int r : rows) {
    if (r < 0 || r >= static_cast<int>(system.equations.size()))
      throw std::invalid_argument("add-jacobian: equation index out of range");
    if (!system.equations[r].IsEquality())
      throw std::invalid_argument("add-jacobian: only equalities can be differentiated");
    for (const Monomial& m : system.equations[r].terms)
      for (const Factor& f : m.factors) used.insert(f.var);
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    Variable lambda;
    lambda.name = FreshName(out.system, "lambda_" + std::to_string(i));
    lambda.range = i == 0 ? Interval(0.0, 1.0) : Interval(-1.0, 1.0);
    out.system.variables.push_back(lambda);
    out.multipliers.push_back(static_cast<int>(out.system.variables.size()) - 1);
  }
  for (int v : used) {
    if (is_kept[v]) continue;
    Equation lagrange;
    for (size_t i = 0; i < rows.size(); ++i)
      for (Monomial d : DifferentiateEquation(system.equations[rows[i]], v)) {
        d.factors.push_back(Factor{out.multipliers[i], FactorKind::kPower, 1});
        d.Canonicalize();
        lagrange.terms.push_back(std::move(d));
      }
    lagrange.Normalize();
    if (lagrange.terms.empty()) continue;  // x_j occurs only in ways that cancel
    out.system.equations.push_back(std::move(lagrange));
  }
  Equation norm;
  for (int l : out.multipliers) norm.terms.push_back(Monomial{1.0, {Factor{l, FactorKind::kPower, 2}}});
  norm.rhs = 1.0;
  norm.Normalize();
  out.system.equations.push_back(std::move(norm));
  return out;
}

std::vector<int> VariableIndices(const System& system, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (const std::string& name : names) {
    const int v = system.FindVariable(name);
    if (v < 0) throw std::invalid_argument("unknown variable '" + name + "'");
    out.push_back(v);
  }
  return out;
}

}  // namespace cuik::singular
