// AtlasRRT (`atlasrrt`, ALGORITHMS.md §6.7; Jaillet and Porta, IEEE T-RO 2013): an RRT whose
// branches grow through an atlas built lazily along them, with tangent sampling in the charts of
// the tree. One tree with a goal bias, or (PlannerOptions::bidirectional, BI_RRT) two trees
// rooted at start and goal: each iteration extends one toward a sample, then grows the other
// toward the new branch's end; a connection ends the search, and the trees swap roles.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The AtlasRRT planner. Stateless.
class AtlasRrt : public Planner {
 public:
  /// See Planner::Plan. Reads options.bidirectional and options.ambient_sampling (samples
  /// uniform in the variables' box instead of in the tree's charts).
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
                  const PlannerOptions& options) const override;

  /// Probability of growing toward the goal in one-tree mode (the first iteration always does).
  static constexpr double kGoalBias = 0.05;
};

}  // namespace cuik::plan
