// The worker's side of atlas jobs: run a task's chart expansions (common/atlas/chart_expansion.h)
// and report each outcome. Stateless apart from a per-thread cache of compiled manifolds.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "atlas/chart.h"
#include "atlas/manifold.h"
#include "cuik/v1/work.pb.h"
#include "singular/forward_measure.h"
#include "worker/problem_cache.h"

namespace cuik {

/// Compiled equations of the problems a thread has expanded charts of or planned on, by problem
/// hash, their singularity measures, and the scratch space of the chart maps. One per thread.
class ManifoldCache {
 public:
  /// The equations of problem (compiled on first use).
  const atlas::ManifoldEquations& Get(const std::string& hash, const CachedProblem& problem);
  /// The forward-singularity measure of problem for margin's inputs (built on first use: its
  /// Newton samples cost more than a short planning attempt). Throws as MeasureOf.
  std::shared_ptr<const singular::ForwardSingularityMeasure> Measure(const std::string& hash, const CachedProblem& problem,
                                                                     const v1::SingularMargin& margin);
  /// The thread's Newton scratch space.
  atlas::ChartWorkspace& workspace() { return ws_; }

 private:
  static constexpr size_t kCapacity = 4;
  std::map<std::string, std::unique_ptr<atlas::ManifoldEquations>> entries_;
  // By problem hash and serialized SingularMargin.
  std::map<std::string, std::shared_ptr<const singular::ForwardSingularityMeasure>> measures_;
  atlas::ChartWorkspace ws_;
};

/// Runs every expansion of task on problem and appends its outcome to result, in order. Throws
/// std::runtime_error on a malformed task (sizes that do not match the problem).
void RunExpansions(const v1::Task& task, const CachedProblem& problem, ManifoldCache& cache,
                   v1::TaskResult* result);

}  // namespace cuik
