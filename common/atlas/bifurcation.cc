#include "atlas/bifurcation.h"

#include <algorithm>
#include <cmath>

namespace cuik::atlas {

bool DegreeChanges(const ManifoldEquations& equations, const ChartFrame& a,
                   const Eigen::VectorXd& b_centre, ChartWorkspace& ws) {
  const int sa = DegreeSign(equations, a, a.centre, ws);
  const int sb = DegreeSign(equations, a, b_centre, ws);
  return sa * sb < 0;
}

namespace {

// The unit right singular vector of the nearly singular square m for its smallest singular value,
// by inverse iteration on m^T m with one LU of m: at a located singular point that value is
// orders of magnitude below the next one, so three iterations converge, at a fraction of the cost
// of a full SVD. The SVD remains for an exactly singular m, where the LU solves overflow.
Eigen::VectorXd SmallestRightSingularVector(const Eigen::MatrixXd& m, Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  lu.compute(m);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(m.cols()).normalized();
  for (int it = 0; it < 3; ++it) {
    v = lu.solve(lu.transpose().solve(v));
    const double norm = v.norm();
    if (!std::isfinite(norm) || norm == 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
      return svd.matrixV().rightCols(1);
    }
    v /= norm;
  }
  return v;
}

// J^+ f. With independent rows (the common case) J^T (J J^T)^-1 f by Cholesky, a few times cheaper
// than the orthogonal decomposition, which remains for rank-deficient or ill-conditioned J
// (redundant rows of matrix equations, points near a singularity).
Eigen::VectorXd MinimumNormStep(const Eigen::MatrixXd& j, const Eigen::VectorXd& f, double threshold) {
  if (j.rows() > 0 && j.rows() <= j.cols()) {
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(j.rows(), j.rows());
    gram.selfadjointView<Eigen::Lower>().rankUpdate(j);
    const Eigen::LLT<Eigen::MatrixXd> llt(gram);
    if (llt.info() == Eigen::Success) {
      const auto d = llt.matrixLLT().diagonal();
      if (d.minCoeff() > 1e-6 * d.maxCoeff()) return j.transpose() * llt.solve(f);
    }
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(j);
  cod.setThreshold(threshold);
  return cod.solve(f);
}

// A bound on |phi(t1) - phi(t2)| / |t1 - t2| for a chart map phi within its ball: the manifold
// there is a graph over the tangent space tilted by less than 60 degrees (sqrt(1 + tan^2) = 2).
constexpr double kMapStretch = 2.0;

}  // namespace

// Bisection, not false position: false position's first tries land next to the singular point,
// where Newton from the far bracket end can reach the other branch and the bracket is then wrong.
// Bisection stops at sqrt(EPSILON)·R, the located point's real accuracy (design-notes.md), and at
// a mapped point that jumped (Newton next to the singular point, reusing its factorisation, can
// land on the other branch): the last point followed is kept.
std::optional<SingularPoint> LocateSingularPoint(const ManifoldEquations& equations,
                                                 const ChartFrame& a,
                                                 const Eigen::VectorXd& b_centre,
                                                 const ChartSettings& settings, ChartWorkspace& ws,
                                                 const SingularSearch& search) {
  const Topology& topology = equations.topology();
  const Eigen::VectorXd tb = ManifoldToChart(topology, a, b_centre);
  const int s0 = search.degree_at_a != 0 ? search.degree_at_a : DegreeSign(equations, a, a.centre, ws);
  double lo = 0.0;
  double hi = 1.0;
  Eigen::VectorXd x = b_centre;  // warm start of every projection: the last point mapped
  Eigen::VectorXd mid_point = b_centre;
  const double length = tb.norm();
  const double tolerance = std::max(settings.epsilon, std::sqrt(settings.epsilon) * settings.radius);
  double last = 1.0;  // s of mid_point
  for (int it = 0; it < 60 && (hi - lo) * length > tolerance; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Eigen::VectorXd t = mid * tb;
    if (!(ChartToManifold(equations, a, t, x, settings, ws) < settings.epsilon)) return std::nullopt;
    // Next to the singular point Newton may land on the other branch: a point much farther from
    // the last one than the tangent step is not followed (the last point is as close as we get).
    if (topology.Distance(x, mid_point) > 4 * std::fabs(mid - last) * length + 1e-3 * settings.radius) break;
    mid_point = x;
    last = mid;
    const int s = DegreeSign(equations, a, x, ws);
    if (s == 0) break;
    (s == s0 ? lo : hi) = mid;
    // x is an end of the bracket; whatever point is returned is the image of a bracket point, at
    // most kMapStretch times farther from x than the bracket is long.
    const double u = kMapStretch * (hi - lo) * length;
    if (search.known && u <= settings.radius / 4 && search.known(x, u)) return std::nullopt;
  }
  SingularPoint p;
  p.x = mid_point;
  const int b = static_cast<int>(a.rows.size());
  const int k = static_cast<int>(a.tangent.cols());
  equations.Evaluate(p.x, ws.f, ws.j);
  for (int i = 0; i < b; ++i) ws.square.row(i) = ws.j.row(a.rows[i]);
  ws.square.bottomRows(k) = a.tangent.transpose();
  p.null_vector = SmallestRightSingularVector(ws.square, ws.lu);
  return p;
}

bool ProjectToManifold(const ManifoldEquations& equations, Eigen::VectorXd& x,
                       const ChartSettings& settings, ChartWorkspace& ws) {
  ws.Reserve(equations, settings.k);
  for (int it = 0;; ++it) {
    equations.Evaluate(x, ws.f, ws.j);
    const double residual = ws.f.norm();
    if (!std::isfinite(residual)) return false;
    if (residual < settings.epsilon) {
      equations.topology().Normalise(x);
      return true;
    }
    if (it >= settings.max_iterations) return false;
    x -= MinimumNormStep(ws.j, ws.f, settings.epsilon / 100);
  }
}

std::vector<ChartFrame> BranchCharts(const ManifoldEquations& equations, const SingularPoint& p,
                                     const ChartSettings& settings, ChartWorkspace& ws) {
  std::vector<ChartFrame> out;
  for (double side : {1.0, -1.0}) {
    for (double h = settings.radius / 2; h > settings.radius / 10; h /= 2) {
      Eigen::VectorXd x = p.x + side * h * p.null_vector;
      if (!ProjectToManifold(equations, x, settings, ws)) continue;
      if (equations.topology().Distance(x, p.x) < h / 4) continue;  // fell back onto the singular point
      std::optional<ChartFrame> frame = MakeChartFrame(equations, x, settings, ws);
      if (!frame) continue;
      out.push_back(std::move(*frame));
      break;
    }
  }
  return out;
}

}  // namespace cuik::atlas
