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

// A queued connection pred -> chart: validated (g is the walked length) or lazy (g is a lower
// bound, the connection not yet walked).
struct Entry {
  double f;
  double g;
  int chart;
  int pred;
  bool validated;
  bool operator>(const Entry& o) const {
    if (f != o.f) return f > o.f;
    if (chart != o.chart) return chart > o.chart;
    return validated < o.validated;
  }
};

class AStarSearch {
 public:
  AStarSearch(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
              PlanResult& result)
      : space_(space),
        query_(query),
        limits_(limits),
        result_(result),
        valid_(space, result.stats),
        filter_(valid_.Filter()),
        random_(limits.seed),
        atlas_(space.ambient_dim(), space.chart, space.topology()),
        deadline_(limits.max_seconds) {}

  void Run() {
    std::string why;
    std::optional<atlas::ChartFrame> first =
        atlas::MakeChartFrame(*space_.equations, query_.start, space_.chart, ws_, &why);
    if (!first) throw std::invalid_argument("no chart at the start: " + why);
    atlas_.AddChart(std::move(*first), -1);
    nodes_.resize(1);
    nodes_[0].g = 0;
    heap_.push({Heuristic(0), 0, 0, -1, true});
    while (!heap_.empty() && !deadline_.Expired() && atlas_.size() < limits_.max_nodes) {
      const Entry e = heap_.top();
      heap_.pop();
      SearchNode& node = nodes_[e.chart];
      if (node.closed) continue;
      if (!e.validated) {
        Validate(e);
        continue;
      }
      if (e.g > node.g) continue;  // a cheaper connection was validated since
      node.closed = true;
      ++result_.stats.iterations;
      if (TryGoal(e.chart)) break;
      ExpandAll(e.chart);
      Relax(e.chart);
    }
    Finish();
  }

 private:
  double Heuristic(int id) const { return space_.Distance(atlas_.chart(id).frame.centre, query_.goal); }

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
  // cap only guards against polytopes that keep re-opening. A sampled polytope (large k) would
  // need thousands of neighbours to close: it gets 2k expansions per pop, enough to spread the
  // search in every tangent direction.
  void ExpandAll(int id) {
    const bool sampled = atlas_.chart(id).polytope.sampled();
    const int cap = sampled ? 2 * space_.chart.k : 4 << space_.chart.k;
    // In many dimensions random border points seldom head for the goal: a sampled chart expands
    // toward it first, when that part of its border is uncovered.
    if (sampled) {
      const Eigen::VectorXd toward = atlas::ManifoldToChart(space_.topology(), atlas_.chart(id).frame, query_.goal);
      const double n = toward.norm();
      if (n > 0 && atlas_.chart(id).polytope.Contains(toward * (space_.chart.radius / n)))
        ExpandFrom(id, toward * (space_.chart.radius / n));
    }
    for (int attempt = 0; attempt < cap && !deadline_.Expired(); ++attempt) {
      if (atlas_.size() >= limits_.max_nodes) return;
      const atlas::ChartPolytope& polytope = atlas_.chart(id).polytope;
      const int v = polytope.ExternalVertex(random_.Uniform());
      if (v < 0) return;
      const Eigen::VectorXd corner = polytope.vertices()[v].t;
      ExpandFrom(id, corner);
      atlas_.mutable_chart(id).polytope.GiveUpAt(corner);
    }
  }

  // One expansion of chart id toward tangent point t (scaled to the ball's border).
  void ExpandFrom(int id, const Eigen::VectorXd& t) {
    const atlas::ChartFrame parent = atlas_.chart(id).frame;  // AddChart may reallocate
    atlas::ExpansionResult e = atlas::ExpandChart(*space_.equations, parent,
                                                  t * (space_.chart.radius / t.norm()), space_.chart, ws_, filter_);
    if (e.status == atlas::ExpansionStatus::kNewChart) {
      atlas_.AddChart(std::move(e.frame), id);
      nodes_.emplace_back();
    } else if (e.status == atlas::ExpansionStatus::kOutOfDomain) {
      atlas_.mutable_chart(id).frontier = true;
    }
  }

  // Lazy edges: a neighbour is queued with the straight distance between the centres (a lower
  // bound of the connection's length); the connection is walked only when that entry is popped.
  void Relax(int id) {
    const Eigen::VectorXd& c = atlas_.chart(id).frame.centre;
    for (int j : atlas_.chart(id).neighbours) {
      if (nodes_[j].closed || atlas_.chart(j).singular) continue;
      const double g = nodes_[id].g + space_.Distance(atlas_.chart(j).frame.centre, c);
      if (g < nodes_[j].g) heap_.push({g + Heuristic(j), g, j, id, false});
    }
  }

  // Walks the connection of a popped lazy entry; an invalid point makes the edge infinite.
  void Validate(const Entry& e) {
    ChartWalk walk = ConnectCentres(space_, atlas_.chart(e.pred).frame, atlas_.chart(e.chart).frame,
                                    valid_, ws_);
    if (!walk.complete) return;
    const double g = nodes_[e.pred].g + walk.length;
    SearchNode& node = nodes_[e.chart];
    if (g >= node.g) return;
    node.g = g;
    node.pred = e.pred;
    node.via = std::move(walk.points);
    heap_.push({g + Heuristic(e.chart), g, e.chart, e.pred, true});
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
  // Min-heap on f = g + h (ties: lower chart id, then the validated entry).
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
};

}  // namespace

PlanResult AtlasAStarPlanner::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                                   const PlannerLimits& limits,
                                   const PlannerOptions& /*options*/) const {
  CheckQuery(space, query);
  const Deadline clock(limits.max_seconds);
  PlanResult result;
  AStarSearch(space, query, limits, result).Run();
  result.stats.seconds = clock.Elapsed();
  return result;
}

}  // namespace cuik::plan
