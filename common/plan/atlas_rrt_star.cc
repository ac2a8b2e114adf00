#include "plan/atlas_rrt_star.h"

#include <algorithm>
#include <cmath>

#include "plan/atlas_planner_run.h"
#include "plan/tangent_sampler.h"

namespace cuik::plan {
namespace {

class RrtStar {
 public:
  RrtStar(AtlasPlannerRun& run, double gamma, bool ambient)
      : run_(run), gamma_(gamma), ambient_(ambient) {
    via_.emplace_back();
    children_.emplace_back();
  }

  PlanResult Run() {
    const int max_iterations = run_.limits.max_iterations;
    while (!run_.OutOfBudget() && run_.iterations < max_iterations) {
      if (gamma_ <= 0 && goal_ >= 0) break;
      const bool to_goal = goal_ < 0 && (run_.iterations == 0 || run_.rng.Uniform() < AtlasRrtStar::kGoalBias);
      ++run_.iterations;
      Eigen::VectorXd target = run_.query.goal;
      bool on_manifold = true;
      if (!to_goal) {
        const TangentSample s = SampleTarget(run_.atlas, 0, ambient_, run_.rng);
        target = s.x;
        on_manifold = !s.exploration;
      }
      const double r = Radius();
      const int near = run_.trees.Nearest(0, target);
      BranchRequest rq;
      rq.from = run_.trees.node(near).x;
      rq.chart = run_.trees.node(near).chart;
      rq.target = target;
      rq.target_on_manifold = on_manifold;
      const BranchResult b = GrowBranch(run_.atlas, rq);
      int parent = near;
      for (const BranchPoint& p : b.points) {
        parent = AddWithBestParent(p, parent, r);
        Rewire(parent, r);
      }
      if (to_goal && b.reached()) goal_ = parent;
    }
    if (goal_ < 0) return run_.Finish(std::nullopt);
    return run_.Finish(PathTo(goal_));
  }

 private:
  // r = GAMMA (log n / n)^(1/k), at least DELTA and at most R. The ceiling is Karaman and
  // Frazzoli's min(., eta) with the chart radius as the steering bound: without it, in many
  // dimensions (log n / n)^(1/k) stays near 1 for any practical n (k = 8, n = 1000: 0.54, r = 2.2
  // with GAMMA 4), every node is a neighbour of every new point and each one costs O(n) walks.
  double Radius() const {
    const double n = std::max(2, run_.trees.size());
    const ConstrainedSpace& space = run_.atlas.space();
    const double r = gamma_ * std::pow(std::log(n) / n, 1.0 / space.chart.k);
    return std::max(space.delta, std::min(space.chart.radius, r));
  }

  // An on-manifold connection from node a to the point x: the intermediate points (x excluded)
  // and the length, or a negative length when x cannot be reached.
  double Connect(int a, const Eigen::VectorXd& x, std::vector<Eigen::VectorXd>* via) {
    BranchRequest rq;
    rq.from = run_.trees.node(a).x;
    rq.chart = run_.trees.node(a).chart;
    rq.target = x;
    rq.target_on_manifold = true;
    const BranchResult b = GrowBranch(run_.atlas, rq);
    if (!b.reached()) return -1;
    via->clear();
    for (size_t i = 0; i + 1 < b.points.size(); ++i) via->push_back(b.points[i].x);
    return b.length;
  }

  double Cost(int id) const { return run_.trees.node(id).cost; }

  int AddWithBestParent(const BranchPoint& p, int prev, double r) {
    int parent = prev;
    double best = Cost(prev) + p.step;
    std::vector<Eigen::VectorXd> best_via, via;
    for (int n : run_.trees.WithinRadius(0, p.x, r)) {
      if (n == prev || Cost(n) + run_.atlas.space().Distance(run_.trees.node(n).x, p.x) >= best) continue;
      const double length = Connect(n, p.x, &via);
      if (length >= 0 && Cost(n) + length < best) {
        best = Cost(n) + length;
        parent = n;
        best_via = via;
      }
    }
    const int id = run_.trees.Add(p.x, parent, 0, p.chart, best);
    via_.push_back(std::move(best_via));
    children_.emplace_back();
    children_[parent].push_back(id);
    return id;
  }

  void Rewire(int id, double r) {
    const Eigen::VectorXd x = run_.trees.node(id).x;
    std::vector<Eigen::VectorXd> via;
    for (int n : run_.trees.WithinRadius(0, x, r)) {
      if (n == id || n == run_.trees.node(id).parent || n == run_.root[0]) continue;
      if (Cost(id) + run_.atlas.space().Distance(run_.trees.node(n).x, x) >= Cost(n)) continue;
      // The connection is grown from n toward the new node: reversed, it leads id to n.
      const double length = Connect(n, x, &via);
      if (length < 0 || Cost(id) + length >= Cost(n)) continue;
      std::reverse(via.begin(), via.end());
      std::vector<int>& siblings = children_[run_.trees.node(n).parent];
      siblings.erase(std::find(siblings.begin(), siblings.end(), n));
      children_[id].push_back(n);
      run_.trees.mutable_node(n).parent = id;
      via_[n] = via;
      Propagate(n, Cost(id) + length - Cost(n));
    }
  }

  void Propagate(int n, double change) {
    std::vector<int> stack{n};
    while (!stack.empty()) {
      const int m = stack.back();
      stack.pop_back();
      run_.trees.mutable_node(m).cost += change;
      stack.insert(stack.end(), children_[m].begin(), children_[m].end());
    }
  }

  Path PathTo(int node) const {
    Path path;
    for (int id : run_.trees.FromRoot(node)) {
      path.points.insert(path.points.end(), via_[id].begin(), via_[id].end());
      path.points.push_back(run_.trees.node(id).x);
    }
    return path;
  }

  AtlasPlannerRun& run_;
  double gamma_;
  bool ambient_;  // SAMPLING = AMBIENT_SAMPLING: targets from the variables' box
  int goal_ = -1;
  std::vector<std::vector<Eigen::VectorXd>> via_;  // per node: points between its parent and it
  std::vector<std::vector<int>> children_;         // per node
};

}  // namespace

PlanResult AtlasRrtStar::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                              const PlannerLimits& limits, const PlannerOptions& options) const {
  AtlasPlannerRun run(space, query, limits, 1);
  return RrtStar(run, options.gamma, options.ambient_sampling).Run();
}

}  // namespace cuik::plan
