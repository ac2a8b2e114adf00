#include "worker/plan_attempts.h"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "plan/objective_cost.h"
#include "plan/planner_registry.h"
#include "proto/plan_convert.h"
#include "proto/singular_convert.h"

namespace cuik {
namespace {

Eigen::VectorXd Vector(const google::protobuf::RepeatedField<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
}

std::vector<std::string> VariableNames(const System& system) {
  std::vector<std::string> names;
  for (const Variable& v : system.variables) names.push_back(v.name);
  return names;
}

}  // namespace

void RunPlanAttempt(const v1::Task& task, const CachedProblem& problem, ManifoldCache& cache, v1::TaskResult* result) {
  const v1::PlanAttempt& a = task.attempt();
  const Params& params = problem.ready.params;
  plan::ConstrainedSpace space;
  space.equations = &cache.Get(task.problem_hash(), problem);
  space.chart = atlas::AtlasOptionsFromParams(params).chart;
  space.chart.k = static_cast<int>(task.manifold_dimension());
  space.delta = params.delta;
  space.sampling_radius = params.sr;
  space.valid = problem.valid;  // the world's collision test at every DELTA step, as `cuik plan`
  if (a.has_avoid_singularities())  // and the margin of --avoid-singularities (built as the client's)
    space.valid = WithMargin(space.valid, cache.Measure(task.problem_hash(), problem, a.avoid_singularities()),
                             a.avoid_singularities().margin());
  const int m = space.ambient_dim();
  if (a.start_size() != m || a.goal_size() != m || space.chart.k <= 0 || space.chart.k >= m)
    throw std::runtime_error("malformed planning task");
  const std::unique_ptr<plan::Planner> planner = plan::MakePlanner(a.planner());
  if (!planner) throw std::runtime_error("unknown planner '" + a.planner() + "'");
  plan::PlannerLimits limits;
  limits.max_seconds = a.max_seconds() > 0 ? a.max_seconds() : params.max_planning_time;
  limits.max_nodes = params.max_nodes_rrt;
  limits.max_iterations = params.max_planning_iterations;
  limits.seed = a.seed();
  plan::PlannerOptions options;
  options.bidirectional = params.bi_rrt;
  options.ambient_sampling = params.sampling == Sampling::kAmbient;
  options.gamma = params.gamma;
  options.beta = params.beta;
  options.coef_temp = params.coef_temp;
  options.nfail_max = params.nfail_max;
  if (plan::HasObjective(problem.ready.prepared.system)) options.cost = plan::ObjectiveCost(problem.ready.prepared.system);
  v1::PlanOutcome* out = result->mutable_plan();
  out->set_seed(a.seed());
  try {
    const plan::PlanResult r = planner->Plan(space, {Vector(a.start()), Vector(a.goal())}, limits, options);
    out->set_solved(r.solved);
    if (r.solved)
      for (const Eigen::VectorXd& x : r.path.points) out->mutable_path()->Add(x.data(), x.data() + x.size());
    out->set_nodes(static_cast<uint32_t>(r.stats.nodes));
    out->set_charts(static_cast<uint32_t>(r.stats.charts));
    out->set_seconds(r.stats.seconds);
    out->set_length(plan::PathLength(r.path, space.equations->topology()));
    *out->mutable_tree() = ToProto(r.tree);
    if (r.atlas) out->set_atlas_text(atlas::AtlasText(*r.atlas, VariableNames(problem.ready.prepared.system)));
  } catch (const std::exception& e) {
    spdlog::warn("planning attempt {} ({}) failed: {}", a.seed(), a.planner(), e.what());
    out->set_solved(false);
    out->clear_path();
  }
}

}  // namespace cuik
