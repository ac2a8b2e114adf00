// The sampled chart polytope (chart_polytope.h, k above max_vertex_dim): its border points are
// uncovered points of the ball's sphere, cuts remove what they cover, a chart whose sphere is all
// covered closes, and atlases of higher-dimensional manifolds built with it are complete, cover
// the manifold and round-trip through the `.atlas` text.
#include <gtest/gtest.h>

#include <random>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "atlas/chart_polytope.h"
#include "atlas_test_support.h"

namespace cuik::atlas {
namespace {

using testing::Connected;
using testing::Options;
using testing::ParseSystem;
using testing::Uncovered;

// Every expandable border point lies on the sphere of radius R and inside every face.
void ExpectBorderPointsUncovered(const ChartPolytope& p) {
  for (const ChartPolytope::Vertex& v : p.vertices()) {
    if (!v.expandable) continue;
    EXPECT_NEAR(v.t.norm(), p.radius(), 1e-12);
    EXPECT_TRUE(p.Contains(v.t, 0));
  }
}

TEST(SampledPolytopeTest, HighDimensionsAreSampledAndLowOnesKeepVertices) {
  const ChartPolytope low = ChartPolytope::ForDimension(4, 1.0, 4, 0);
  EXPECT_FALSE(low.sampled());
  EXPECT_EQ(low.vertices().size(), 16u);
  const ChartPolytope high = ChartPolytope::ForDimension(18, 1.0, 4, 3);
  EXPECT_TRUE(high.sampled());
  EXPECT_TRUE(high.faces().empty());
  EXPECT_TRUE(high.open());
  EXPECT_EQ(high.ExternalCount(), ChartPolytope::kBorderPoints);
  ExpectBorderPointsUncovered(high);
}

TEST(SampledPolytopeTest, CutsRemoveCoveredPointsAndCoveringCutsCloseTheChart) {
  const int k = 8;
  ChartPolytope p = ChartPolytope::SampledBall(k, 1.0, 11);
  // The planes t_i <= 0.3 leave the sphere's points with every coordinate below 0.3 (all of the
  // negative orthant among them): open.
  for (int i = 0; i < k; ++i) {
    p.Cut(Eigen::VectorXd::Unit(k, i), 0.3, i);
    ASSERT_TRUE(p.open()) << i;
    ExpectBorderPointsUncovered(p);
  }
  // With t_i >= -0.3 too, |t|^2 <= 8 * 0.09 < 1: nothing of the sphere is left.
  for (int i = 0; i < k; ++i) p.Cut(-Eigen::VectorXd::Unit(k, i), 0.3, k + i);
  EXPECT_FALSE(p.open());
  EXPECT_TRUE(p.sampling().closed);
  EXPECT_EQ(p.ExternalVertex(0.5), -1);
}

TEST(SampledPolytopeTest, GivingUpEveryDirectionClosesTheChart) {
  // Failed expansions exclude their side of the sphere: a chart whose every expansion fails
  // closes instead of drawing forever.
  ChartPolytope p = ChartPolytope::SampledBall(6, 0.5, 2);
  int give_ups = 0;
  while (p.open() && give_ups < 100000) {
    const int v = p.ExternalVertex(0.0);
    ASSERT_GE(v, 0);
    const Eigen::VectorXd t = p.vertices()[v].t;
    p.GiveUpAt(t);
    EXPECT_FALSE(p.HasExpandable(t));
    ++give_ups;
  }
  EXPECT_FALSE(p.open());
  // Each give-up excludes a cap of angular radius 60 degrees: covering the sphere of R^6 with
  // caps smaller than hemispheres takes at least 7.
  EXPECT_GE(give_ups, 7);
}

TEST(SampledPolytopeTest, SameSeedSameDraws) {
  ChartPolytope a = ChartPolytope::SampledBall(10, 1.0, 5);
  ChartPolytope b = ChartPolytope::SampledBall(10, 1.0, 5);
  const ChartPolytope c = ChartPolytope::SampledBall(10, 1.0, 6);
  ASSERT_EQ(a.vertices().size(), b.vertices().size());
  for (size_t i = 0; i < a.vertices().size(); ++i) EXPECT_EQ(a.vertices()[i].t, b.vertices()[i].t);
  EXPECT_NE(a.vertices()[0].t, c.vertices()[0].t);
  EXPECT_EQ(a.sampling().draws, b.sampling().draws);
}

// The unit 5-sphere in R^6 (k = 5: sampled polytopes).
const char* kFiveSphere = R"([SYSTEM VARS]
 a : [-2, 2]
 b : [-2, 2]
 c : [-2, 2]
 d : [-2, 2]
 e : [-2, 2]
 f : [-2, 2]
[SYSTEM EQS]
 a^2 + b^2 + c^2 + d^2 + e^2 + f^2 = 1;
)";

TEST(SampledPolytopeTest, FiveSphereAtlasClosesCoversAndRoundTrips) {
  const ManifoldEquations eq(ParseSystem(kFiveSphere));
  const AtlasOptions o = Options(5, 0.7);
  Eigen::VectorXd start = Eigen::VectorXd::Zero(6);
  start(5) = 1;
  const AtlasBuild b = BuildAtlas(eq, start, o);
  const Atlas& a = b.atlas;
  ASSERT_TRUE(a.chart(0).polytope.sampled());
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_TRUE(Connected(a));
  for (const Chart& c : a.charts()) {
    Eigen::VectorXd f(1);
    eq.Residuals(c.frame.centre, f);
    EXPECT_LE(f.norm(), o.chart.epsilon);
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd x(6);
    for (int j = 0; j < 6; ++j) x(j) = g(rng);
    points.push_back(x.normalized());
  }
  EXPECT_EQ(Uncovered(a, points), 0) << a.size() << " charts";
  const std::vector<std::string> names{"a", "b", "c", "d", "e", "f"};
  const std::string text = AtlasText(a, names);
  EXPECT_NE(text.find(" border closed 1 seed "), std::string::npos);
  EXPECT_EQ(text.find(" vertices "), std::string::npos);
  const AtlasFile read = ParseAtlasText(text, "five.atlas");
  EXPECT_EQ(AtlasText(read.atlas, read.variables), text);
  EXPECT_EQ(read.atlas.CountOpen(), 0);
  EXPECT_EQ(BuildAtlas(eq, start, o).atlas.size(), a.size());  // reproducible
}

}  // namespace
}  // namespace cuik::atlas
