#include "plan/atlas_rrt.h"

#include "plan/atlas_planner_run.h"
#include "plan/tangent_sampler.h"

namespace cuik::plan {
namespace {

// Grows tree toward target from its nearest node; returns the branch and its last node.
struct Growth {
  BranchResult branch;
  int last = -1;
};

Growth GrowToward(AtlasPlannerRun& run, int tree, const Eigen::VectorXd& target, bool on_manifold) {
  const int near = run.trees.Nearest(tree, target);
  BranchRequest rq;
  rq.from = run.trees.node(near).x;
  rq.chart = run.trees.node(near).chart;
  rq.target = target;
  rq.target_on_manifold = on_manifold;
  rq.tree = tree;
  Growth g;
  g.branch = GrowBranch(run.atlas, rq);
  g.last = run.AddBranch(g.branch, near, tree);
  return g;
}

PlanResult OneTree(AtlasPlannerRun& run, bool ambient) {
  while (!run.OutOfBudget()) {
    const bool to_goal = run.iterations++ == 0 || run.rng.Uniform() < AtlasRrt::kGoalBias;
    if (to_goal) {
      const Growth g = GrowToward(run, 0, run.query.goal, true);
      if (g.branch.reached()) return run.Finish(Path{run.FromRoot(g.last)});
      continue;
    }
    const TangentSample s = SampleTarget(run.atlas, 0, ambient, run.rng);
    GrowToward(run, 0, s.x, !s.exploration);
  }
  return run.Finish(std::nullopt);
}

PlanResult TwoTrees(AtlasPlannerRun& run, bool ambient) {
  for (int a = 0; !run.OutOfBudget(); a = 1 - a) {
    const int b = 1 - a;
    Growth g;
    if (run.iterations++ == 0) {
      g = GrowToward(run, a, run.query.goal, true);  // the straight way, first
    } else {
      const TangentSample s = SampleTarget(run.atlas, a, ambient, run.rng);
      g = GrowToward(run, a, s.x, !s.exploration);
    }
    if (g.branch.points.empty() && run.iterations > 1) continue;
    const Eigen::VectorXd end = run.trees.node(g.last).x;
    const Growth c = GrowToward(run, b, end, true);
    if (c.branch.reached()) {
      return run.Finish(a == 0 ? run.Joined(g.last, c.last) : run.Joined(c.last, g.last));
    }
  }
  return run.Finish(std::nullopt);
}

}  // namespace

PlanResult AtlasRrt::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                          const PlannerLimits& limits, const PlannerOptions& options) const {
  AtlasPlannerRun run(space, query, limits, options.bidirectional ? 2 : 1);
  return options.bidirectional ? TwoTrees(run, options.ambient_sampling)
                               : OneTree(run, options.ambient_sampling);
}

}  // namespace cuik::plan
