// Properties of individual planners and of smoothing: smoothing never lengthens a path and keeps
// it valid; AtlasRRT*'s path does not get longer with more iterations; T-RRT keeps the cost of
// its path lower than AtlasRRT where the cost is low only along one way.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "atlas/manifold.h"
#include "expr/cuik_parser.h"
#include "plan/atlas_rrt.h"
#include "plan/atlas_rrt_star.h"
#include "plan/atlas_trrt.h"
#include "plan/smoothing.h"
#include "plan_test_support.h"

namespace cuik::plan {
namespace {

using testing::ExpectValidPath;
using testing::LoadWelding;
using testing::MaxCost;

TEST(SmoothingTest, NeverLengthensAndKeepsThePathValid) {
  const auto w = LoadWelding();
  for (uint64_t seed : {1, 2, 3}) {
    PlannerLimits l = w->limits;
    l.seed = seed;
    const PlanResult r = AtlasRrt().Plan(w->space, w->query, l, w->options);
    ASSERT_TRUE(r.solved);
    for (SmoothingMethod method : {SmoothingMethod::kShortcut, SmoothingMethod::kRandom}) {
      SmoothingOptions o;
      o.method = method;
      o.iterations = method == SmoothingMethod::kShortcut ? 3 : 100;
      o.seed = seed;
      SmoothingStats stats;
      const Path s = SmoothPath(w->space, r.path, o, &stats);
      EXPECT_LE(PathLength(s), PathLength(r.path) + 1e-12) << "seed " << seed;
      ExpectValidPath(w->space, w->query, s);
      EXPECT_GT(stats.attempts, 0);
      // A random RRT path always has shortcuts on this surface.
      EXPECT_LT(PathLength(s), PathLength(r.path)) << "seed " << seed;
    }
  }
}

TEST(SmoothingTest, ShortcutsFollowTheManifold) {
  // Points along an arc of the unit circle: a connection can only follow the arc (the chord is
  // off the manifold), so the length stays that of the arc.
  const System system = ParseCuik("[SYSTEM VARS]\n x : [-2, 2]\n y : [-2, 2]\n[SYSTEM EQS]\n x^2 + y^2 = 1;\n",
                                  "circle.cuik", Params{});
  const atlas::ManifoldEquations eq(system);
  ConstrainedSpace space;
  space.equations = &eq;
  space.chart.k = 1;
  space.chart.epsilon = 1e-9;
  Path p;
  for (int i = 0; i <= 20; ++i) p.points.push_back(Eigen::Vector2d(std::cos(0.03 * i), std::sin(0.03 * i)));
  const Path s = SmoothPath(space, p, SmoothingOptions{});
  EXPECT_LE(PathLength(s), PathLength(p) + 1e-12);
  EXPECT_GE(PathLength(s), 0.6 * (1 - 1e-3));  // the arc (0.6), not the chord (0.591)
  for (const Eigen::VectorXd& x : s.points) EXPECT_NEAR(x.norm(), 1.0, 1e-9);
}

TEST(AtlasRrtStarTest, PathLengthDoesNotIncreaseWithMoreIterations) {
  const auto w = LoadWelding();
  // The same seed: a longer run is a continuation of a shorter one.
  double previous = std::numeric_limits<double>::infinity();
  int solved = 0;
  for (int iterations : {800, 1100, 1400}) {
    PlannerLimits l = w->limits;
    l.max_iterations = iterations;
    const PlanResult r = AtlasRrtStar().Plan(w->space, w->query, l, w->options);
    if (!r.solved) {
      EXPECT_EQ(solved, 0) << "a longer run lost the path";
      continue;
    }
    ++solved;
    ExpectValidPath(w->space, w->query, r.path);
    const double length = PathLength(r.path);
    EXPECT_LE(length, previous + 1e-9) << iterations << " iterations";
    previous = length;
  }
  EXPECT_GE(solved, 2);
}

TEST(AtlasRrtStarTest, NodeCostsAreLengthsFromTheRoot) {
  // After rewiring, a node's cost is its parent's plus the connection (at least the straight
  // distance); the path's length is the goal node's cost.
  const auto w = LoadWelding();
  PlannerLimits l = w->limits;
  l.max_iterations = 900;
  const PlanResult r = AtlasRrtStar().Plan(w->space, w->query, l, w->options);
  ASSERT_TRUE(r.solved);
  int bad = 0;
  const TreeNode* goal = nullptr;
  for (const TreeNode& n : r.tree.nodes) {
    if (n.parent < 0) {
      bad += n.cost != 0;
      continue;
    }
    const TreeNode& p = r.tree.nodes[n.parent];
    bad += n.cost < p.cost + (n.x - p.x).norm() - 1e-9;
    if (n.x == w->query.goal) goal = &n;
  }
  EXPECT_EQ(bad, 0);
  ASSERT_NE(goal, nullptr);
  EXPECT_NEAR(goal->cost, PathLength(r.path), 1e-9);
}

TEST(AtlasRrtTest, OneTreeModeGivesAValidPath) {
  const auto w = LoadWelding();
  PlannerOptions o = w->options;
  o.bidirectional = false;
  const PlanResult r = AtlasRrt().Plan(w->space, w->query, w->limits, o);
  ASSERT_TRUE(r.solved);
  ExpectValidPath(w->space, w->query, r.path);
  for (const TreeNode& n : r.tree.nodes) EXPECT_EQ(n.tree, 0);
}

TEST(AtlasRrtStarTest, GammaZeroStopsAtTheFirstPath) {
  const auto w = LoadWelding();
  PlannerOptions o = w->options;
  o.gamma = 0;
  PlannerLimits l = w->limits;
  l.max_iterations = 100000;
  const PlanResult r = AtlasRrtStar().Plan(w->space, w->query, l, o);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.stats.iterations, 100000);
  ExpectValidPath(w->space, w->query, r.path);
}

// The unit sphere with the cost z^2: start and goal on the equator, where the cost is 0. Any
// path wandering off the equator pays for it; T-RRT's transition test keeps its tree near the
// equator, AtlasRRT's tree covers the sphere.
struct SphereProblem {
  System system = ParseCuik(
      "[SYSTEM VARS]\n x : [-2, 2]\n y : [-2, 2]\n z : [-2, 2]\n[SYSTEM EQS]\n x^2 + y^2 + z^2 = 1;\n",
      "sphere.cuik", Params{});
  atlas::ManifoldEquations eq{system};
  ConstrainedSpace space;
  PlanQuery query{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0)};
  SphereProblem() {
    space.equations = &eq;
    space.chart.k = 2;
    space.chart.epsilon = 1e-9;
    space.chart.radius = 0.3;
    space.delta = 0.05;
    space.sampling_radius = 0.6;
  }
};

TEST(AtlasTrrtTest, FollowsTheLowCostValley) {
  SphereProblem s;
  PlannerOptions o;
  o.cost = [](const Eigen::VectorXd& x) { return x(2) * x(2); };
  int lower = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    PlannerLimits l;
    l.seed = seed;
    l.max_seconds = 10;
    const PlanResult t = AtlasTrrt().Plan(s.space, s.query, l, o);
    const PlanResult r = AtlasRrt().Plan(s.space, s.query, l, o);
    ASSERT_TRUE(t.solved && r.solved) << seed;
    ExpectValidPath(s.space, s.query, t.path);
    EXPECT_LT(MaxCost(o.cost, t.path), 0.1) << seed;
    lower += MaxCost(o.cost, t.path) < MaxCost(o.cost, r.path);
  }
  EXPECT_EQ(lower, 5);
}

TEST(AtlasTrrtTest, RequiresACost) {
  SphereProblem s;
  EXPECT_THROW(AtlasTrrt().Plan(s.space, s.query, PlannerLimits{}, PlannerOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace cuik::plan
