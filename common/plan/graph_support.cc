#include "plan/graph_support.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cuik::plan {

double ResidualOf(const ConstrainedSpace& space, const Eigen::Ref<const Eigen::VectorXd>& x) {
  Eigen::VectorXd f(space.equations->rows());
  space.equations->Residuals(x, f);
  return f.norm();
}

atlas::PointFilter CountedValidity::Filter() const {
  if (!space_.valid) return {};
  const ConstrainedSpace* space = &space_;
  PlanStatistics* stats = &stats_;
  return [space, stats](const Eigen::VectorXd& x) {
    ++stats->collision_checks;
    return space->valid(x);
  };
}

double PlanRandom::Normal() {
  double u = Uniform();
  while (u <= 0) u = Uniform();
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * M_PI * Uniform());
}

Eigen::VectorXd PlanRandom::Direction(int k) {
  Eigen::VectorXd d(k);
  for (;;) {
    for (int i = 0; i < k; ++i) d(i) = Normal();
    const double n = d.norm();
    if (n > 1e-12) return d / n;
  }
}

Eigen::VectorXd SampleAmbient(const ConstrainedSpace& space, PlanRandom& random) {
  const int m = space.ambient_dim();
  Eigen::VectorXd x(m);
  for (int i = 0; i < m; ++i) {
    auto [lo, hi] = space.equations->range(i);
    lo = std::isfinite(lo) ? lo : -10;
    hi = std::isfinite(hi) ? hi : 10;
    x(i) = random.Uniform(lo, hi);
  }
  return x;
}

}  // namespace cuik::plan
