// `cuik check problem problem_path.sol`: every point of a path satisfies the equations to the
// tolerance, lies in the domain, is collision-free, and consecutive points are at most a few
// DELTA apart (in the planner's coordinates), so that checking the points checks the path.
#pragma once

#include <string>

#include "client/problem_loader.h"
#include "client/singular_margin.h"

namespace cuik {

/// True when file names a path (ends in `_path.sol`, `_path_s.sol` or `_traj.sol`).
bool IsPathFile(const std::string& file);

/// Checks the path in file against the problem of request; prints one line per failing point
/// and a summary. tolerance <= 0 means EPSILON. Steps longer than max_step_deltas * DELTA fail.
/// With singular->inputs, also prints the smallest forward-singularity measure along the path
/// and fails points below singular->margin. Returns the exit code: 0 when every check passes, 1
/// otherwise.
int CheckPathFile(const ProblemRequest& request, const std::string& file, double tolerance,
                  double max_step_deltas = 3, const SingularMarginOptions* singular = nullptr);

}  // namespace cuik
