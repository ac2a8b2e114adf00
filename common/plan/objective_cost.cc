#include "plan/objective_cost.h"

#include <vector>

namespace cuik::plan {

bool HasObjective(const System& system) { return !system.objective.empty(); }

CostFunction ObjectiveCost(const System& system) {
  Equation criterion;
  criterion.terms = system.objective;
  const double constant = system.objective_constant;
  return [criterion = std::move(criterion), constant](const Eigen::VectorXd& x) {
    const std::vector<double> point(x.data(), x.data() + x.size());
    return EvaluateLhs(criterion, point) + constant;
  };
}

}  // namespace cuik::plan
