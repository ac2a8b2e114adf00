// Growing a branch on the manifold through the planner's atlas (ALGORITHMS.md §6.7): from a
// point, steps of DELTA in the tangent coordinates of the current chart toward the target's
// projection, each mapped to the manifold with ChartToManifold. A step is accepted when the
// projection converged with error below E, the tangent step is at least 1 - CE times the ambient
// step (curvature), the point is valid (domain, inequalities, collisions), the optional
// transition test passes and the point is nearer the target than the previous one. A step that
// leaves the chart's ball of radius R or fails the chart tests starts a new chart at the last
// accepted point (lazy chart creation); a step that leaves the chart's polytope continues in the
// chart covering the new point. Any other failure blocks the branch. The points are returned,
// not added to a tree: the caller decides (AtlasRRT adds all, RRT* connections add none).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <limits>
#include <vector>

#include "plan/planner_atlas.h"

namespace cuik::plan {

/// T-RRT's transition test of a step from one point to the next (of the given length).
using TransitionTest = std::function<bool(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                          double length)>;

/// What to grow.
struct BranchRequest {
  Eigen::VectorXd from;   ///< start point (on the manifold, valid)
  int chart = -1;         ///< a chart covering from (-1: found or created)
  Eigen::VectorXd target;  ///< where to go (on the manifold or not)
  bool target_on_manifold = false;  ///< reaching it snaps the last point onto it exactly
  int tree = 0;           ///< owner of the charts created
  double max_length = std::numeric_limits<double>::infinity();  ///< stop after this length
  TransitionTest transition;  ///< optional extra acceptance test of each step
};

/// Why a branch stopped.
enum class BranchEnd {
  kReached,       ///< at the target
  kMaxLength,     ///< max_length grown
  kNoProgress,    ///< the next point would not be nearer the target (also: tangent target reached)
  kInvalid,       ///< the next point is out of the domain or in collision
  kTransition,    ///< the transition test refused the step
  kNoChart,       ///< no chart could be built or followed (singular region, high curvature)
};

/// One accepted point.
struct BranchPoint {
  Eigen::VectorXd x;  ///< on the manifold
  int chart = -1;     ///< chart it was reached in
  double step = 0;    ///< ambient distance from the previous point
};

/// A grown branch.
struct BranchResult {
  std::vector<BranchPoint> points;  ///< accepted points, from excluded
  BranchEnd end = BranchEnd::kNoProgress;  ///< why it stopped
  int start_chart = -1;             ///< the chart the branch started in
  double length = 0;                ///< sum of the steps
  /// True when the target was reached.
  bool reached() const { return end == BranchEnd::kReached; }
};

/// Grows a branch from request.from toward request.target, creating charts in atlas as needed.
BranchResult GrowBranch(PlannerAtlas& atlas, const BranchRequest& request);

}  // namespace cuik::plan
