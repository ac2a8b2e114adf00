#include "plan/chart_walk.h"

#include <algorithm>
#include <cmath>

namespace cuik::plan {

ChartWalk WalkInChart(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                      const Eigen::VectorXd& x0, const Eigen::VectorXd& t1,
                      const CountedValidity& valid, atlas::ChartWorkspace& ws) {
  ChartWalk walk;
  const atlas::Topology& topology = space.topology();
  const Eigen::VectorXd t0 = atlas::ManifoldToChart(topology, frame, x0);
  const double span = (t1 - t0).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / space.delta)));
  Eigen::VectorXd previous = x0;
  Eigen::VectorXd t_previous = t0;
  for (int s = 1; s <= steps; ++s) {
    const Eigen::VectorXd t = t0 + (t1 - t0) * (static_cast<double>(s) / steps);
    // Continuation: start Newton from the previous point moved along the tangent step.
    Eigen::VectorXd x = previous + frame.tangent * (t - t_previous);
    const double residual = atlas::ChartToManifold(*space.equations, frame, t, x, space.chart, ws);
    if (!(residual <= space.chart.epsilon)) return walk;
    if (atlas::ProjectionError(topology, frame, x, t) > space.chart.error) return walk;
    const double step = topology.Distance(x, previous);
    if (step > 2 * space.delta) return walk;
    if (!valid(x)) return walk;
    walk.length += step;
    walk.points.push_back(x);
    previous = x;
    t_previous = t;
  }
  walk.complete = true;
  return walk;
}

ChartWalk ConnectCentres(const ConstrainedSpace& space, const atlas::ChartFrame& a,
                         const atlas::ChartFrame& b, const CountedValidity& valid,
                         atlas::ChartWorkspace& ws) {
  const Eigen::VectorXd half = atlas::ManifoldToChart(space.topology(), a, b.centre) / 2;
  ChartWalk first = WalkInChart(space, a, a.centre, half, valid, ws);
  if (!first.complete) return {};
  const Eigen::VectorXd middle = first.points.empty() ? a.centre : first.points.back();
  ChartWalk second =
      WalkInChart(space, b, middle, Eigen::VectorXd::Zero(b.tangent.cols()), valid, ws);
  if (!second.complete || second.points.empty()) return {};
  // The last point is the centre up to Newton's tolerance: use the centre itself so that
  // consecutive edges share their endpoints exactly.
  second.points.back() = b.centre;
  first.points.insert(first.points.end(), second.points.begin(), second.points.end());
  first.length += second.length;
  return first;
}

bool ChartCovers(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                 const Eigen::Ref<const Eigen::VectorXd>& x) {
  const atlas::Topology& topology = space.topology();
  const Eigen::VectorXd d = topology.any() ? topology.Difference(x, frame.centre) : Eigen::VectorXd(x - frame.centre);
  if (d.norm() > 2 * space.chart.radius + space.chart.error) return false;
  const Eigen::VectorXd t = frame.tangent.transpose() * d;
  return t.norm() <= space.chart.radius && (d - frame.tangent * t).norm() <= space.chart.error;
}

ChartWalk WalkToPoint(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                      const Eigen::VectorXd& x, const CountedValidity& valid,
                      atlas::ChartWorkspace& ws) {
  const atlas::Topology& topology = space.topology();
  ChartWalk walk =
      WalkInChart(space, frame, frame.centre, atlas::ManifoldToChart(topology, frame, x), valid, ws);
  if (!walk.complete) return walk;
  if (walk.points.empty() || topology.Distance(walk.points.back(), x) > space.delta) {
    walk.complete = false;
    return walk;
  }
  const Eigen::VectorXd before =
      walk.points.size() > 1 ? walk.points[walk.points.size() - 2] : frame.centre;
  walk.length += topology.Distance(x, before) - topology.Distance(walk.points.back(), before);
  walk.points.back() = x;
  return walk;
}

}  // namespace cuik::plan
