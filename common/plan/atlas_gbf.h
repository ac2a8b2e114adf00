// Greedy best-first search over charts (`gbf`, the original's AtlasGBF; ALGORITHMS.md §6.7): a
// heap of charts keyed by the distance of their centre to the goal times BETA^(times the chart
// was penalised). Each pop walks from the chart's centre toward a random point of its ball's
// boundary not yet covered by another chart (chart_walk.h) and starts a chart at the end; a walk
// that is blocked (collision, domain, chart map) or a chart that cannot be built penalises the
// popped chart. Success when a popped chart covers the goal and a walk inside it reaches it.
// Charts need no polytope here (coverage is tested against the other centres), so any manifold
// dimension works; the returned atlas holds the charts without polytopes.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The `gbf` planner (reads options.beta). Stateless.
class AtlasGbfPlanner : public Planner {
 public:
  /// Plans with greedy best-first search; limits.max_nodes caps the number of charts.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query,
                  const PlannerLimits& limits, const PlannerOptions& options) const override;
};

}  // namespace cuik::plan
