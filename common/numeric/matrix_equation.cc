#include "numeric/matrix_equation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cuik {

using Eigen::Matrix4d;
using Kind = CompiledMatrixFactor::Kind;

namespace {

Matrix4d Rotation(int axis, double a) {
  Matrix4d m = Matrix4d::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m(i, i) = std::cos(a), m(i, j) = -std::sin(a);
  m(j, i) = std::sin(a), m(j, j) = std::cos(a);
  return m;
}

Matrix4d RotationDerivative(int axis, double a) {
  Matrix4d m = Matrix4d::Zero();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m(i, i) = -std::sin(a), m(i, j) = -std::cos(a);
  m(j, i) = std::cos(a), m(j, j) = -std::sin(a);
  return m;
}

Matrix4d Translation(const Eigen::Vector3d& t) {
  Matrix4d m = Matrix4d::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

int AxisOf(char c) { return c == 'x' ? 0 : (c == 'y' ? 1 : 2); }

}  // namespace

CompiledMatrixFactor CompileFactor(const MatrixFactor& f) {
  CompiledMatrixFactor c;
  c.inverse = f.inverse;
  const std::string& fn = f.function;
  const bool elementary = fn.size() == 2 && (fn[0] == 't' || fn[0] == 'r') &&
                          (fn[1] == 'x' || fn[1] == 'y' || fn[1] == 'z');
  if (elementary) {
    c.kind = fn[0] == 'r' ? Kind::kRotation : Kind::kTranslation;
    c.axis = AxisOf(fn[1]);
    if (!f.vars.empty() && f.vars[0] >= 0) {
      c.var = f.vars[0];
      return c;
    }
    // A constant argument: folded into a constant matrix.
    const double a = f.constants.empty() ? 0.0 : f.constants[0];
    CompiledMatrixFactor at = c;
    at.inverse = false;
    at.var = 0;
    const Matrix4d m = EvaluateFactor(at, &a);
    c.kind = Kind::kConstant;
    c.constant = f.inverse ? Matrix4d(m.inverse()) : m;
    return c;
  }
  if (fn == "tr") {
    if (f.constants.size() != 12) throw std::invalid_argument("Tr needs 12 constants");
    Matrix4d m = Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 4; ++col) m(r, col) = f.constants[r * 4 + col];
    c.constant = f.inverse ? Matrix4d(m.inverse()) : m;
    return c;
  }
  if (fn == "tv") {
    if (f.constants.size() < 3) throw std::invalid_argument("Tv needs 3 constants");
    const Eigen::Vector3d d(f.constants[0], f.constants[1], f.constants[2]);
    if (f.vars.empty() || f.vars[0] < 0) {
      c.constant = Translation(f.inverse ? Eigen::Vector3d(-d) : d);
      return c;
    }
    c.kind = Kind::kVector;
    c.var = f.vars[0];
    c.direction = d;
    return c;
  }
  throw std::invalid_argument("matrix factor '" + fn + "' cannot be evaluated here");
}

Matrix4d EvaluateFactor(const CompiledMatrixFactor& f, const double* point, Matrix4d* derivative) {
  if (f.kind == Kind::kConstant) {
    if (derivative) derivative->setZero();
    return f.constant;
  }
  // Every variable factor is a one-parameter subgroup: its inverse is the factor at -a, so the
  // derivative of the inverse is minus the derivative at -a.
  const double sign = f.inverse ? -1.0 : 1.0;
  const double a = sign * point[f.var];
  switch (f.kind) {
    case Kind::kRotation:
      if (derivative) *derivative = sign * RotationDerivative(f.axis, a);
      return Rotation(f.axis, a);
    case Kind::kTranslation: {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      t(f.axis) = a;
      if (derivative) {
        derivative->setZero();
        (*derivative)(f.axis, 3) = sign;
      }
      return Translation(t);
    }
    case Kind::kVector:
      if (derivative) {
        derivative->setZero();
        derivative->block<3, 1>(0, 3) = sign * f.direction;
      }
      return Translation(a * f.direction);
    case Kind::kConstant:
      break;
  }
  return f.constant;
}

Matrix4d EvaluateFactor(const MatrixFactor& factor, const std::vector<double>& point) {
  return EvaluateFactor(CompileFactor(factor), point.data());
}

Matrix4d EvaluateProduct(const std::vector<MatrixFactor>& factors,
                         const std::vector<double>& point) {
  Matrix4d m = Matrix4d::Identity();
  for (const MatrixFactor& f : factors) m = m * EvaluateFactor(f, point);
  return m;
}

double MatrixResidual(const MatrixEquation& equation, const std::vector<double>& point) {
  Matrix4d sum = Matrix4d::Zero();
  for (const auto& product : equation.products) sum += EvaluateProduct(product, point);
  if (!equation.equals_zero) sum -= Matrix4d::Identity();
  return sum.cwiseAbs().maxCoeff();
}

double MaxResidualWithMatrices(const System& system, const std::vector<double>& point) {
  double worst = MaxResidual(system, point);
  for (const MatrixEquation& eq : system.matrix_equations)
    if (eq.role != EquationRole::kVelocity) worst = std::max(worst, MatrixResidual(eq, point));
  return worst;
}

}  // namespace cuik
