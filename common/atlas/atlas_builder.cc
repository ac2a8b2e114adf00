#include "atlas/atlas_builder.h"

#include <time.h>

#include <chrono>
#include <queue>
#include <string>
#include <unordered_map>
#include <stdexcept>
#include <utility>

#include "atlas/bifurcation.h"

namespace cuik::atlas {
namespace {

// SplitMix64 of (seed, a, b): a reproducible draw in [0, 1) independent of any history.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Draw(uint64_t seed, uint64_t a, uint64_t b) {
  uint64_t z = seed ^ (a * 0x9E3779B97F4A7C15ULL) ^ (b * 0xBF58476D1CE4E5B9ULL);
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

class Continuation {
 public:
  Continuation(const ManifoldEquations& equations, const Eigen::VectorXd& start,
               const AtlasOptions& options)
      : equations_(equations), start_(start), options_(options),
        build_{Atlas(equations.ambient_dim(), options.chart), {}} {}

  AtlasBuild Run() {
    const auto begin = std::chrono::steady_clock::now();
    const double cpu_begin = ThreadCpuSeconds();
    std::string why;
    if (!equations_.InDomain(start_, options_.chart.epsilon))
      throw std::invalid_argument("the start point is outside the variables' ranges or inequalities");
    if (options_.valid && !options_.valid(start_))
      throw std::invalid_argument("the start point is not valid (in collision?)");
    std::optional<ChartFrame> first = MakeChartFrame(equations_, start_, options_.chart, ws_, &why);
    if (!first) throw std::invalid_argument("no chart at the start point: " + why);
    AddChart(std::move(*first), -1);
    while (!heap_.empty() && atlas().size() < options_.max_charts) {
      const int id = heap_.top().second;
      heap_.pop();
      if (atlas().chart(id).singular || !atlas().chart(id).polytope.open()) continue;
      ExpandOnce(id);
      if (atlas().chart(id).polytope.open()) heap_.emplace(Priority(id), id);
    }
    build_.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    build_.stats.cpu_seconds = ThreadCpuSeconds() - cpu_begin;
    return std::move(build_);
  }

 private:
  Atlas& atlas() { return build_.atlas; }

  double Priority(int id) const {
    if (options_.chart.k == 1) return 1.0 / (id + 1.0);  // curves: follow the newest chart
    return (build_.atlas.chart(id).frame.centre - start_).norm();
  }
  void Push(int id) { heap_.emplace(Priority(id), id); }

  // Adds and queues a chart. A cut may re-open a closed neighbour (a new vertex outside the
  // ball where a given-up one was cut away): neighbours that are open are queued again.
  int AddChart(ChartFrame frame, int parent) {
    const int id = atlas().AddChart(std::move(frame), parent);
    if (options_.detect_bifurcations > 0) {
      Chart& c = atlas().mutable_chart(id);
      c.degree = DegreeSign(equations_, c.frame, c.frame.centre, ws_);
    }
    Push(id);
    for (int n : atlas().chart(id).neighbours)
      if (atlas().chart(n).polytope.open()) Push(n);
    return id;
  }

  void ExpandOnce(int id) {
    const double r = options_.chart.radius;
    const int attempt = attempts_[id]++;
    ChartPolytope& polytope = atlas().mutable_chart(id).polytope;
    const int v = polytope.ExternalVertex(Draw(options_.seed, id, attempt));
    const Eigen::VectorXd corner = polytope.vertices()[v].t;
    const Eigen::VectorXd t = corner * (r / corner.norm());
    // Copy: AddChart may reallocate the chart vector.
    const ChartFrame parent = atlas().chart(id).frame;
    ExpansionResult result = ExpandChart(equations_, parent, t, options_.chart, ws_, options_.valid);
    ++build_.stats.expansions;
    build_.stats.projections += result.attempts;
    if (result.status == ExpansionStatus::kNewChart) {
      const int child = AddChart(std::move(result.frame), id);
      CheckBifurcations(id, child);
    } else if (result.status == ExpansionStatus::kOutOfDomain) {
      ++build_.stats.out_of_domain;
      atlas().mutable_chart(id).frontier = true;
    } else {
      ++build_.stats.failed;
    }
    GiveUpCorner(id, corner);
  }

  // The corner is normally cut away by the new chart; if it is still there it is not retried.
  void GiveUpCorner(int id, const Eigen::VectorXd& corner) {
    ChartPolytope& polytope = atlas().mutable_chart(id).polytope;
    for (int i = 0; i < static_cast<int>(polytope.vertices().size()); ++i)
      if (polytope.vertices()[i].t == corner) polytope.GiveUp(i);
  }

  void CheckBifurcations(int parent, int child) {
    if (options_.detect_bifurcations <= 0) return;
    std::vector<int> others{parent};
    if (options_.detect_bifurcations >= 2) others = atlas().chart(child).neighbours;
    for (int other : others) {
      const ChartFrame a = atlas().chart(other).frame;
      const Eigen::VectorXd b = atlas().chart(child).frame.centre;
      if (atlas().chart(other).degree * DegreeSign(equations_, a, b, ws_) >= 0) continue;
      std::optional<SingularPoint> p = LocateSingularPoint(equations_, a, b, options_.chart, ws_);
      if (!p) continue;
      if (atlas().SingularChartNear(p->x, options_.chart.radius / 2) >= 0) continue;
      ++build_.stats.bifurcations;
      ChartFrame singular = a;
      singular.centre = p->x;
      const int s = atlas().AddSingularChart(std::move(singular), other);
      for (ChartFrame& frame : BranchCharts(equations_, *p, options_.chart, ws_)) {
        if (!equations_.InDomain(frame.centre, options_.chart.epsilon)) continue;
        if (options_.valid && !options_.valid(frame.centre)) continue;
        if (atlas().FindCompatibleChart(frame) >= 0) continue;  // that branch is already covered
        ++build_.stats.branch_charts;
        AddChart(std::move(frame), s);
      }
    }
  }

  const ManifoldEquations& equations_;
  Eigen::VectorXd start_;
  const AtlasOptions& options_;
  AtlasBuild build_;
  ChartWorkspace ws_;
  // Min-heap on (priority, id): ties go to the older chart.
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                      std::greater<>>
      heap_;
  std::unordered_map<int, int> attempts_;
};

}  // namespace

AtlasOptions AtlasOptionsFromParams(const Params& params) {
  AtlasOptions o;
  o.chart.k = params.n_dof;
  o.chart.epsilon = params.epsilon;
  o.chart.max_iterations = params.max_newton_iterations > 0 ? params.max_newton_iterations : 30;
  o.chart.radius = params.r;
  o.chart.error = params.e;
  o.chart.curvature = params.ce;
  o.detect_bifurcations = params.detect_bifurcations;
  o.max_charts = params.max_charts;
  return o;
}

int ManifoldDimensionAt(const ManifoldEquations& equations, const Eigen::VectorXd& x,
                        double epsilon) {
  Eigen::VectorXd f(equations.rows());
  Eigen::MatrixXd j(equations.rows(), equations.ambient_dim());
  equations.Evaluate(x, f, j);
  return equations.ambient_dim() - KernelOf(j, epsilon / 100).rank;
}

AtlasBuild BuildAtlas(const ManifoldEquations& equations, const Eigen::VectorXd& start,
                      const AtlasOptions& options) {
  if (options.chart.k <= 0) throw std::invalid_argument("the manifold dimension k must be set");
  if (start.size() != equations.ambient_dim())
    throw std::invalid_argument("the start point has " + std::to_string(start.size()) +
                                " values, the system " + std::to_string(equations.ambient_dim()) +
                                " variables");
  return Continuation(equations, start, options).Run();
}

}  // namespace cuik::atlas
