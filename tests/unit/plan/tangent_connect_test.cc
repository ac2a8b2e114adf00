// The tangent-bundle RRT-Connect (`tbrrtconnect`) and its chord-Newton stepper: tangent steps
// are orthogonal to the Jacobian's rows, chord projections land on the manifold, and the planner
// solves the pinned planar loops of 10 and 20 links (k = 8 and 18, self-collisions checked) for
// every seed tried within a node bound, with valid paths whose steps are at most 2 DELTA.
#include <gtest/gtest.h>

#include <cstdio>

#include "plan/manifold_stepper.h"
#include "plan/planner_registry.h"
#include "plan_test_support.h"

namespace cuik::plan {
namespace {

using testing::ExpectValidPath;
using testing::kExamples;

using LoopQuery = testing::ExampleQuery;

std::unique_ptr<LoopQuery> LoadLoop(const std::string& name, int k) {
  return testing::LoadExampleQuery(name, k);
}

TEST(ManifoldStepperTest, TangentStepsAndChordProjectionsStayOnTheManifold) {
  const auto q = LoadLoop("planar_loop10", 8);
  const ConstrainedSpace& s = q->space;
  ManifoldStepper stepper(s, q->query.start);
  ASSERT_TRUE(stepper.Anchor(q->query.start));
  Eigen::MatrixXd j(s.equations->rows(), s.ambient_dim());
  Eigen::VectorXd f(s.equations->rows());
  s.equations->Evaluate(q->query.start, f, j);
  Eigen::VectorXd x = q->query.start;
  int projected = 0;
  for (int step = 0; step < 40; ++step) {
    Eigen::VectorXd d = q->query.goal - x;
    stepper.ToTangent(d);
    if (step == 0) {
      // At the anchor the step is in the kernel of the full Jacobian, and not trivially zero.
      EXPECT_GT(d.norm(), 0.1);
      EXPECT_LT((j * d).norm(), 1e-9 * d.norm());
    }
    Eigen::VectorXd xn = x + d * (s.delta / d.norm());
    int iterations = 0;
    if (!stepper.Project(xn, &iterations)) {
      ASSERT_TRUE(stepper.Anchor(x));  // a stale anchor: a fresh one must do
      continue;
    }
    s.equations->Residuals(xn, f);
    EXPECT_LT(f.norm(), s.chart.epsilon) << "step " << step;
    EXPECT_LE((xn - x).norm(), 2 * s.delta) << "step " << step;
    x = xn;
    ++projected;
    if (step % 4 == 3) {
      ASSERT_TRUE(stepper.Anchor(x));
    }
  }
  EXPECT_GT(projected, 30);
  EXPECT_LT((x - q->query.goal).norm(), (q->query.start - q->query.goal).norm());
}

// Seeds 1..seeds within max_nodes nodes (a bound on work, not on time: the machine's load does
// not decide), each path valid with steps of at most 2 DELTA.
void ExpectSolvesEverySeed(const LoopQuery& q, int seeds, int max_nodes) {
  const std::unique_ptr<Planner> p = MakePlanner("tbrrtconnect");
  ASSERT_NE(p, nullptr);
  for (int seed = 1; seed <= seeds; ++seed) {
    PlannerLimits limits = PlanningLimits(q.problem->loaded.ready.params, seed);
    limits.max_nodes = max_nodes;
    limits.max_seconds = 300;  // only a guard
    const PlanResult r = p->Plan(q.space, q.query, limits, PlannerOptions{});
    ASSERT_TRUE(r.solved) << "seed " << seed << ": " << r.stats.nodes << " nodes";
    std::printf("seed %d: %.3f s, %d nodes, %zu path points\n", seed, r.stats.seconds,
                r.stats.nodes, r.path.points.size());
    ExpectValidPath(q.space, q.query, r.path);
    double longest = 0;
    for (size_t i = 1; i < r.path.points.size(); ++i)
      longest = std::max(longest, (r.path.points[i] - r.path.points[i - 1]).norm());
    EXPECT_LE(longest, 2 * q.space.delta) << "seed " << seed;
    EXPECT_EQ(r.stats.nodes, static_cast<int>(r.tree.nodes.size()));
  }
}

TEST(TangentRrtConnectTest, SolvesThePlanarLoopOfTenLinks) {
  const auto q = LoadLoop("planar_loop10", 8);
  ExpectSolvesEverySeed(*q, 5, 30000);
}

TEST(TangentRrtConnectTest, SolvesThePlanarLoopOfTwentyLinks) {
  const auto q = LoadLoop("planar_loop20", 18);
  ExpectSolvesEverySeed(*q, 3, 60000);
}

}  // namespace
}  // namespace cuik::plan
