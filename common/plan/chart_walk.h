// The local connection of the chart-graph planners: a straight line in one chart's tangent
// coordinates, walked in steps of DELTA, every point mapped to the manifold with the chart map
// and checked (residual, projection error E, ambient step <= 2 DELTA, validity). Also the test
// "this point lies in that chart" that decides when A* and GBF may finish.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "atlas/chart.h"
#include "plan/constrained_space.h"
#include "plan/graph_support.h"

namespace cuik::plan {

/// Where a walk got to.
struct ChartWalk {
  std::vector<Eigen::VectorXd> points;  ///< the points reached after the origin, in order
  bool complete = false;                ///< the target tangent point was reached
  double length = 0;                    ///< sum of the ambient steps from the origin
};

/// Walks in frame from x0 (on the manifold, in the chart) toward the tangent point t1, steps of
/// at most space.delta in tangent coordinates. Stops at the first point that cannot be mapped
/// (residual > EPSILON, farther than E from its tangent point), makes an ambient step longer
/// than 2 DELTA, or is not valid; points holds the accepted ones.
ChartWalk WalkInChart(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                      const Eigen::VectorXd& x0, const Eigen::VectorXd& t1,
                      const CountedValidity& valid, atlas::ChartWorkspace& ws);

/// The connection of two neighbouring charts a and b through their midpoint: a walk in a from
/// its centre to half of b's centre in a's coordinates, then a walk in b to its centre. Points
/// exclude a's centre and end at b's centre; empty (complete = false) when either part fails.
ChartWalk ConnectCentres(const ConstrainedSpace& space, const atlas::ChartFrame& a,
                         const atlas::ChartFrame& b, const CountedValidity& valid,
                         atlas::ChartWorkspace& ws);

/// True when x is within E of frame's tangent space and its tangent coordinates lie in the ball
/// of radius R.
bool ChartCovers(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                 const Eigen::Ref<const Eigen::VectorXd>& x);

/// A walk from frame's centre to x inside the chart, ending exactly at x: complete when the walk
/// to x's tangent point succeeds and its last point is within DELTA of x.
ChartWalk WalkToPoint(const ConstrainedSpace& space, const atlas::ChartFrame& frame,
                      const Eigen::VectorXd& x, const CountedValidity& valid,
                      atlas::ChartWorkspace& ws);

}  // namespace cuik::plan
