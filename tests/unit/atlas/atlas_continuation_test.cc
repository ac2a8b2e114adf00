// The continuation in rounds (atlas_continuation.h), as the service runs it: the atlas for a batch
// size is complete and covers the manifold, and it does not depend on how a round's expansions
// are split among workers or in which order their results arrive.
#include <gtest/gtest.h>

#include <random>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_continuation.h"
#include "atlas/atlas_format.h"
#include "atlas_test_support.h"

namespace cuik::atlas {
namespace {

using testing::Connected;
using testing::Options;
using testing::ParseSystem;
using testing::Uncovered;

std::vector<Eigen::VectorXd> SpherePoints(int n) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < n; ++i) points.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  return points;
}

// Runs the continuation with each round's expansions computed in `workers` interleaved shares,
// each share by its own workspace, and the shares' results delivered in reverse order.
Atlas BuildInShares(const ManifoldEquations& eq, const Eigen::VectorXd& start, const AtlasOptions& o,
                    int batch, int workers) {
  AtlasContinuation c(eq, start, o);
  while (!c.Done()) {
    const std::vector<ExpansionRequest> round = c.NextRound(batch);
    std::vector<ExpansionResult> results(round.size());
    for (int w = workers - 1; w >= 0; --w) {
      ChartWorkspace ws;
      std::vector<ExpansionRequest> share;
      std::vector<size_t> where;
      for (size_t i = w; i < round.size(); i += workers) {
        share.push_back(round[i]);
        where.push_back(i);
      }
      std::vector<ExpansionResult> r = ExpandRound(eq, share, o, ws);
      for (size_t j = 0; j < r.size(); ++j) results[where[j]] = std::move(r[j]);
    }
    c.ApplyRound(round, std::move(results));
  }
  return c.Release().atlas;
}

TEST(AtlasContinuationTest, BatchOfOneIsTheSequentialAtlas) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  const AtlasOptions o = Options(2);
  const Eigen::Vector3d start(0, 0, 1);
  EXPECT_EQ(AtlasText(BuildInShares(eq, start, o, 1, 1), {"x", "y", "z"}),
            AtlasText(BuildAtlas(eq, start, o).atlas, {"x", "y", "z"}));
}

TEST(AtlasContinuationTest, BatchedAtlasIsCompleteAndCoversTheSphere) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  for (int batch : {2, 8, 32}) {
    AtlasOptions o = Options(2);
    o.batch = batch;
    const AtlasBuild b = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), o);
    EXPECT_EQ(b.atlas.CountOpen(), 0) << batch;
    EXPECT_TRUE(Connected(b.atlas)) << batch;
    EXPECT_EQ(Uncovered(b.atlas, SpherePoints(2000)), 0) << batch;
    EXPECT_EQ(b.stats.expansions, b.stats.duplicates + (b.atlas.size() - 1) + b.stats.failed +
                                      b.stats.out_of_domain)
        << batch;
  }
}

TEST(AtlasContinuationTest, AtlasDoesNotDependOnHowARoundIsShared) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  AtlasOptions o = Options(2);
  const Eigen::Vector3d start(0, 0, 1);
  o.batch = 16;
  const std::string one = AtlasText(BuildInShares(eq, start, o, 16, 1), {"x", "y", "z"});
  EXPECT_EQ(AtlasText(BuildInShares(eq, start, o, 16, 3), {"x", "y", "z"}), one);
  EXPECT_EQ(AtlasText(BuildInShares(eq, start, o, 16, 16), {"x", "y", "z"}), one);
  EXPECT_EQ(AtlasText(BuildAtlas(eq, start, o).atlas, {"x", "y", "z"}), one);
}

}  // namespace
}  // namespace cuik::atlas
