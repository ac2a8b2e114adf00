// A* over charts generated on demand (`astar`, the original's AtlasAStar; ALGORITHMS.md §6.7):
// the nodes are the charts of an Atlas grown from a chart at the start; popping a chart expands
// every external vertex of its polytope (ExpandChart), and its neighbours are reached through
// the midpoint connection of chart_walk.h, whose length is the edge cost (infinite when a point
// on it is invalid: collision or out of the domain). Edges are evaluated lazily: a neighbour is
// queued with the straight distance between the centres (a lower bound of the walk) and the walk
// is made when that entry is popped, so most edges are never walked. The heuristic is the
// Euclidean distance of a centre to the goal. Success when a popped chart covers the goal and a
// walk inside it reaches it. Any k: above ChartSettings::max_vertex_dim the polytopes are
// sampled (chart_polytope.h) and each pop expands a bounded number of border points.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The `astar` planner. Stateless.
class AtlasAStarPlanner : public Planner {
 public:
  /// Plans with A*; limits.max_nodes caps the number of charts.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query,
                  const PlannerLimits& limits, const PlannerOptions& options) const override;
};

}  // namespace cuik::plan
