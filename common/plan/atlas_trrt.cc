#include "plan/atlas_trrt.h"

#include <cmath>
#include <stdexcept>

#include "plan/atlas_planner_run.h"
#include "plan/tangent_sampler.h"

namespace cuik::plan {
namespace {

// The temperature and failure count of T-RRT's transition test.
class Transition {
 public:
  Transition(const PlannerOptions& o, double epsilon, RandomStream& rng)
      : cost_(o.cost), coef_(o.coef_temp), nfail_max_(o.nfail_max), epsilon_(epsilon), rng_(rng) {}

  bool operator()(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double length) {
    const double before = cost_(from);
    const double after = cost_(to);
    if (before + epsilon_ > after) return true;
    const double rise = after - before;
    if (rng_.Uniform() < std::exp(-rise / (temperature_ * std::max(length, 1e-12)))) {
      failures_ = 0;
      temperature_ /= std::pow(coef_, rise / 10);
      return true;
    }
    if (++failures_ > nfail_max_) {
      temperature_ *= coef_;
      failures_ = 0;
    }
    return false;
  }

 private:
  const CostFunction& cost_;
  double coef_;
  int nfail_max_;
  double epsilon_;
  RandomStream& rng_;
  double temperature_ = AtlasTrrt::kInitialTemperature;
  int failures_ = 0;
};

}  // namespace

PlanResult AtlasTrrt::Plan(const ConstrainedSpace& space, const PlanQuery& query,
                           const PlannerLimits& limits, const PlannerOptions& options) const {
  if (!options.cost) throw std::invalid_argument("atlastrrt needs a cost function");
  AtlasPlannerRun run(space, query, limits, 1);
  run.trees.mutable_node(run.root[0]).cost = options.cost(query.start);
  Transition transition(options, space.chart.epsilon, run.rng);
  while (!run.OutOfBudget()) {
    const bool to_goal = run.iterations++ == 0 || run.rng.Uniform() < kGoalBias;
    BranchRequest rq;
    rq.target = query.goal;
    rq.target_on_manifold = true;
    if (!to_goal) {
      const TangentSample s = SampleTarget(run.atlas, 0, options.ambient_sampling, run.rng);
      rq.target = s.x;
      rq.target_on_manifold = !s.exploration;
    }
    int node = run.trees.Nearest(0, rq.target);
    rq.from = run.trees.node(node).x;
    rq.chart = run.trees.node(node).chart;
    rq.transition = std::ref(transition);
    const BranchResult b = GrowBranch(run.atlas, rq);
    for (const BranchPoint& p : b.points) node = run.trees.Add(p.x, node, 0, p.chart, options.cost(p.x));
    if (to_goal && b.reached()) return run.Finish(Path{run.FromRoot(node)});
  }
  return run.Finish(std::nullopt);
}

}  // namespace cuik::plan
