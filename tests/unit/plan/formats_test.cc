// The planning files round-trip, and the nearest-neighbour index agrees with brute force.
#include <gtest/gtest.h>

#include "plan/atlas_rrt.h"
#include "plan/nearest_neighbours.h"
#include "plan/path_format.h"
#include "plan/random_stream.h"
#include "plan/tree_format.h"
#include "plan_test_support.h"

namespace cuik::plan {
namespace {

TEST(PlanFormatsTest, PathAndTreeFilesRoundTrip) {
  const auto w = testing::LoadWelding();
  const PlanResult r = AtlasRrt().Plan(w->space, w->query, w->limits, w->options);
  ASSERT_TRUE(r.solved);
  const auto rows = PathRows(*w->problem, r.path);
  const auto back = ParsePathFile(PathFileText(rows), "x_path.sol");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(back[i].size(), rows[i].size());
    for (size_t j = 0; j < rows[i].size(); ++j) EXPECT_NEAR(back[i][j], rows[i][j], 1e-12);
  }
  // Rows read back give the planner's points again (the link variables determine the rest).
  for (size_t i = 0; i < rows.size(); i += 7)
    EXPECT_LE((PointOfPathRow(*w->problem, back[i]) - r.path.points[i]).norm(), 1e-9) << i;

  const std::vector<std::string> names = w->problem->VariableNames();
  const TreeFile t = ParseTreeFile(TreeFileText(r.tree, names), "x.rrt");
  EXPECT_EQ(t.variables, names);
  ASSERT_EQ(t.tree.nodes.size(), r.tree.nodes.size());
  for (size_t i = 0; i < t.tree.nodes.size(); ++i) {
    const TreeNode &a = t.tree.nodes[i], &b = r.tree.nodes[i];
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.tree, b.tree);
    EXPECT_EQ(a.chart, b.chart);
    EXPECT_EQ(a.cost, b.cost);
  }
}

TEST(NearestNeighboursTest, AgreesWithBruteForce) {
  RandomStream rng(3);
  for (int m : {1, 3, 9}) {
    NearestNeighbours index(m);
    std::vector<Eigen::VectorXd> points;
    for (int i = 0; i < 1500; ++i) {
      Eigen::VectorXd x(m);
      for (int j = 0; j < m; ++j) x(j) = rng.Uniform() * (j == 0 ? 10 : 1);  // anisotropic
      points.push_back(x);
      index.Add(x);
      if (i % 97 != 0) continue;
      for (int q = 0; q < 20; ++q) {
        Eigen::VectorXd y(m);
        for (int j = 0; j < m; ++j) y(j) = rng.Uniform() * (j == 0 ? 10 : 1);
        int best = 0;
        for (int p = 1; p <= i; ++p)
          if ((points[p] - y).squaredNorm() < (points[best] - y).squaredNorm()) best = p;
        ASSERT_EQ(index.Nearest(y), best) << "m " << m << " size " << i + 1;
        std::vector<int> within;
        for (int p = 0; p <= i; ++p)
          if ((points[p] - y).norm() <= 0.5) within.push_back(p);
        ASSERT_EQ(index.WithinRadius(y, 0.5), within);
      }
    }
  }
}

TEST(RandomStreamTest, IsReproducibleAndUniformInTheBall) {
  RandomStream a(42), b(42), c(43);
  EXPECT_EQ(a.Bits(), b.Bits());
  EXPECT_NE(RandomStream(42).Bits(), c.Bits());
  int inner = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::VectorXd t = a.InBall(2, 2.0);
    ASSERT_LE(t.norm(), 2.0);
    inner += t.norm() <= 1.0;
  }
  EXPECT_NEAR(inner / 4000.0, 0.25, 0.03);  // area ratio of the inner disc
}

}  // namespace
}  // namespace cuik::plan
