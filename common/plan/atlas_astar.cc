#include "plan/atlas_astar.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "atlas/chart_expansion.h"
#include "plan/chart_walk.h"
#include "plan/graph_support.h"

namespace cuik::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SearchNode {
  double g = kInf;                   // cost of the best connection found from the start
  int pred = -1;                     // chart it is reached from
  bool closed = false;               // popped
  std::vector<Eigen::VectorXd> via;  // points of the connection from pred (ends at the centre)
};

class AStarSearch {
 public:
  AStarSearch(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
              PlanResult& result)
      : space_(space), query_(query), limits_(limits), result_(result),
        valid_(space, result.stats), filter_(valid_.Filter()), random_(limits.seed),
        atlas_(space.ambient_dim(), space.chart), deadline_(limits.max_seconds) {}

  void Run() {
    std::string why;
    std::optional<atlas::ChartFrame> first =
        atlas::MakeChartFrame(*space_.equations, query_.start, space_.chart, ws_, &why);
    if (!first) throw std::invalid_argument("no chart at the start: " + why);
    atlas_.AddChart(std::move(*first), -1);
    nodes_.resize(1);
    nodes_[0].g = 0;
    heap_.emplace(Heuristic(0), 0);
    while (!heap_.empty() && !deadline_.Expired() && atlas_.size() < limits_.max_nodes) {
      const auto [f, id] = heap_.top();
      heap_.pop();
      if (nodes_[id].closed) continue;
      nodes_[id].closed = true;
      ++result_.stats.iterations;
      if (TryGoal(id)) break;
      ExpandAll(id);
      Relax(id);
    }
    Finish();
  }

 private:
  double Heuristic(int id) const { return (atlas_.chart(id).frame.centre - query_.goal).norm(); }

  bool TryGoal(int id) {
    const atlas::ChartFrame& frame = atlas_.chart(id).frame;
    if (!ChartCovers(space_, frame, query_.goal)) return false;
    ChartWalk walk = WalkToPoint(space_, frame, query_.goal, valid_, ws_);
    if (!walk.complete) return false;
    std::vector<int> chain;
    for (int c = id; c >= 0; c = nodes_[c].pred) chain.push_back(c);
    Path& path = result_.path;
    path.points.push_back(query_.start);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      for (const Eigen::VectorXd& x : nodes_[*it].via) path.points.push_back(x);
    for (const Eigen::VectorXd& x : walk.points) path.points.push_back(x);
    if (path.points.size() == 1) path.points.push_back(query_.goal);  // start == goal
    result_.solved = true;
    return true;
  }

  // Expands external vertices (chosen at random among them) until the polytope is closed; the
  // cap only guards against polytopes that keep re-opening.
  void ExpandAll(int id) {
    const double r = space_.chart.radius;
    const int cap = 4 << space_.chart.k;
    for (int attempt = 0; attempt < cap && !deadline_.Expired(); ++attempt) {
      if (atlas_.size() >= limits_.max_nodes) return;
      const atlas::ChartPolytope& polytope = atlas_.chart(id).polytope;
      const int v = polytope.ExternalVertex(random_.Uniform());
      if (v < 0) return;
      const Eigen::VectorXd corner = polytope.vertices()[v].t;
      const atlas::ChartFrame parent = atlas_.chart(id).frame;  // AddChart may reallocate
      atlas::ExpansionResult e = atlas::ExpandChart(*space_.equations, parent, corner * (r / corner.norm()),
                                                    space_.chart, ws_, filter_);
      if (e.status == atlas::ExpansionStatus::kNewChart) {
        atlas_.AddChart(std::move(e.frame), id);
        nodes_.emplace_back();
      } else if (e.status == atlas::ExpansionStatus::kOutOfDomain) {
        atlas_.mutable_chart(id).frontier = true;
      }
      atlas::ChartPolytope& p = atlas_.mutable_chart(id).polytope;
      for (int i = 0; i < static_cast<int>(p.vertices().size()); ++i)
        if (p.vertices()[i].t == corner) p.GiveUp(i);
    }
  }

  void Relax(int id) {
    const std::vector<int> neighbours = atlas_.chart(id).neighbours;
    const atlas::ChartFrame& from = atlas_.chart(id).frame;
    for (int j : neighbours) {
      if (nodes_[j].closed || atlas_.chart(j).singular) continue;
      ChartWalk walk = ConnectCentres(space_, from, atlas_.chart(j).frame, valid_, ws_);
      if (!walk.complete) continue;  // infinite cost
      const double g = nodes_[id].g + walk.length;
      if (g >= nodes_[j].g) continue;
      nodes_[j].g = g;
      nodes_[j].pred = id;
      nodes_[j].via = std::move(walk.points);
      heap_.emplace(g + Heuristic(j), j);
    }
  }

  void Finish() {
    for (int id = 0; id < atlas_.size(); ++id) {
      TreeNode n;
      n.x = atlas_.chart(id).frame.centre;
      n.parent = nodes_[id].pred;
      n.chart = id;
      n.cost = std::isfinite(nodes_[id].g) ? nodes_[id].g : 0;
      result_.tree.nodes.push_back(std::move(n));
    }
    result_.stats.charts = atlas_.size();
    result_.stats.nodes = atlas_.size();
    result_.atlas = std::move(atlas_);
  }

  const ConstrainedSpace& space_;
  const PlanQuery& query_;
  const PlannerLimits& limits_;
  PlanResult& result_;
  CountedValidity valid_;
  atlas::PointFilter filter_;
  PlanRandom random_;
  atlas::Atlas atlas_;
  Deadline deadline_;
  atlas::ChartWorkspace ws_;
  std::vector<SearchNode> nodes_;
  // Min-heap on (g + h, chart); stale entries are skipped when popped (closed).
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> heap_;
};

}  // namespace

PlanResult AtlasAStarPlanner::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                                   const PlannerLimits& limits, const PlannerOptions& /*options*/) const {
  CheckQuery(space, query);
  const Deadline clock(limits.max_seconds);
  PlanResult result;
  if (space.chart.k <= kMaxAStarDimension) AStarSearch(space, query, limits, result).Run();
  result.stats.seconds = clock.Elapsed();
  return result;
}

}  // namespace cuik::plan
