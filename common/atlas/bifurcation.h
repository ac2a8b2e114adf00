// Bifurcations of the manifold met by the continuation (ALGORITHMS.md §6.6): the degree
// sign(det([J_B; T^T])) with a common frame changes between two charts on opposite sides of a
// singular point. The point is located by bisection along the segment between them in the first
// chart's coordinates, and the branch through it that the atlas did not follow is reached along
// the null vector of [J_B; T^T] there.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <optional>
#include <vector>

#include "atlas/chart.h"
#include "atlas/manifold.h"

namespace cuik::atlas {

/// A located singular point.
struct SingularPoint {
  Eigen::VectorXd x;            ///< on the manifold, where det([J_B; T^T]) changes sign
  Eigen::VectorXd null_vector;  ///< unit right null vector of [J_B(x); T^T]
};

/// True when the degrees of the charts at a.centre and b_centre differ, both measured with a's
/// frame.
bool DegreeChanges(const ManifoldEquations& equations, const ChartFrame& a,
                   const Eigen::VectorXd& b_centre, ChartWorkspace& ws);

/// What the caller already knows, to spare work in LocateSingularPoint.
struct SingularSearch {
  /// sign(det([J_B(c_a); T_a^T])) when known (the chart's stored degree); 0: computed.
  int degree_at_a = 0;
  /// known(x, u): true when the singular point is already recorded if it lies within u of x
  /// (a singular chart closer than the caller's threshold minus u). Asked as the bracket shrinks,
  /// with u bounding the distance from x to any point the bisection could still return, so the
  /// search stops early exactly when its result would be discarded. Empty: never asked.
  std::function<bool(const Eigen::VectorXd& x, double u)> known;
};

/// Bisects s in [0, 1] along t(s) = s T_a^T (b_centre - c_a), each point mapped to the manifold
/// with a's chart map, for the sign change of the degree, until the bracket is sqrt(EPSILON)·R
/// long or a mapped point jumps away from the last one. nullopt when a projection fails or
/// search.known says the point is already recorded.
std::optional<SingularPoint> LocateSingularPoint(const ManifoldEquations& equations,
                                                 const ChartFrame& a,
                                                 const Eigen::VectorXd& b_centre,
                                                 const ChartSettings& settings, ChartWorkspace& ws,
                                                 const SingularSearch& search = {});

/// Minimum-norm Newton (x <- x - J^+ F) from x until ||F|| < epsilon; false when it diverges.
bool ProjectToManifold(const ManifoldEquations& equations, Eigen::VectorXd& x,
                       const ChartSettings& settings, ChartWorkspace& ws);

/// Points on the manifold near p.x on both sides along its null vector (steps R/2, R/4, R/8 are
/// tried on each side), where charts of the other branch can be built. Deterministic.
std::vector<ChartFrame> BranchCharts(const ManifoldEquations& equations, const SingularPoint& p,
                                     const ChartSettings& settings, ChartWorkspace& ws);

}  // namespace cuik::atlas
