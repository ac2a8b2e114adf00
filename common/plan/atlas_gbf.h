// Greedy best-first search over charts (`gbf`, the original's AtlasGBF; ALGORITHMS.md §6.7): a
// heap of charts keyed by the distance of their centre to the goal times BETA^(times the chart
// was penalised). Each pop walks from the chart's centre toward a random point of its ball's
// boundary not yet covered by another chart (chart_walk.h) and starts a chart at the end; a walk
// that is blocked (collision, domain, chart map) or a chart that cannot be built penalises the
// popped chart. Success when a popped chart covers the goal and a walk inside it reaches it.
// Charts need no polytope here (coverage is tested against the other centres), so any manifold
// dimension works; the returned atlas holds the charts without polytopes. Above
// ChartSettings::max_vertex_dim (k > 4 by default) a chart's first walk heads for the goal and
// every walk, blocked or not, penalises the popped chart: a ball of radius R in many dimensions
// needs thousands of neighbours to be covered, and a chart left at its key would keep spawning
// random neighbours farther from the goal than itself (planar_loop20: 13,515 charts in 10 s and
// 1 of 3 seeds solved, against a median of 2,871 charts and 5 of 5 with the penalty).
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
