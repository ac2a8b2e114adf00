// Shared helpers of the planning tests: the welding_plan example loaded as the CLI loads it,
// small manifolds, and the validity checks every planned path must pass.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>
#include <string>

#include "client/atlas_problem.h"
#include "client/plan_query.h"
#include "plan/planner.h"

namespace cuik::plan::testing {

inline const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

/// An example's world with its start and goal (`NAME/NAME.world`, `NAME/NAME.joints`), loaded as
/// `cuik plan` loads it, on a k-dimensional manifold.
struct ExampleQuery {
  std::unique_ptr<AtlasProblem> problem;
  ConstrainedSpace space;
  PlanQuery query;
  PlannerOptions options;
};

inline std::unique_ptr<ExampleQuery> LoadExampleQuery(const std::string& name, int k) {
  auto q = std::make_unique<ExampleQuery>();
  ProblemRequest r;
  r.problem = kExamples + name + "/" + name + ".world";
  q->problem = LoadAtlasProblem(r);
  q->space = PlanningSpace(*q->problem, k);
  q->query = ReadPlanQuery(*q->problem, q->space, kExamples + name + "/" + name + ".joints");
  q->options = PlanningOptions(*q->problem);
  return q;
}

/// The welding_plan example with its query (collisions checked), as `cuik plan` sets it up.
struct WeldingQuery {
  std::unique_ptr<AtlasProblem> problem;
  ConstrainedSpace space;
  PlanQuery query;
  PlannerOptions options;
  PlannerLimits limits;
};

inline std::unique_ptr<WeldingQuery> LoadWelding(bool with_collisions = true) {
  auto w = std::make_unique<WeldingQuery>();
  ProblemRequest r;
  r.problem = kExamples + "welding_plan/welding_plan.world";
  w->problem = LoadAtlasProblem(r, with_collisions);
  w->space = PlanningSpace(*w->problem, 2);
  w->query = ReadPlanQuery(*w->problem, w->space, kExamples + "welding_plan/welding_plan.joints");
  w->options = PlanningOptions(*w->problem);
  w->limits = PlanningLimits(w->problem->loaded.ready.params, 1);
  w->limits.max_seconds = 10;
  return w;
}

/// Checks what every planned path must satisfy: it starts at the start and ends at the goal,
/// every point is on the manifold (residual <= EPSILON) and valid, consecutive points are at most
/// 3 DELTA apart.
inline void ExpectValidPath(const ConstrainedSpace& space, const PlanQuery& query, const Path& path) {
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_LE((path.points.front() - query.start).norm(), 1e-12);
  EXPECT_LE((path.points.back() - query.goal).norm(), 1e-12);
  Eigen::VectorXd f(space.equations->rows());
  int off = 0, invalid = 0, long_steps = 0;
  double longest = 0;
  for (size_t i = 0; i < path.points.size(); ++i) {
    space.equations->Residuals(path.points[i], f);
    off += !(f.norm() <= space.chart.epsilon);
    invalid += !space.IsValid(path.points[i]);
    if (i > 0) {
      const double step = (path.points[i] - path.points[i - 1]).norm();
      longest = std::max(longest, step);
      long_steps += step > 3 * space.delta;
    }
  }
  EXPECT_EQ(off, 0) << "points off the manifold, of " << path.points.size();
  EXPECT_EQ(invalid, 0) << "invalid points";
  EXPECT_EQ(long_steps, 0) << "steps longer than 3 DELTA; longest " << longest;
}

/// Largest cost along a path.
inline double MaxCost(const CostFunction& cost, const Path& path) {
  double m = -1e300;
  for (const Eigen::VectorXd& x : path.points) m = std::max(m, cost(x));
  return m;
}

}  // namespace cuik::plan::testing
