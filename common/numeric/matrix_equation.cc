#include "numeric/matrix_equation.h"

#include <cmath>
#include <stdexcept>

namespace cuik {

using Eigen::Matrix4d;

namespace {

double Argument(const MatrixFactor& f, const std::vector<double>& point) {
  if (!f.vars.empty() && f.vars[0] >= 0) return point[f.vars[0]];
  return f.constants.empty() ? 0.0 : f.constants[0];
}

Matrix4d Rotation(int axis, double a) {
  Matrix4d m = Matrix4d::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m(i, i) = std::cos(a), m(i, j) = -std::sin(a);
  m(j, i) = std::sin(a), m(j, j) = std::cos(a);
  return m;
}

Matrix4d Translation(double x, double y, double z) {
  Matrix4d m = Matrix4d::Identity();
  m(0, 3) = x, m(1, 3) = y, m(2, 3) = z;
  return m;
}

Matrix4d Plain(const MatrixFactor& f, const std::vector<double>& point) {
  const std::string& fn = f.function;
  if (fn == "tx") return Translation(Argument(f, point), 0, 0);
  if (fn == "ty") return Translation(0, Argument(f, point), 0);
  if (fn == "tz") return Translation(0, 0, Argument(f, point));
  if (fn == "rx") return Rotation(0, Argument(f, point));
  if (fn == "ry") return Rotation(1, Argument(f, point));
  if (fn == "rz") return Rotation(2, Argument(f, point));
  if (fn == "tr") {
    Matrix4d m = Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = f.constants[r * 4 + c];
    return m;
  }
  if (fn == "tv") {
    const double s = f.vars.empty() || f.vars[0] < 0 ? 1.0 : point[f.vars[0]];
    return Translation(s * f.constants[0], s * f.constants[1], s * f.constants[2]);
  }
  throw std::invalid_argument("matrix factor '" + fn + "' cannot be evaluated here");
}

}  // namespace

Matrix4d EvaluateFactor(const MatrixFactor& factor, const std::vector<double>& point) {
  const Matrix4d m = Plain(factor, point);
  return factor.inverse ? Matrix4d(m.inverse()) : m;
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

}  // namespace cuik
