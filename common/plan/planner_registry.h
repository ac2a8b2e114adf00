// Planners by name: `atlasrrt`, `atlasrrtstar`, `atlastrrt`, `astar`, `gbf`, `ccrrt`, `cbirrt`.
// Each planner's .cc registers itself in planner_registry.cc's table (one line per planner).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plan/planner.h"

namespace cuik::plan {

/// The planner called name, or nullptr when there is none.
std::unique_ptr<Planner> MakePlanner(const std::string& name);

/// Names of all planners, in the table's order.
std::vector<std::string> PlannerNames();

}  // namespace cuik::plan
