// CBiRRT (`cbirrt`, Berenson et al.): two trees, rooted at the start and the goal, grown in the
// ambient space with Newton-projected steps whose direction is recomputed after each projection
// (ambient_tree.h, kRecomputed; steps under DELTA/50 stop the extension). Each iteration extends
// one tree toward a uniform sample as far as it goes, then the other tree from its nearest node
// toward the point reached; the trees swap roles every iteration. Solved when the second
// extension comes within DELTA of the first one's last node.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The `cbirrt` planner. Stateless.
class CbiRrtPlanner : public Planner {
 public:
  /// Plans with CBiRRT; limits.max_nodes caps the nodes of both trees together.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query,
                  const PlannerLimits& limits, const PlannerOptions& options) const override;
};

}  // namespace cuik::plan
