#include "plan/atlas_planner_run.h"

#include <stdexcept>
#include <string>

namespace cuik::plan {
AtlasPlannerRun::AtlasPlannerRun(const ConstrainedSpace& space, const PlanQuery& q,
                                 const PlannerLimits& l, int tree_count)
    : atlas(space), trees(space.ambient_dim(), space.topology()), rng(l.seed), query(q), limits(l),
      begin_(std::chrono::steady_clock::now()) {
  CheckQuery(space, q);
  root[0] = trees.Add(q.start, -1, 0, atlas.ChartAt(q.start, -1, 0), 0);
  if (tree_count == 2) root[1] = trees.Add(q.goal, -1, 1, atlas.ChartAt(q.goal, -1, 1), 0);
}

double AtlasPlannerRun::Seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
}

bool AtlasPlannerRun::OutOfBudget() const {
  return trees.size() >= limits.max_nodes || Seconds() >= limits.max_seconds;
}

int AtlasPlannerRun::AddBranch(const BranchResult& branch, int parent, int tree) {
  for (const BranchPoint& p : branch.points)
    parent = trees.Add(p.x, parent, tree, p.chart, trees.node(parent).cost + p.step);
  return parent;
}

std::vector<Eigen::VectorXd> AtlasPlannerRun::FromRoot(int node) const {
  std::vector<Eigen::VectorXd> points;
  for (int id : trees.FromRoot(node)) points.push_back(trees.node(id).x);
  return points;
}

Path AtlasPlannerRun::Joined(int node0, int node1) const {
  Path path{FromRoot(node0)};
  std::vector<Eigen::VectorXd> back = FromRoot(node1);
  if (!back.empty() && back.back() == path.points.back()) back.pop_back();
  path.points.insert(path.points.end(), back.rbegin(), back.rend());
  return path;
}

PlanResult AtlasPlannerRun::Finish(std::optional<Path> path) {
  PlanResult r;
  r.solved = path.has_value();
  if (path) r.path = std::move(*path);
  r.stats.iterations = iterations;
  r.stats.nodes = trees.size();
  r.stats.charts = atlas.atlas().size();
  r.stats.collision_checks = atlas.validity_checks();
  r.tree = trees.Release();
  r.atlas = atlas.Release();
  r.stats.seconds = Seconds();
  return r;
}

}  // namespace cuik::plan
