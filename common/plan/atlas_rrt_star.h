// AtlasRRT* (`atlasrrtstar`, ALGORITHMS.md §6.7; Jaillet and Porta, RAS 2013): one tree grown as
// AtlasRRT's, but every new node takes as parent the node within r = GAMMA (log n / n)^(1/k)
// (at least DELTA) that reaches it most cheaply by an on-manifold connection through the atlas,
// and then offers itself as a cheaper parent to those neighbours (rewiring; the cost change is
// propagated to their descendants). Runs MAX_PLANNING_ITERATIONS iterations (or until a time or
// node limit) even after the goal is reached, so the path keeps shortening; GAMMA <= 0 stops at
// the first path. Branches grow as far as AtlasRRT's; each of their points is wired as above.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The AtlasRRT* planner. Stateless.
class AtlasRrtStar : public Planner {
 public:
  /// See Planner::Plan. Reads options.gamma; the tree is always one (rooted at the start).
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
                  const PlannerOptions& options) const override;

  /// Probability of growing toward the goal while it is not reached (the first iteration does).
  static constexpr double kGoalBias = 0.05;
};

}  // namespace cuik::plan
