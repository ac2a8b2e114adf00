// T-RRT's cost over configurations from a system's search criterion: the `[SEARCH] MIN`
// expression of a `.cuik` problem, or, for a world, the sum of its `avoid limits` terms (the
// equation generator puts them in the same criterion, FORMATS.md §2.5). Evaluated on the points
// of the system it is given (the simplified one, whose preparation rewrites the criterion).
#pragma once

#include "plan/planner.h"
#include "system/system.h"

namespace cuik::plan {

/// True when system has a criterion to minimise (some term or a constant).
bool HasObjective(const System& system);

/// The criterion of system as a function of its variables (a self-contained copy). A system
/// without criterion gives the constant 0.
CostFunction ObjectiveCost(const System& system);

}  // namespace cuik::plan
