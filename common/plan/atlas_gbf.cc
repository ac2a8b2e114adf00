#include "plan/atlas_gbf.h"

#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "plan/chart_walk.h"
#include "plan/graph_support.h"
#include "plan/nearest_neighbours.h"

namespace cuik::plan {
namespace {

struct GbfChart {
  atlas::ChartFrame frame;
  int pred = -1;                     // chart it was started from
  int penalties = 0;                 // blocked expansions
  bool goal_tried = false;           // the goal test ran on it
  bool aimed = false;                // an extension toward the goal's direction was drawn
  std::vector<Eigen::VectorXd> via;  // the walk from pred's centre (ends at the centre)
};

// Draws per pop before the chart counts as covered all round.
constexpr int kBoundaryDraws = 20;

class GbfSearch {
 public:
  GbfSearch(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
            const PlannerOptions& options, PlanResult& result)
      : space_(space),
        query_(query),
        limits_(limits),
        beta_(options.beta),
        result_(result),
        valid_(space, result.stats),
        random_(limits.seed),
        deadline_(limits.max_seconds),
        centres_(space.ambient_dim(), space.topology()) {}

  void Run() {
    std::string why;
    std::optional<atlas::ChartFrame> first =
        atlas::MakeChartFrame(*space_.equations, query_.start, space_.chart, ws_, &why);
    if (!first) throw std::invalid_argument("no chart at the start: " + why);
    AddChart({std::move(*first), -1, 0, false, false, {}});
    while (!heap_.empty() && !deadline_.Expired() &&
           static_cast<int>(charts_.size()) < limits_.max_nodes) {
      const auto [key, stamp, id] = heap_.top();
      heap_.pop();
      if (stamp != charts_[id].penalties) continue;  // superseded by a penalised key
      ++result_.stats.iterations;
      if (TryGoal(id)) break;
      Extend(id);
    }
    Finish();
  }

 private:
  // Charts of this k have sampled polytopes (atlas/chart_polytope.h): too many dimensions to be
  // closed by their neighbours.
  bool HighDimensional() const { return space_.chart.k > space_.chart.max_vertex_dim; }
  void AddChart(GbfChart chart) {
    centres_.Add(chart.frame.centre);
    charts_.push_back(std::move(chart));
    Push(static_cast<int>(charts_.size()) - 1);
  }
  void Push(int id) {
    const GbfChart& c = charts_[id];
    const double key = space_.Distance(c.frame.centre, query_.goal) * std::pow(beta_, c.penalties);
    heap_.emplace(key, c.penalties, id);
  }
  void Penalise(int id) {
    ++charts_[id].penalties;
    Push(id);
  }

  bool TryGoal(int id) {
    GbfChart& c = charts_[id];
    if (c.goal_tried) return false;
    c.goal_tried = true;
    if (!ChartCovers(space_, c.frame, query_.goal)) return false;
    ChartWalk walk = WalkToPoint(space_, c.frame, query_.goal, valid_, ws_);
    if (!walk.complete) return false;
    std::vector<int> chain;
    for (int i = id; i >= 0; i = charts_[i].pred) chain.push_back(i);
    Path& path = result_.path;
    path.points.push_back(query_.start);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      for (const Eigen::VectorXd& x : charts_[*it].via) path.points.push_back(x);
    for (const Eigen::VectorXd& x : walk.points) path.points.push_back(x);
    if (path.points.size() == 1) path.points.push_back(query_.goal);
    result_.solved = true;
    return true;
  }

  // A point of the ball's boundary whose ambient image is not within 0.9 R of another centre.
  // In many dimensions (those whose atlas polytopes are sampled) random directions seldom head
  // for the goal: the first candidate of a chart's first extension is then the goal's direction
  // in the tangent space.
  bool DrawBoundary(int id, Eigen::VectorXd& t) {
    const atlas::ChartFrame& frame = charts_[id].frame;
    const double r = space_.chart.radius;
    const bool toward_goal = HighDimensional() && !charts_[id].aimed;
    charts_[id].aimed = true;
    for (int draw = toward_goal ? -1 : 0; draw < kBoundaryDraws; ++draw) {
      if (draw < 0) {
        t = atlas::ManifoldToChart(space_.topology(), frame, query_.goal);
        if (!(t.norm() > 0)) continue;
        t *= r / t.norm();
      } else {
        t = r * random_.Direction(space_.chart.k);
      }
      const Eigen::VectorXd y = frame.centre + frame.tangent * t;
      bool covered = false;
      for (int j : centres_.WithinRadius(y, 0.9 * r))
        covered = covered || (j != id && space_.Distance(charts_[j].frame.centre, y) < 0.9 * r);
      if (!covered) return true;
    }
    return false;
  }

  void Extend(int id) {
    Eigen::VectorXd t;
    if (!DrawBoundary(id, t)) return;  // covered all round: the chart leaves the heap
    const atlas::ChartFrame frame = charts_[id].frame;
    ChartWalk walk = WalkInChart(space_, frame, frame.centre, t, valid_, ws_);
    // A walk blocked past half the radius still gives a chart (the block penalises the parent).
    if (!walk.complete && walk.length < space_.chart.radius / 2) return Penalise(id);
    std::optional<atlas::ChartFrame> next =
        atlas::MakeChartFrame(*space_.equations, walk.points.back(), space_.chart, ws_);
    if (!next) return Penalise(id);
    atlas::OrientLike(frame, *next);
    AddChart({std::move(*next), id, 0, false, false, std::move(walk.points)});
    // In many dimensions a chart is never covered all round by a few neighbours (the sphere of
    // radius R needs thousands), so a chart left at its key would keep spawning random
    // neighbours, each farther from the goal than itself: there every extension counts against
    // the chart, and its new neighbour (aimed at the goal first) is popped next.
    if (walk.complete && !HighDimensional()) {
      Push(id);
    } else {
      Penalise(id);
    }
  }

  void Finish() {
    atlas::Atlas atlas(space_.ambient_dim(), space_.chart, space_.topology());
    for (size_t id = 0; id < charts_.size(); ++id) {
      TreeNode n;
      n.x = charts_[id].frame.centre;
      n.parent = charts_[id].pred;
      n.chart = static_cast<int>(id);
      n.cost = charts_[id].penalties;
      result_.tree.nodes.push_back(std::move(n));
      atlas::Chart chart;
      chart.frame = charts_[id].frame;
      chart.parent = charts_[id].pred;
      atlas.RestoreChart(std::move(chart));
    }
    result_.stats.charts = static_cast<int>(charts_.size());
    result_.stats.nodes = static_cast<int>(charts_.size());
    result_.atlas = std::move(atlas);
  }

  const ConstrainedSpace& space_;
  const PlanQuery& query_;
  const PlannerLimits& limits_;
  double beta_;
  PlanResult& result_;
  CountedValidity valid_;
  PlanRandom random_;
  Deadline deadline_;
  atlas::ChartWorkspace ws_;
  std::vector<GbfChart> charts_;
  NearestNeighbours centres_;  // charts_[i].frame.centre is point i: the coverage test's index
  // Min-heap on (key, penalties when pushed, chart): an entry is live while its chart's penalty
  // count is unchanged; ties go to the fewer penalties, then the older chart.
  std::priority_queue<std::tuple<double, int, int>, std::vector<std::tuple<double, int, int>>,
                      std::greater<>>
      heap_;
};

}  // namespace

PlanResult AtlasGbfPlanner::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                                 const PlannerLimits& limits, const PlannerOptions& options) const {
  CheckQuery(space, query);
  const Deadline clock(limits.max_seconds);
  PlanResult result;
  GbfSearch(space, query, limits, options, result).Run();
  result.stats.seconds = clock.Elapsed();
  return result;
}

}  // namespace cuik::plan
