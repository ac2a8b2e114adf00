// The worker's side of planning jobs: run one attempt of a planner (common/plan) with the task's
// seed and report its path and trees. Stateless apart from the per-thread cache of compiled manifolds.
#pragma once

#include "cuik/v1/work.pb.h"
#include "worker/atlas_expansions.h"
#include "worker/problem_cache.h"

namespace cuik {

/// Runs task's attempt on problem and sets result->plan (path, trees and, for the atlas planners,
/// the atlas text), with the world's collision test and, when the attempt asks, the
/// forward-singularity margin as the validity test. A planner that throws (a query it
/// cannot take) gives an unsolved outcome, so that the attempt is not retried forever. Throws
/// std::runtime_error on a malformed task.
void RunPlanAttempt(const v1::Task& task, const CachedProblem& problem, ManifoldCache& cache, v1::TaskResult* result);

}  // namespace cuik
