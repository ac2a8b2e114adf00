// The `.rrt` of a planning job's chosen attempt (PlanOutcome.tree), written as `cuik plan`
// writes its own (plan/tree_format.h).
#pragma once

#include <string>
#include <vector>

#include "cuik/v1/jobs.pb.h"

namespace cuik {

/// Writes outcome's trees to file over the coordinates named by variables (the prepared system's,
/// DUMMIFY=0). Throws std::runtime_error when the tree does not fit the variables.
void WriteRemoteTree(const std::string& file, const v1::PlanOutcome& outcome, const std::vector<std::string>& variables);

}  // namespace cuik
