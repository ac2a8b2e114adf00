#include "numeric/newton.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "numeric/jacobian.h"

namespace cuik {
namespace {

bool AllFinite(const std::vector<double>& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// Brings circular variables back into their declared range by whole turns (sin/cos are
// 2*pi-periodic, so the residual only moves by rounding); kept only if still converged.
void WrapCircular(const System& system, Jacobian& jacobian, double epsilon, std::vector<double>& x,
                  Eigen::VectorXd& f) {
  std::vector<double> wrapped = x;
  bool moved = false;
  for (size_t i = 0; i < x.size(); ++i) {
    const Variable& v = system.variables[i];
    if (!v.circular || v.range.Contains(x[i]) || !v.range.IsBounded()) continue;
    const double turn = 2 * std::numbers::pi;
    const double shifted = x[i] - turn * std::floor((x[i] - v.range.lo) / turn);
    if (v.range.Contains(shifted)) {
      wrapped[i] = shifted;
      moved = true;
    }
  }
  if (!moved) return;
  Eigen::VectorXd g;
  jacobian.ResidualsAt(wrapped, g);
  if (g.norm() < epsilon) {
    x = std::move(wrapped);
    f = std::move(g);
  }
}

bool InsideAll(const std::vector<double>& x, const System& system) {
  for (size_t i = 0; i < x.size(); ++i)
    if (!system.variables[i].range.Contains(x[i])) return false;
  return true;
}

bool InsideBox(const std::vector<double>& x, const Box& box) {
  for (size_t i = 0; i < x.size() && i < box.size(); ++i)
    if (!box[i].Contains(x[i])) return false;
  return true;
}

bool InequalitiesHold(const System& system, const std::vector<double>& x, double epsilon) {
  for (const Equation& eq : system.equations) {
    if (eq.IsEquality() || eq.role == EquationRole::kVelocity) continue;
    if (std::fabs(Residual(eq, x)) > epsilon) return false;
  }
  return true;
}

NewtonStatus Classify(const System& system, const std::vector<double>& x, const Box& box,
                      double epsilon) {
  if (!InsideAll(x, system) || !InequalitiesHold(system, x, epsilon))
    return NewtonStatus::kConvergedOutside;
  return InsideBox(x, box) ? NewtonStatus::kConvergedInBox : NewtonStatus::kConvergedInDomain;
}

}  // namespace

NewtonResult RefineWithNewton(const System& system, const std::vector<double>& start,
                              const Box& box, double epsilon, int max_iterations) {
  Jacobian jacobian(system, NewtonEquations(system));
  NewtonResult result;
  result.point = start;
  std::vector<double>& x = result.point;
  Eigen::VectorXd f;
  Eigen::MatrixXd j;
  Eigen::VectorXd step;
  jacobian.ResidualsAt(x, f);
  const double cutoff = epsilon / 100.0;
  while (AllFinite(x) && std::isfinite(f.norm()) && f.norm() >= epsilon &&
         result.iterations < max_iterations) {
    jacobian.EvaluateAt(x, j);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
    // step = V * S^+ * U^T * f, dropping the singular values below the cutoff.
    Eigen::VectorXd projected = svd.matrixU().transpose() * f;
    const auto& s = svd.singularValues();
    for (Eigen::Index k = 0; k < s.size(); ++k)
      projected(k) = s(k) > cutoff ? projected(k) / s(k) : 0.0;
    step = svd.matrixV() * projected;
    for (size_t i = 0; i < x.size(); ++i) x[i] -= step(static_cast<Eigen::Index>(i));
    jacobian.ResidualsAt(x, f);
    ++result.iterations;
  }
  result.residual = f.norm();
  if (!AllFinite(x) || !std::isfinite(result.residual) || result.residual >= epsilon) {
    result.status = NewtonStatus::kDiverged;
    return result;
  }
  WrapCircular(system, jacobian, epsilon, x, f);
  result.residual = f.norm();
  result.status = Classify(system, x, box, epsilon);
  return result;
}

const char* ToString(NewtonStatus status) {
  switch (status) {
    case NewtonStatus::kConvergedInBox:
      return "converged in box";
    case NewtonStatus::kConvergedInDomain:
      return "converged in domain";
    case NewtonStatus::kConvergedOutside:
      return "converged outside";
    case NewtonStatus::kDiverged:
      return "diverged";
  }
  return "?";
}

}  // namespace cuik
