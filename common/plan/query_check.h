// The check every planner makes of its query before it starts.
#pragma once

#include "plan/constrained_space.h"
#include "plan/planner.h"

namespace cuik::plan {

/// Throws std::invalid_argument unless start and goal have the space's dimension, satisfy the
/// equations to EPSILON, are valid (domain, collisions) and admit a chart (not singular).
void CheckQuery(const ConstrainedSpace& space, const PlanQuery& query);

}  // namespace cuik::plan
