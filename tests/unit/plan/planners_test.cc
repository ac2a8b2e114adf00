// Every registered planner on the welding_plan query (so planners added to the registry later
// are tested too): solved quickly, with a valid path, the same path for the same seed.
#include <gtest/gtest.h>

#include <chrono>

#include "plan/branch.h"
#include "plan/planner_registry.h"
#include "plan/smoothing.h"
#include "plan_test_support.h"

namespace cuik::plan {
namespace {

using testing::ExpectValidPath;
using testing::LoadWelding;

class EveryPlanner : public ::testing::TestWithParam<std::string> {
 protected:
  // RRT* runs all its iterations (MAX_PLANNING_ITERATIONS of welding_plan.param).
  static PlannerLimits Limits(const testing::WeldingQuery& w, uint64_t seed) {
    PlannerLimits l = w.limits;
    l.seed = seed;
    return l;
  }
};

TEST_P(EveryPlanner, SolvesTheWeldingQueryWithAValidPath) {
  const auto w = LoadWelding();
  const std::unique_ptr<Planner> planner = MakePlanner(GetParam());
  ASSERT_NE(planner, nullptr);
  ASSERT_TRUE(w->options.cost) << "welding_plan's avoid-limits cost";
  const auto begin = std::chrono::steady_clock::now();
  const PlanResult r = planner->Plan(w->space, w->query, Limits(*w, 1), w->options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  ASSERT_TRUE(r.solved) << GetParam() << " after " << r.stats.iterations << " iterations";
  EXPECT_LT(seconds, 5.0);
  ExpectValidPath(w->space, w->query, r.path);
  // The trees hold valid manifold points whose parents are other nodes of the same tree.
  for (size_t i = 0; i < r.tree.nodes.size(); ++i) {
    const TreeNode& n = r.tree.nodes[i];
    EXPECT_TRUE(w->space.IsValid(n.x)) << "node " << i;
    if (n.parent >= 0) {
      ASSERT_LT(n.parent, static_cast<int>(r.tree.nodes.size()));
      EXPECT_NE(n.parent, static_cast<int>(i));
      EXPECT_EQ(r.tree.nodes[n.parent].tree, n.tree);
    }
  }
  EXPECT_EQ(r.stats.nodes, static_cast<int>(r.tree.nodes.size()));
}

TEST_P(EveryPlanner, SameSeedGivesTheSamePath) {
  const auto w = LoadWelding();
  const std::unique_ptr<Planner> planner = MakePlanner(GetParam());
  const PlanResult a = planner->Plan(w->space, w->query, Limits(*w, 7), w->options);
  const PlanResult b = planner->Plan(w->space, w->query, Limits(*w, 7), w->options);
  ASSERT_TRUE(a.solved);
  ASSERT_EQ(a.path.points.size(), b.path.points.size());
  for (size_t i = 0; i < a.path.points.size(); ++i) EXPECT_EQ(a.path.points[i], b.path.points[i]) << i;
  EXPECT_EQ(a.tree.nodes.size(), b.tree.nodes.size());
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryPlanner, ::testing::ValuesIn(PlannerNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(WeldingQueryTest, TheStraightWayIsBlockedByTheBeam) {
  // The greedy on-manifold branch from the start toward the goal (what every planner tries
  // first) does not get there with the beam, so a path has to go around.
  const auto w = LoadWelding();
  PlannerAtlas atlas(w->space);
  BranchRequest rq;
  rq.from = w->query.start;
  rq.target = w->query.goal;
  rq.target_on_manifold = true;
  const BranchResult b = GrowBranch(atlas, rq);
  EXPECT_FALSE(b.reached());
  // Without the collisions the same branch gets there: the beam is what blocks it.
  const auto free = LoadWelding(/*with_collisions=*/false);
  PlannerAtlas free_atlas(free->space);
  const BranchResult straight = GrowBranch(free_atlas, rq);
  ASSERT_TRUE(straight.reached());
  // Going around: even smoothed, the path is much longer than the straight one.
  const PlanResult r = MakePlanner("atlasrrt")->Plan(w->space, w->query, w->limits, w->options);
  ASSERT_TRUE(r.solved);
  const Path smooth = SmoothPath(w->space, r.path, SmoothingOptions{});
  EXPECT_GT(PathLength(smooth), 1.3 * straight.length);
}

TEST(WeldingQueryTest, PlannersRejectAQueryInCollision) {
  const auto w = LoadWelding();
  PlanQuery q = w->query;
  // The torch parallel to the beam (phi = 5 degrees) hits it.
  const std::vector<double> joints{1.820497586987, -0.504511094783, -1.228720029604, 1.3, 0.087266462600};
  q.goal = w->problem->SimplifiedStart(w->problem->PointOfJoints(joints), "test");
  ASSERT_FALSE(w->space.IsValid(q.goal));
  EXPECT_THROW(MakePlanner("atlasrrt")->Plan(w->space, q, w->limits, w->options), std::invalid_argument);
}

}  // namespace
}  // namespace cuik::plan
