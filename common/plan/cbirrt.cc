#include "plan/cbirrt.h"

#include <algorithm>
#include <utility>

#include "plan/ambient_tree.h"
#include "plan/graph_support.h"

namespace cuik::plan {

PlanResult CbiRrtPlanner::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                               const PlannerLimits& limits,
                               const PlannerOptions& /*options*/) const {
  CheckQuery(space, query);
  const Deadline deadline(limits.max_seconds);
  PlanResult result;
  const CountedValidity valid(space, result.stats);
  PlanRandom random(limits.seed);
  atlas::ChartWorkspace ws;
  AmbientTree trees[2] = {AmbientTree(space.ambient_dim(), 0, space.topology()),
                          AmbientTree(space.ambient_dim(), 1, space.topology())};
  trees[0].Add(query.start, -1);
  trees[1].Add(query.goal, -1);
  int a = 0;  // the tree extended toward the sample this iteration
  int meet[2] = {-1, -1};
  if (space.Distance(query.start, query.goal) <= space.delta) meet[0] = meet[1] = 0;
  const auto nodes = [&] { return trees[0].size() + trees[1].size(); };
  while (meet[0] < 0 && !deadline.Expired() && nodes() < limits.max_nodes) {
    ++result.stats.iterations;
    const Eigen::VectorXd sample = SampleAmbient(space, random);
    AmbientTree& ta = trees[a];
    AmbientTree& tb = trees[1 - a];
    const int budget_a = limits.max_nodes - tb.size();
    const AmbientExtension ea =
        ExtendAmbient(space, ta, ta.Nearest(sample), sample, AmbientStepRule::kRecomputed, valid,
                      budget_a, deadline, ws);
    const Eigen::VectorXd reached = ta.point(ea.last);
    const int budget_b = limits.max_nodes - ta.size();
    const AmbientExtension eb =
        ExtendAmbient(space, tb, tb.Nearest(reached), reached, AmbientStepRule::kRecomputed, valid,
                      budget_b, deadline, ws);
    if (eb.reached) {
      meet[a] = ea.last;
      meet[1 - a] = eb.last;
    }
    a = 1 - a;
  }
  if (meet[0] >= 0) {
    result.solved = true;
    std::vector<Eigen::VectorXd> first = trees[0].Branch(meet[0]);
    std::vector<Eigen::VectorXd> second = trees[1].Branch(meet[1]);
    std::reverse(second.begin(), second.end());
    first.insert(first.end(), second.begin(), second.end());
    result.path.points = std::move(first);
  }
  trees[0].AppendTo(result.tree);
  trees[1].AppendTo(result.tree);
  result.stats.nodes = nodes();
  result.stats.seconds = deadline.Elapsed();
  return result;
}

}  // namespace cuik::plan
