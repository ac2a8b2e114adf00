// Atlas T-RRT (`atlastrrt`, ALGORITHMS.md §6.7; Jaillet, Cortés and Siméon's T-RRT on the
// AtlasRRT machinery): one tree with a goal bias whose steps must also pass a transition test
// on PlannerOptions::cost. A step that does not raise the cost by more than EPSILON is always
// taken; a step raising it by dc over a length d is taken with probability exp(-dc / (T d)).
// Each accepted rise cools the temperature T by COEF_TEMP^(dc / 10); more than NFAIL_MAX
// refusals in a row heat it by COEF_TEMP. The tree thus follows the valleys of the cost and
// climbs only where it must. Tree nodes keep their configuration's cost.
#pragma once

#include "plan/planner.h"

namespace cuik::plan {

/// The Atlas T-RRT planner. Stateless.
class AtlasTrrt : public Planner {
 public:
  /// See Planner::Plan. Requires options.cost (std::invalid_argument otherwise); reads
  /// options.coef_temp and options.nfail_max.
  PlanResult Plan(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
                  const PlannerOptions& options) const override;

  /// Probability of growing toward the goal (the first iteration always does).
  static constexpr double kGoalBias = 0.05;
  /// Initial temperature (cold: uphill steps are refused until failures heat it).
  static constexpr double kInitialTemperature = 1e-3;
};

}  // namespace cuik::plan
