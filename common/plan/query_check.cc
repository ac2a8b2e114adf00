#include "plan/query_check.h"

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

}  // namespace cuik::plan
