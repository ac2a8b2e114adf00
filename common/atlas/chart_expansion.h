// One step of the continuation, as a pure function of (equations, parent chart, boundary point,
// settings) so that a coordinator can hand it to any worker: map a point of an open chart's
// boundary to the manifold and build the chart there, shrinking the tangent step by 0.9 (down
// to 1e-3 R) while the projection is too far (> E), a chart cannot be built, or the new chart is
// not a neighbour of its parent. A result outside the domain stops the attempt (the parent then
// lies on the frontier of the domain).
#pragma once

#include <Eigen/Dense>
#include <functional>

#include "atlas/chart.h"
#include "atlas/manifold.h"

namespace cuik::atlas {

/// How an expansion ended.
enum class ExpansionStatus {
  kNewChart,     ///< frame holds the new chart
  kOutOfDomain,  ///< the manifold leaves the variables' ranges, inequalities or valid set here
  kFailed,       ///< no scaled step gave a valid neighbouring chart
};

/// Result of ExpandChart.
struct ExpansionResult {
  ExpansionStatus status = ExpansionStatus::kFailed;  ///< outcome
  ChartFrame frame;       ///< the new chart (kNewChart), oriented like the parent
  Eigen::VectorXd t;      ///< the tangent point finally used (in the parent's coordinates)
  int attempts = 0;       ///< projections tried
};

/// An extra validity test of manifold points (collisions, say); empty = always valid. Must be
/// thread-safe when expansions run in parallel.
using PointFilter = std::function<bool(const Eigen::VectorXd&)>;

/// Expands parent from the tangent point t (normally on the sphere of radius R).
ExpansionResult ExpandChart(const ManifoldEquations& equations, const ChartFrame& parent,
                            const Eigen::VectorXd& t, const ChartSettings& settings,
                            ChartWorkspace& ws, const PointFilter& valid = {});

}  // namespace cuik::atlas
