#include "kinematics/polynomial.h"

#include <cmath>

namespace cuik::kinematics {

Polynomial Polynomial::Variable(int var, double c) {
  Polynomial p;
  Monomial m;
  m.coefficient = c;
  m.factors.push_back(Factor{var, FactorKind::kPower, 1});
  p.terms.push_back(std::move(m));
  return p;
}

Polynomial Polynomial::Constant(double c) {
  Polynomial p;
  p.constant = c;
  return p;
}

Polynomial& Polynomial::operator+=(const Polynomial& other) {
  terms.insert(terms.end(), other.terms.begin(), other.terms.end());
  constant += other.constant;
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& other) {
  for (Monomial m : other.terms) {
    m.coefficient = -m.coefficient;
    terms.push_back(std::move(m));
  }
  constant -= other.constant;
  return *this;
}

Polynomial& Polynomial::operator*=(double k) {
  for (Monomial& m : terms) m.coefficient *= k;
  constant *= k;
  return *this;
}

Polynomial Polynomial::operator*(const Polynomial& other) const {
  Polynomial p;
  p.constant = constant * other.constant;
  for (const Monomial& a : terms) {
    if (other.constant != 0.0) {
      Monomial m = a;
      m.coefficient *= other.constant;
      p.terms.push_back(std::move(m));
    }
    for (const Monomial& b : other.terms) {
      Monomial m = a;
      m.coefficient *= b.coefficient;
      m.factors.insert(m.factors.end(), b.factors.begin(), b.factors.end());
      m.Canonicalize();
      p.terms.push_back(std::move(m));
    }
  }
  if (constant != 0.0)
    for (Monomial b : other.terms) {
      b.coefficient *= constant;
      p.terms.push_back(std::move(b));
    }
  return p;
}

Equation Polynomial::ToEquation(EquationRole role, Comparison cmp) const {
  Equation eq;
  eq.terms = terms;
  eq.rhs = -constant;
  eq.cmp = cmp;
  eq.role = role;
  eq.Normalize();
  // Coefficients computed from geometry (normalised axes, rotated references) carry rounding
  // noise where the exact value is 0; a 1e-13 term on a variable in [-1, 1] changes nothing
  // but would make sparse equations dense.
  std::erase_if(eq.terms, [](const Monomial& m) { return std::abs(m.coefficient) < 1e-13; });
  if (std::abs(eq.rhs) < 1e-13) eq.rhs = 0.0;
  return eq;
}

Vec3Poly operator+(const Vec3Poly& a, const Vec3Poly& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3Poly operator-(const Vec3Poly& a, const Vec3Poly& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3Poly operator*(const Vec3Poly& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }

Polynomial Dot(const Vec3Poly& a, const Vec3Poly& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3Poly Cross(const Vec3Poly& a, const Vec3Poly& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3Poly VariableVector(const std::array<int, 3>& vars) {
  return {Polynomial::Variable(vars[0]), Polynomial::Variable(vars[1]),
          Polynomial::Variable(vars[2])};
}

Vec3Poly ConstantVector(double x, double y, double z) {
  return {Polynomial::Constant(x), Polynomial::Constant(y), Polynomial::Constant(z)};
}

}  // namespace cuik::kinematics
