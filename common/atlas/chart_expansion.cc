#include "atlas/chart_expansion.h"

namespace cuik::atlas {

ExpansionResult ExpandChart(const ManifoldEquations& equations, const ChartFrame& parent,
                            const Eigen::VectorXd& t, const ChartSettings& settings,
                            ChartWorkspace& ws, const PointFilter& valid) {
  ExpansionResult result;
  const double norm = t.norm();
  const double smallest = 1e-3 * settings.radius;
  Eigen::VectorXd x;
  for (double scale = 1.0; scale * norm >= smallest; scale *= 0.9) {
    ++result.attempts;
    result.t = scale * t;
    x.resize(0);  // start every projection from the tangent point itself
    const double residual = ChartToManifold(equations, parent, result.t, x, settings, ws);
    if (!(residual < settings.epsilon)) continue;
    if (ProjectionError(equations.topology(), parent, x, result.t) > settings.error) continue;
    if (!equations.InDomain(x, settings.epsilon) || (valid && !valid(x))) {
      result.status = ExpansionStatus::kOutOfDomain;
      return result;
    }
    std::optional<ChartFrame> frame = MakeChartFrame(equations, x, settings, ws);
    if (!frame) continue;
    OrientLike(parent, *frame);
    if (!AreNeighbours(equations.topology(), parent, *frame, settings)) continue;
    result.frame = std::move(*frame);
    result.status = ExpansionStatus::kNewChart;
    return result;
  }
  result.status = ExpansionStatus::kFailed;
  return result;
}

}  // namespace cuik::atlas
