#include "worker/atlas_expansions.h"

#include <stdexcept>

#include "atlas/atlas_builder.h"
#include "atlas/chart_expansion.h"
#include "proto/atlas_convert.h"
#include "proto/singular_convert.h"

namespace cuik {

const atlas::ManifoldEquations& ManifoldCache::Get(const std::string& hash, const CachedProblem& problem) {
  auto it = entries_.find(hash);
  if (it != entries_.end()) return *it->second;
  if (entries_.size() >= kCapacity) entries_.erase(entries_.begin());
  auto equations = std::make_unique<atlas::ManifoldEquations>(problem.ready.prepared.system);
  return *entries_.emplace(hash, std::move(equations)).first->second;
}

std::shared_ptr<const singular::ForwardSingularityMeasure> ManifoldCache::Measure(const std::string& hash,
                                                                                const CachedProblem& problem,
                                                                                const v1::SingularMargin& margin) {
  const std::string key = hash + '\0' + margin.SerializeAsString();
  auto it = measures_.find(key);
  if (it != measures_.end()) return it->second;
  if (measures_.size() >= kCapacity) measures_.erase(measures_.begin());
  return measures_.emplace(key, MeasureOf(problem.ready.prepared.system, margin)).first->second;
}

void RunExpansions(const v1::Task& task, const CachedProblem& problem, ManifoldCache& cache,
                   v1::TaskResult* result) {
  const atlas::ManifoldEquations& equations = cache.Get(task.problem_hash(), problem);
  atlas::ChartSettings settings = atlas::AtlasOptionsFromParams(problem.ready.params).chart;
  settings.k = static_cast<int>(task.manifold_dimension());
  const int m = equations.ambient_dim();
  if (settings.k <= 0 || settings.k >= m) throw std::runtime_error("atlas task with a bad manifold dimension");
  for (const v1::ChartExpansion& e : task.expansions()) {
    atlas::ChartFrame parent;
    if (!FromProto(e.parent(), m, settings.k, &parent) || e.t_size() != settings.k)
      throw std::runtime_error("malformed chart expansion");
    const Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(e.t().data(), settings.k);
    // The world's collision test (when the problem ships one), as the local atlas applies it.
    const atlas::ExpansionResult r = atlas::ExpandChart(equations, parent, t, settings, cache.workspace(), problem.valid);
    *result->add_expansions() = ToProto(e.index(), r);
  }
}

}  // namespace cuik
