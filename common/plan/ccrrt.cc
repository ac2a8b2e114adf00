#include "plan/ccrrt.h"

#include "plan/ambient_tree.h"
#include "plan/graph_support.h"

namespace cuik::plan {

PlanResult CcRrtPlanner::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                              const PlannerLimits& limits,
                              const PlannerOptions& /*options*/) const {
  CheckQuery(space, query);
  const Deadline deadline(limits.max_seconds);
  PlanResult result;
  const CountedValidity valid(space, result.stats);
  PlanRandom random(limits.seed);
  atlas::ChartWorkspace ws;
  AmbientTree tree(space.ambient_dim(), 0, space.topology());
  tree.Add(query.start, -1);
  int reached = space.Distance(query.start, query.goal) <= space.delta ? 0 : -1;
  while (reached < 0 && !deadline.Expired() && tree.size() < limits.max_nodes) {
    ++result.stats.iterations;
    const bool to_goal = random.Uniform() < kCcRrtGoalBias;
    const Eigen::VectorXd target = to_goal ? query.goal : SampleAmbient(space, random);
    const int near = tree.Nearest(target);
    const AmbientExtension e =
        ExtendAmbient(space, tree, near, target, AmbientStepRule::kFixedDirection, valid,
                      limits.max_nodes, deadline, ws);
    // A node near the goal counts whatever the sample was.
    if (space.Distance(tree.point(e.last), query.goal) <= space.delta) reached = e.last;
  }
  if (reached >= 0) {
    result.solved = true;
    result.path.points = tree.Branch(reached);
    if (result.path.points.back() != query.goal) result.path.points.push_back(query.goal);
  }
  tree.AppendTo(result.tree);
  result.stats.nodes = tree.size();
  result.stats.seconds = deadline.Elapsed();
  return result;
}

}  // namespace cuik::plan
