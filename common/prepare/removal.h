// Removal of what the position solver does not need (ALGORITHMS.md §6.1 step 1): velocity
// equations, non-system variables no equation uses, and dummy variables that only their own dummy
// equations use (together with those equations).
#pragma once

#include <vector>

#include "prepare/workspace.h"

namespace cuik {

/// Which variables each part of the system uses, over the original indexing.
struct VariableUse {
  std::vector<bool> any;        ///< some equation, matrix equation, the objective or an image
  std::vector<bool> non_dummy;  ///< the above minus dummy-role equations
};

/// Computes the uses of every variable in ws (images of eliminated variables count as uses:
/// the map needs those variables).
VariableUse ComputeUse(const Workspace& ws);

/// Drops scalar and matrix equations of role kVelocity.
void DropVelocityEquations(Workspace& ws);

/// Removes unused variables (status kRemoved, free image) until nothing changes. System variables
/// are always kept.
void RemoveUnused(Workspace& ws);

}  // namespace cuik
