// First and second partial derivatives of monomials and equations, evaluated over boxes (as
// intervals) or at points. Used by Taylor relaxations, Newton, Krawczyk and the split heuristic.
#pragma once

#include <vector>

#include "interval/box.h"
#include "system/system.h"

namespace cuik {

/// d m / d x_var over a box (interval enclosure).
Interval Derivative(const Monomial& m, int var, const Box& box);
/// d m / d x_var at a point.
double Derivative(const Monomial& m, int var, const std::vector<double>& point);
/// d^2 m / (d x_a d x_b) over a box.
Interval SecondDerivative(const Monomial& m, int a, int b, const Box& box);

/// d lhs / d x_var over a box.
Interval Derivative(const Equation& eq, int var, const Box& box);
/// d lhs / d x_var at a point.
double Derivative(const Equation& eq, int var, const std::vector<double>& point);
/// d^2 lhs / (d x_a d x_b) over a box.
Interval SecondDerivative(const Equation& eq, int a, int b, const Box& box);

/// Sorted indices of the variables an equation uses.
std::vector<int> VariablesOf(const Equation& eq);

}  // namespace cuik
