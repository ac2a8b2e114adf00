#include "atlas/chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cuik::atlas {

void ChartWorkspace::Reserve(const ManifoldEquations& equations, int k) {
  const int m = equations.ambient_dim();
  const int n = equations.rows();
  if (f.size() != n) f.resize(n);
  if (j.rows() != n || j.cols() != m) j.resize(n, m);
  if (square.rows() != m || square.cols() != m) square.resize(m, m);
  if (rhs.size() != m) rhs.resize(m);
  if (step.size() != m) step.resize(m);
  (void)k;
}

KernelInfo KernelOf(const Eigen::MatrixXd& j, double tol) {
  const int n = static_cast<int>(j.rows());
  const int m = static_cast<int>(j.cols());
  KernelInfo info;
  if (n == 0) {
    info.kernel = Eigen::MatrixXd::Identity(m, m);
    return info;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(j.transpose());
  const Eigen::MatrixXd& r = qr.matrixQR();
  const int diag = std::min(n, m);
  int rank = 0;
  while (rank < diag && std::fabs(r(rank, rank)) > tol) ++rank;
  info.rank = rank;
  info.smallest = rank > 0 ? std::fabs(r(rank - 1, rank - 1)) : 0.0;
  const Eigen::MatrixXd q = qr.householderQ();
  info.kernel = q.rightCols(m - rank);
  for (int i = 0; i < rank; ++i) info.rows.push_back(qr.colsPermutation().indices()(i));
  std::sort(info.rows.begin(), info.rows.end());
  return info;
}

std::optional<ChartFrame> MakeChartFrame(const ManifoldEquations& equations,
                                         const Eigen::VectorXd& x, const ChartSettings& settings,
                                         ChartWorkspace& ws, std::string* why) {
  ws.Reserve(equations, settings.k);
  equations.Evaluate(x, ws.f, ws.j);
  if (!(ws.f.norm() <= settings.epsilon)) {
    if (why) *why = "the point is not on the manifold";
    return std::nullopt;
  }
  KernelInfo info = KernelOf(ws.j, settings.epsilon / 100);
  const int k = equations.ambient_dim() - info.rank;
  if (k != settings.k) {
    if (why)
      *why = "the tangent space has dimension " + std::to_string(k) + ", not " +
             std::to_string(settings.k) + " (singular point?)";
    return std::nullopt;
  }
  ChartFrame frame;
  frame.centre = x;
  equations.topology().Normalise(frame.centre);
  frame.tangent = std::move(info.kernel);
  frame.rows = std::move(info.rows);
  return frame;
}

double ChartToManifold(const ManifoldEquations& equations, const ChartFrame& frame,
                       const Eigen::Ref<const Eigen::VectorXd>& t, Eigen::VectorXd& x,
                       const ChartSettings& settings, ChartWorkspace& ws) {
  const int b = static_cast<int>(frame.rows.size());
  const int k = static_cast<int>(frame.tangent.cols());
  ws.Reserve(equations, k);
  const Topology& topology = equations.topology();
  if (x.size() != equations.ambient_dim()) {
    x = frame.centre + frame.tangent * t;
  } else {
    topology.Unwrap(x, frame.centre);  // the iterates stay near c: x - c needs no wrapping
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Chord Newton: the square system's factorisation is reused while the residual shrinks by
  // kChordContraction per iteration (the Jacobian moves little over a step), then refreshed.
  constexpr double kChordContraction = 0.5;
  bool factored = false;
  double previous = kInf;
  for (int it = 0;; ++it) {
    if (factored) {
      equations.Residuals(x, ws.f);
    } else {
      equations.Evaluate(x, ws.f, ws.j);
    }
    const double residual = ws.f.norm();
    if (!std::isfinite(residual)) return kInf;
    for (int i = 0; i < b; ++i) ws.rhs(i) = ws.f(frame.rows[i]);
    ws.step = x - frame.centre;  // scratch until the Newton step is solved
    ws.rhs.tail(k).noalias() = frame.tangent.transpose() * ws.step;
    ws.rhs.tail(k) -= t;
    if (residual < settings.epsilon && ws.rhs.tail(k).norm() < settings.epsilon) {
      topology.Normalise(x);
      return residual;
    }
    if (it >= settings.max_iterations) return kInf;
    if (factored && !(residual < kChordContraction * previous)) {
      equations.Evaluate(x, ws.f, ws.j);  // same x, same F: only the Jacobian is refreshed
      factored = false;
    }
    if (!factored) {
      for (int i = 0; i < b; ++i) ws.square.row(i) = ws.j.row(frame.rows[i]);
      ws.square.bottomRows(k) = frame.tangent.transpose();
      ws.lu.compute(ws.square);
      factored = true;
    }
    ws.step.noalias() = ws.lu.solve(ws.rhs);
    if (!ws.step.allFinite()) return kInf;
    x -= ws.step;
    previous = residual;
  }
}

Eigen::VectorXd ManifoldToChart(const Topology& topology, const ChartFrame& frame,
                                const Eigen::Ref<const Eigen::VectorXd>& x) {
  return frame.tangent.transpose() * topology.Difference(x, frame.centre);
}

double ProjectionError(const Topology& topology, const ChartFrame& frame,
                       const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& t) {
  return (topology.Difference(x, frame.centre) - frame.tangent * t).norm();
}

namespace {

// Distance from p to the tangent space of frame (the affine plane c + span T): with T
// orthonormal, |d|^2 - |T^T d|^2 (d computed once).
double TangentDistance(const Topology& topology, const ChartFrame& frame, const Eigen::VectorXd& p) {
  const Eigen::VectorXd d = topology.Difference(p, frame.centre);
  const double t2 = (frame.tangent.transpose() * d).squaredNorm();
  return std::sqrt(std::max(0.0, d.squaredNorm() - t2));
}

}  // namespace

bool AreNeighbours(const Topology& topology, const ChartFrame& a, const ChartFrame& b,
                   const ChartSettings& settings) {
  if (topology.SquaredDistance(a.centre, b.centre) >= 4 * settings.radius * settings.radius) return false;
  if (TangentDistance(topology, a, b.centre) > settings.error) return false;
  if (TangentDistance(topology, b, a.centre) > settings.error) return false;
  const double det = (a.tangent.transpose() * b.tangent).determinant();
  return std::fabs(det) >= 1 - settings.curvature;
}

int DegreeSign(const ManifoldEquations& equations, const ChartFrame& frame,
               const Eigen::Ref<const Eigen::VectorXd>& x, ChartWorkspace& ws) {
  ws.Reserve(equations, static_cast<int>(frame.tangent.cols()));
  equations.Evaluate(x, ws.f, ws.j);
  return DegreeSignOfJacobian(frame, ws.j, ws);
}

int DegreeSignOfJacobian(const ChartFrame& frame, const Eigen::MatrixXd& jacobian, ChartWorkspace& ws) {
  const int b = static_cast<int>(frame.rows.size());
  const int k = static_cast<int>(frame.tangent.cols());
  for (int i = 0; i < b; ++i) ws.square.row(i) = jacobian.row(frame.rows[i]);
  ws.square.bottomRows(k) = frame.tangent.transpose();
  ws.lu.compute(ws.square);
  const double det = ws.lu.determinant();
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

void OrientLike(const ChartFrame& a, ChartFrame& b) {
  if ((a.tangent.transpose() * b.tangent).determinant() < 0) b.tangent.rightCols(1) *= -1.0;
}

}  // namespace cuik::atlas
