// The cautious Gaussian elimination that follows substitution (ALGORITHMS.md §6.1 step 2): an
// equality B is replaced by B - c*A when that cancels every non-linear monomial of another
// equality A, leaves B with fewer terms, and every coefficient of the result is computed exactly
// (so the new system has exactly the same solutions). Typical effect: two loop-closure circles
// with the same quadratic part become a circle and a line.
#pragma once

#include "prepare/workspace.h"

namespace cuik {

/// Applies such reductions until none is left; equations that become constant are checked.
/// Only polynomial equalities of role SYSTEM, COORD or DUMMY take part.
void ReduceSharedNonlinearParts(Workspace& ws);

}  // namespace cuik
