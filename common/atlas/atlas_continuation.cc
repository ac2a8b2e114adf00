#include "atlas/atlas_continuation.h"

#include <stdexcept>
#include <string>
#include <unordered_set>

#include "atlas/bifurcation.h"

namespace cuik::atlas {
namespace {

// SplitMix64 of (seed, a, b): a reproducible draw in [0, 1) independent of any history.
double Draw(uint64_t seed, uint64_t a, uint64_t b) {
  uint64_t z = seed ^ (a * 0x9E3779B97F4A7C15ULL) ^ (b * 0xBF58476D1CE4E5B9ULL);
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace

AtlasContinuation::AtlasContinuation(const ManifoldEquations& equations, const Eigen::VectorXd& start,
                                     const AtlasOptions& options)
    : equations_(equations), start_(start), options_(options),
      build_{Atlas(equations.ambient_dim(), options.chart, equations.topology()), {}} {
  if (options.chart.k <= 0) throw std::invalid_argument("the manifold dimension k must be set");
  if (start.size() != equations.ambient_dim())
    throw std::invalid_argument("the start point has " + std::to_string(start.size()) + " values, the system " +
                                std::to_string(equations.ambient_dim()) + " variables");
  if (!equations_.InDomain(start_, options_.chart.epsilon))
    throw std::invalid_argument("the start point is outside the variables' ranges or inequalities");
  if (options_.valid && !options_.valid(start_))
    throw std::invalid_argument("the start point is not valid (in collision?)");
  std::string why;
  std::optional<ChartFrame> first = MakeChartFrame(equations_, start_, options_.chart, ws_, &why);
  if (!first) throw std::invalid_argument("no chart at the start point: " + why);
  AddChart(std::move(*first), -1);
}

double AtlasContinuation::Priority(int id) const {
  if (options_.chart.k == 1) return 1.0 / (id + 1.0);  // curves: follow the newest chart
  return equations_.topology().Distance(build_.atlas.chart(id).frame.centre, start_);
}

bool AtlasContinuation::Done() const {
  return heap_.empty() || build_.atlas.size() >= options_.max_charts;
}

std::vector<ExpansionRequest> AtlasContinuation::NextRound(int batch) {
  std::vector<ExpansionRequest> round;
  std::unordered_set<int> in_round;
  std::unordered_set<int> taken;  // charts of the round and their neighbours
  std::vector<std::pair<double, int>> deferred;
  const double r = options_.chart.radius;
  // Neighbours of a chart in the round are deferred to a later round: their expansions would
  // mostly reach the same region, and all but the first would be dropped.
  const size_t max_deferred = 8 * static_cast<size_t>(std::max(batch, 1));
  while (!Done() && static_cast<int>(round.size()) < std::max(batch, 1) && deferred.size() < max_deferred) {
    const auto top = heap_.top();
    heap_.pop();
    const Chart& chart = mutable_atlas().chart(top.second);
    if (chart.singular || !chart.polytope.open()) continue;
    if (in_round.count(top.second)) continue;  // a stale copy: re-queued after the round if open
    if (taken.count(top.second)) {
      deferred.push_back(top);
      continue;
    }
    in_round.insert(top.second);
    taken.insert(top.second);
    for (int n : chart.neighbours) taken.insert(n);
    const int id = top.second;
    const int v = chart.polytope.ExternalVertex(Draw(options_.seed, id, attempts_[id]++));
    ExpansionRequest& e = round.emplace_back();
    e.chart = id;
    e.parent = chart.frame;
    e.corner = chart.polytope.vertices()[v].t;
    e.t = e.corner * (r / e.corner.norm());
  }
  for (const auto& entry : deferred) heap_.push(entry);
  return round;
}

void AtlasContinuation::ApplyRound(const std::vector<ExpansionRequest>& round,
                                   std::vector<ExpansionResult> results) {
  if (results.size() != round.size()) throw std::invalid_argument("one result per expansion of the round");
  for (size_t i = 0; i < round.size(); ++i) Apply(round[i], std::move(results[i]), i > 0);
  // Parents still open go back to the heap, after the round's new charts (as the sequential
  // algorithm re-queues a chart after its expansion).
  for (const ExpansionRequest& e : round)
    if (mutable_atlas().chart(e.chart).polytope.open()) Push(e.chart);
}

void AtlasContinuation::Apply(const ExpansionRequest& request, ExpansionResult result, bool check_duplicate) {
  ++build_.stats.expansions;
  build_.stats.projections += result.attempts;
  // A chart added earlier in the round may have cut the corner away: the sequential algorithm
  // would not have expanded from it, so its result is dropped (its region is covered, or the
  // chart's new corners will be expanded in a later round).
  if (check_duplicate && !HasCorner(request.chart, request.corner)) {
    ++build_.stats.duplicates;
    return;
  }
  if (result.status == ExpansionStatus::kNewChart) {
    // Two expansions of one round may reach the same place; the later one is redundant.
    if (check_duplicate && mutable_atlas().FindCompatibleChart(result.frame) >= 0) {
      ++build_.stats.duplicates;
    } else {
      const int child = AddChart(std::move(result.frame), request.chart);
      CheckBifurcations(request.chart, child);
    }
  } else if (result.status == ExpansionStatus::kOutOfDomain) {
    ++build_.stats.out_of_domain;
    mutable_atlas().mutable_chart(request.chart).frontier = true;
  } else {
    ++build_.stats.failed;
  }
  GiveUpCorner(request.chart, request.corner);
}

// A cut may re-open a closed neighbour (a new vertex outside the ball where a given-up one was
// cut away): neighbours that are open are queued again.
int AtlasContinuation::AddChart(ChartFrame frame, int parent) {
  const int id = mutable_atlas().AddChart(std::move(frame), parent);
  if (options_.detect_bifurcations > 0) {
    Chart& c = mutable_atlas().mutable_chart(id);
    c.degree = DegreeSign(equations_, c.frame, c.frame.centre, ws_);
  }
  Push(id);
  for (int n : mutable_atlas().chart(id).neighbours)
    if (mutable_atlas().chart(n).polytope.open()) Push(n);
  return id;
}

bool AtlasContinuation::HasCorner(int id, const Eigen::VectorXd& corner) const {
  return build_.atlas.chart(id).polytope.HasExpandable(corner);
}

// The corner is normally cut away by the new chart; if it is still there it is not retried.
void AtlasContinuation::GiveUpCorner(int id, const Eigen::VectorXd& corner) {
  mutable_atlas().mutable_chart(id).polytope.GiveUpAt(corner);
}

// Every neighbour's degree is measured at the child's centre from one evaluation of J there; a
// sign change is located unless the singular point is already known (a singular chart within
// R/2), which the search can tell before it ends.
void AtlasContinuation::CheckBifurcations(int parent, int child) {
  if (options_.detect_bifurcations <= 0) return;
  std::vector<int> others{parent};
  if (options_.detect_bifurcations >= 2) others = mutable_atlas().chart(child).neighbours;
  const Eigen::VectorXd b = mutable_atlas().chart(child).frame.centre;
  ws_.Reserve(equations_, options_.chart.k);
  child_f_.resize(ws_.f.size());
  child_j_.resize(ws_.j.rows(), ws_.j.cols());
  equations_.Evaluate(b, child_f_, child_j_);
  const double near = options_.chart.radius / 2;
  SingularSearch search;
  search.known = [&](const Eigen::VectorXd& x, double u) {
    return mutable_atlas().SingularChartNear(x, near - u) >= 0;
  };
  for (int other : others) {
    const Chart& o = mutable_atlas().chart(other);
    if (o.degree * DegreeSignOfJacobian(o.frame, child_j_, ws_) >= 0) continue;
    search.degree_at_a = o.degree;
    const ChartFrame a = o.frame;  // a copy: adding charts below may move o
    std::optional<SingularPoint> p = LocateSingularPoint(equations_, a, b, options_.chart, ws_, search);
    if (!p) continue;
    if (mutable_atlas().SingularChartNear(p->x, near) >= 0) continue;
    ++build_.stats.bifurcations;
    ChartFrame singular = a;
    singular.centre = p->x;
    const int s = mutable_atlas().AddSingularChart(std::move(singular), other);
    for (ChartFrame& frame : BranchCharts(equations_, *p, options_.chart, ws_)) {
      if (!equations_.InDomain(frame.centre, options_.chart.epsilon)) continue;
      if (options_.valid && !options_.valid(frame.centre)) continue;
      if (mutable_atlas().FindCompatibleChart(frame) >= 0) continue;  // that branch is already covered
      ++build_.stats.branch_charts;
      AddChart(std::move(frame), s);
    }
  }
}

std::vector<ExpansionResult> ExpandRound(const ManifoldEquations& equations,
                                         const std::vector<ExpansionRequest>& round,
                                         const AtlasOptions& options, ChartWorkspace& ws) {
  std::vector<ExpansionResult> results;
  results.reserve(round.size());
  for (const ExpansionRequest& e : round)
    results.push_back(ExpandChart(equations, e.parent, e.t, options.chart, ws, options.valid));
  return results;
}

}  // namespace cuik::atlas
