// Tangent-bundle RRT-Connect (`tbrrtconnect`; in the spirit of OMPL's TangentBundle state space
// with RRTConnect, Kingston, Moll and Kavraki, IJRR 2019): two trees rooted at the start and the
// goal. Each iteration EXTENDs one tree from its nearest node toward a uniform ambient sample by
// at most kExtendLength (in units of R), then CONNECTs the other tree from its nearest node
// toward the new node, greedily, until blocked or within DELTA of it (solved); the trees then
// swap roles. Steps of DELTA go along the tangent space (the direction to the target with its
// normal part removed) and are projected by chord Newton with the Jacobian factored at an anchor
// (manifold_stepper.h), re-anchored at the current point when a projection gets slow. A step is
// accepted when the projection converged (||F|| < EPSILON), the ambient step is between DELTA/50
// and 2 DELTA, the point is nearer the target and valid (domain, collisions); the first rejected
// step ends the extension. Nearest nodes come from a kd-tree family (nearest_neighbours.h). No
// atlas is kept.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The `tbrrtconnect` planner. Stateless.
class TangentRrtConnect : public Planner {
 public:
  /// See Planner::Plan; limits.max_nodes caps the nodes of both trees together.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
                  const PlannerOptions& options) const override;

  /// Longest EXTEND toward a sample, in units of R (the chart radius).
  static constexpr double kExtendLength = 15.0;
  /// Every kIndexStride-th point of an extension (and its last) may start later extensions.
  static constexpr int kIndexStride = 8;
  /// Steps taken with one anchor before re-anchoring regardless of the projections' speed.
  static constexpr int kMaxAnchorSteps = 16;
  /// A projection needing more chord iterations than this re-anchors at the new point.
  static constexpr int kSlowProjection = 3;
};

}  // namespace cuik::plan
