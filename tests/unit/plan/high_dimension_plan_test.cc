// AtlasRRT and GBF in a high-dimensional C-space: the pinned planar loops of 10 and 20 links (k = 8
// and 18, self collisions checked), loaded as `cuik plan` loads them. With chart polytopes kept by
// their 2^k box vertices the planner solved none of 20 seeds in 10 s; with the sampled polytopes it
// solves the seeds tried here with a valid path.
#include <gtest/gtest.h>

#include <cstdio>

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

// Solves with the given planner and bidirectionality for seeds 1..seeds, each within max_nodes
// tree nodes (a bound on work, not on time, so the test does not depend on the machine's load),
// with a valid path.
void ExpectSolvesEverySeed(const LoopQuery& q, const std::string& planner, bool bidirectional,
                           int seeds, int max_nodes) {
  PlannerOptions options = q.options;
  options.bidirectional = bidirectional;
  const std::unique_ptr<Planner> p = MakePlanner(planner);
  ASSERT_NE(p, nullptr);
  for (int seed = 1; seed <= seeds; ++seed) {
    PlannerLimits limits = PlanningLimits(q.problem->loaded.ready.params, seed);
    limits.max_nodes = max_nodes;
    limits.max_seconds = 300;  // only a guard: the node bound decides
    const PlanResult r = p->Plan(q.space, q.query, limits, options);
    ASSERT_TRUE(r.solved) << planner << " seed " << seed << " after " << r.stats.seconds << " s, "
                          << r.stats.nodes << " nodes, " << r.stats.charts << " charts";
    std::printf("%s seed %d: %.2f s, %d nodes, %d charts\n", planner.c_str(), seed, r.stats.seconds,
                static_cast<int>(r.stats.nodes), static_cast<int>(r.stats.charts));
    ExpectValidPath(q.space, q.query, r.path);
    // Lazy charts (the tree planners): a handful per DELTA-long stretch at most, not one per node.
    if (planner != "gbf") EXPECT_LT(r.stats.charts, r.stats.nodes) << "seed " << seed;
  }
}

TEST(HighDimensionPlanTest, AtlasRrtSolvesThePlanarLoopOfTenLinks) {
  const auto q = LoadLoop("planar_loop10", 8);
  ASSERT_EQ(q->space.chart.k, 8);
  ASSERT_GT(q->space.chart.k, q->space.chart.max_vertex_dim);  // sampled polytopes
  // The example's SAMPLING = AMBIENT_SAMPLING: 20 of seeds 1..20 within 10 s (cuik_plan_bench),
  // seeds 1 and 2 in 909 and 2,071 nodes. With tangent sampling 11 to 17 of 20 did (seeds 1
  // and 2 in 14,633 and 25,906 nodes); the vertex polytopes solved none. The node bound leaves
  // room above those.
  ASSERT_TRUE(q->options.ambient_sampling);
  ExpectSolvesEverySeed(*q, "atlasrrt", /*bidirectional=*/true, 2, 60000);
}

TEST(HighDimensionPlanTest, AtlasRrtSolvesThePlanarLoopOfTwentyLinks) {
  const auto q = LoadLoop("planar_loop20", 18);
  ASSERT_TRUE(q->options.ambient_sampling);
  // With tangent sampling none of 20 seeds succeeded within 10 s: every connection attempt hit
  // a collision at its first step, from the same few nodes of the other tree. Ambient samples:
  // 20 of 20 (median 7,934 nodes).
  ExpectSolvesEverySeed(*q, "atlasrrt", /*bidirectional=*/true, 2, 60000);
}


// GBF in many dimensions: charts are never closed by their neighbours there, so an extension
// counts against the chart it came from (atlas_gbf.cc). Before, a chart kept its key while its
// random extensions succeeded and was popped again and again: planar_loop20 used 13,515 charts
// in 10 s and solved 1 of 3 seeds; now seeds 1-5 need a median of 2,871 charts (loop10: 2,127
// -> 546). The chart bound (GBF's nodes are its charts) is on work, not time.
TEST(HighDimensionPlanTest, GbfSolvesThePlanarLoopsOfTenAndTwentyLinks) {
  for (const auto& [name, k] : {std::pair{"planar_loop10", 8}, std::pair{"planar_loop20", 18}}) {
    const auto q = LoadLoop(name, k);
    ASSERT_GT(q->space.chart.k, q->space.chart.max_vertex_dim);
    ExpectSolvesEverySeed(*q, "gbf", /*bidirectional=*/false, 2, 8000);
  }
}


// AtlasRRT*'s rewiring radius is capped at R: uncapped, GAMMA (log n / n)^(1/8) stayed above 2
// (every node a neighbour of every new point, O(n) walks each) and none of 3 seeds found a path
// of the loop of 10 links in 10 s; capped, 3 of 3 did (cuik_plan_bench, load 6). Seed 1 has a
// path within 400 iterations (10,751 nodes). Bounded by iterations, not time.
TEST(HighDimensionPlanTest, AtlasRrtStarSolvesThePlanarLoopOfTenLinks) {
  const auto q = LoadLoop("planar_loop10", 8);
  PlannerLimits limits = PlanningLimits(q->problem->loaded.ready.params, 1);
  limits.max_iterations = 400;
  limits.max_seconds = 300;  // only a guard
  const PlanResult r = MakePlanner("atlasrrtstar")->Plan(q->space, q->query, limits, q->options);
  ASSERT_TRUE(r.solved) << r.stats.iterations << " iterations, " << r.stats.nodes << " nodes";
  std::printf("atlasrrtstar seed 1: %.2f s, %d nodes, %d charts\n", r.stats.seconds, static_cast<int>(r.stats.nodes),
              static_cast<int>(r.stats.charts));
  ExpectValidPath(q->space, q->query, r.path);
}

}  // namespace
}  // namespace cuik::plan
