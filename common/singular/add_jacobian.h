// The Lagrange (rank-deficiency) extension of a system (ALGORITHMS.md §6.5, `cuikaddjacobian`):
// multipliers lambda, one per differentiated equation, with sum lambda^2 = 1 and the first one
// non-negative, and lambda^T dF/dx_j = 0 for every variable x_j that is not kept. Projected on the
// kept variables, its solutions are the critical points of the projection of F = 0 on them: the
// boundaries of that projection and the singular points where they fold or cross.
#pragma once

#include <string>
#include <vector>

#include "system/system.h"

namespace cuik::singular {

/// What AddJacobian adds and where.
struct JacobianExtension {
  System system;                ///< input system plus multipliers and Lagrange equations
  std::vector<int> multipliers;  ///< variable index of lambda_i, one per differentiated row
  std::vector<int> rows;        ///< equation index (in the input) that lambda_i multiplies
  std::vector<int> kept;        ///< variable indices that were not differentiated
  int base_equations = 0;       ///< equations [0, base_equations) are the input's
};

/// Symbolic d m / d x_var as a sum of monomials (product rule over the factors of x_var).
/// Throws std::invalid_argument for tan, exp and pwp factors, which have no derivative in the
/// monomial form.
std::vector<Monomial> DifferentiateMonomial(const Monomial& m, int var);

/// Symbolic d lhs / d x_var of an equation, merged and without zero terms.
std::vector<Monomial> DifferentiateEquation(const Equation& eq, int var);

/// The indices of the equalities of roles SYSTEM, COORD and DUMMY (what AddJacobian
/// differentiates by default).
std::vector<int> DifferentiableRows(const System& system);

/// Adds the multipliers of rows (equalities of system) and, for every variable not in kept
/// that occurs in some row, the equation sum_i lambda_i d row_i / d x_j = 0. Multipliers are
/// SYSTEM variables `lambda_<k>` (renamed `lambda_<k>_` ... if taken) in [-1, 1], the first in
/// [0, 1]. Throws std::invalid_argument on a bad row or variable index, an inequality row or an
/// empty row list.
JacobianExtension AddJacobian(const System& system, const std::vector<int>& kept,
                              const std::vector<int>& rows);

/// The indices of the variables called names; throws std::invalid_argument naming the first
/// unknown one.
std::vector<int> VariableIndices(const System& system, const std::vector<std::string>& names);

}  // namespace cuik::singular
