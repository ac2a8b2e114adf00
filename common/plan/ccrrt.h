// cc-RRT (`ccrrt`): one RRT grown from the start in the ambient space (ALGORITHMS.md §6.7),
// every step of DELTA along the initial direction toward the sample projected onto the manifold
// with Newton (ambient_tree.h, kFixedDirection). Samples are uniform in the variables' box, or
// the goal with probability kCcRrtGoalBias; solved when a node comes within DELTA of the goal.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// Probability of aiming an iteration at the goal.
inline constexpr double kCcRrtGoalBias = 0.05;

/// The `ccrrt` planner. Stateless.
class CcRrtPlanner : public Planner {
 public:
  /// Plans with cc-RRT; limits.max_nodes caps the tree.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query,
                  const PlannerLimits& limits, const PlannerOptions& options) const override;
};

}  // namespace cuik::plan
