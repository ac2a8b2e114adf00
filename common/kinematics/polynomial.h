// A small polynomial builder for generating equations: sums of monomials over a System's
// variables with a constant part, and 3-vectors of them (positions, directions).
#pragma once

#include <array>
#include <vector>

#include "system/system.h"

namespace cuik::kinematics {

/// Sum of monomials plus a constant. Terms are merged only when converted to an Equation.
struct Polynomial {
  std::vector<Monomial> terms;  ///< non-constant part (unmerged)
  double constant = 0.0;        ///< constant part

  /// The polynomial c * x_var.
  static Polynomial Variable(int var, double c = 1.0);
  /// The constant c.
  static Polynomial Constant(double c);

  Polynomial& operator+=(const Polynomial& other);
  Polynomial& operator-=(const Polynomial& other);
  Polynomial& operator*=(double k);
  /// Product of two polynomials (every pair of terms).
  Polynomial operator*(const Polynomial& other) const;

  /// The equation `*this = 0` (or `*this cmp 0`) with merged terms.
  Equation ToEquation(EquationRole role = EquationRole::kSystem,
                      Comparison cmp = Comparison::kEqual) const;
};

inline Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
inline Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
inline Polynomial operator*(Polynomial a, double k) { return a *= k; }

/// A 3-vector of polynomials.
using Vec3Poly = std::array<Polynomial, 3>;

/// Component-wise sum, difference and scaling.
Vec3Poly operator+(const Vec3Poly& a, const Vec3Poly& b);
Vec3Poly operator-(const Vec3Poly& a, const Vec3Poly& b);
Vec3Poly operator*(const Vec3Poly& a, double k);
/// Dot product.
Polynomial Dot(const Vec3Poly& a, const Vec3Poly& b);
/// Cross product.
Vec3Poly Cross(const Vec3Poly& a, const Vec3Poly& b);
/// The vector of variables (vars[0], vars[1], vars[2]).
Vec3Poly VariableVector(const std::array<int, 3>& vars);
/// A constant vector.
Vec3Poly ConstantVector(double x, double y, double z);

}  // namespace cuik::kinematics
