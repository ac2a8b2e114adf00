#include "plan/atlas_planner_run.h"

#include <stdexcept>
#include <string>

namespace cuik::plan {
namespace {

void CheckPoint(const ConstrainedSpace& space, const Eigen::VectorXd& x, const char* what) {
  const std::string name = what;
  if (x.size() != space.ambient_dim())
    throw std::invalid_argument("the " + name + " has " + std::to_string(x.size()) + " values, the space " +
                                std::to_string(space.ambient_dim()));
  Eigen::VectorXd f(space.equations->rows());
  space.equations->Residuals(x, f);
  if (!(f.norm() <= space.chart.epsilon))
    throw std::invalid_argument("the " + name + " is not on the manifold (residual " + std::to_string(f.norm()) + ")");
  if (!space.IsValid(x))
    throw std::invalid_argument("the " + name + " is not valid (outside the ranges or inequalities, or in collision)");
  atlas::ChartWorkspace ws;
  std::string why;
  if (!atlas::MakeChartFrame(*space.equations, x, space.chart, ws, &why))
    throw std::invalid_argument("no chart at the " + name + ": " + why);
}

}  // namespace

void CheckQuery(const ConstrainedSpace& space, const PlanQuery& query) {
  CheckPoint(space, query.start, "start");
  CheckPoint(space, query.goal, "goal");
}

AtlasPlannerRun::AtlasPlannerRun(const ConstrainedSpace& space, const PlanQuery& q,
                                 const PlannerLimits& l, int tree_count)
    : atlas(space), trees(space.ambient_dim()), rng(l.seed), query(q), limits(l),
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
