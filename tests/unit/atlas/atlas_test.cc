// Atlases of manifolds whose shape is known: every chart centre is on the manifold, the atlas
// closes (no open chart), its charts are connected and points sampled on the manifold lie in
// some chart's domain; bifurcations of a figure eight and of two crossing planes are found and
// the atlas continues on every branch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "atlas_test_support.h"

namespace cuik::atlas {
namespace {

using testing::Connected;
using testing::Options;
using testing::ParseSystem;
using testing::Uncovered;

void ExpectCentresOnManifold(const ManifoldEquations& eq, const Atlas& atlas, double epsilon) {
  Eigen::VectorXd f(eq.rows());
  for (const Chart& c : atlas.charts()) {
    eq.Residuals(c.frame.centre, f);
    EXPECT_LE(f.norm(), epsilon);
  }
}

TEST(AtlasTest, CircleClosesWithChartsAboutRApart) {
  const ManifoldEquations eq(ParseSystem(testing::kCircle));
  const AtlasOptions o = Options(1);
  const AtlasBuild b = BuildAtlas(eq, Eigen::Vector2d(1, 0), o);
  const Atlas& a = b.atlas;
  ExpectCentresOnManifold(eq, a, o.chart.epsilon);
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_EQ(a.CountFrontier(), 0);
  EXPECT_EQ(a.CountSingular(), 0);
  EXPECT_TRUE(Connected(a));
  // Each domain covers at most an arc of 2R, consecutive centres are at most R apart.
  const double length = 2 * std::numbers::pi;
  EXPECT_GE(a.size(), length / (2 * o.chart.radius));
  EXPECT_LE(a.size(), 2 * length / o.chart.radius);
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 720; ++i) {
    const double t = 2 * std::numbers::pi * i / 720;
    points.push_back(Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  EXPECT_EQ(Uncovered(a, points), 0);
  EXPECT_GT(Uncovered(a, {Eigen::Vector2d(0.5, 0)}), 0);  // off the manifold: not in a chart
}

std::vector<Eigen::VectorXd> SpherePoints(int n) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(g(rng), g(rng), g(rng));
    points.push_back(p.normalized());
  }
  return points;
}

TEST(AtlasTest, SphereIsCoveredByAClosedConnectedAtlas) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  const AtlasOptions o = Options(2);
  const AtlasBuild b = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), o);
  const Atlas& a = b.atlas;
  ExpectCentresOnManifold(eq, a, o.chart.epsilon);
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_EQ(a.CountFrontier(), 0);
  EXPECT_TRUE(Connected(a));
  // A domain lies in a ball of radius R: at least area / (pi R^2) charts are needed.
  const double area = 4 * std::numbers::pi;
  const double disc = std::numbers::pi * o.chart.radius * o.chart.radius;
  EXPECT_GE(a.size(), area / disc);
  EXPECT_LE(a.size(), 6 * area / disc);
  EXPECT_EQ(Uncovered(a, SpherePoints(2000)), 0);
}

TEST(AtlasTest, TorusIsCoveredByAClosedConnectedAtlas) {
  const ManifoldEquations eq(ParseSystem(testing::kTorus));
  const AtlasOptions o = Options(2, 0.3);
  const AtlasBuild b = BuildAtlas(eq, Eigen::Vector3d(1.5, 0, 0), o);
  const Atlas& a = b.atlas;
  ExpectCentresOnManifold(eq, a, o.chart.epsilon);
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_EQ(a.CountFrontier(), 0);
  EXPECT_TRUE(Connected(a));
  const double area = 4 * std::numbers::pi * std::numbers::pi * 1.0 * 0.5;
  const double disc = std::numbers::pi * o.chart.radius * o.chart.radius;
  EXPECT_GE(a.size(), area / disc);
  EXPECT_LE(a.size(), 6 * area / disc);
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 30; ++j) {
      const double u = 2 * std::numbers::pi * (i + 0.37) / 60;
      const double v = 2 * std::numbers::pi * (j + 0.71) / 30;
      const double rho = 1 + 0.5 * std::cos(v);
      points.push_back(Eigen::Vector3d(rho * std::cos(u), rho * std::sin(u), 0.5 * std::sin(v)));
    }
  EXPECT_EQ(Uncovered(a, points), 0);
}

// The neighbour grid only gathers candidates (re-choosing its axes at 64 and 256 charts): every
// pair of charts that pass the neighbour test must have found each other, as an all-pairs scan
// finds them.
TEST(AtlasTest, NeighbourListsEqualAnAllPairsScanAfterTheGridIsReChosen) {
  const ManifoldEquations eq(ParseSystem(testing::kTorus));
  const AtlasOptions o = Options(2, 0.2);  // about 450 charts
  const Atlas& a = BuildAtlas(eq, Eigen::Vector3d(1.5, 0, 0), o).atlas;
  ASSERT_GT(a.size(), 256);
  int pairs = 0;
  for (int i = 0; i < a.size(); ++i) {
    std::vector<int> expected;
    for (int j = 0; j < a.size(); ++j)
      if (j != i && AreNeighbours(a.topology(), a.chart(i).frame, a.chart(j).frame, o.chart))
        expected.push_back(j);
    std::vector<int> got = a.chart(i).neighbours;
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "chart " << i;
    pairs += static_cast<int>(expected.size());
  }
  EXPECT_GT(pairs, 2 * a.size());
}

std::vector<Eigen::VectorXd> LemniscatePoints() {
  std::vector<Eigen::VectorXd> points;
  for (int lobe = 0; lobe < 2; ++lobe)
    for (int i = 1; i < 200; ++i) {
      const double t = -std::numbers::pi / 4 + std::numbers::pi / 2 * i / 200;
      const double r = std::sqrt(2 * std::cos(2 * t));
      const double s = lobe == 0 ? 1 : -1;
      points.push_back(Eigen::Vector2d(s * r * std::cos(t), r * std::sin(t)));
    }
  return points;
}

TEST(AtlasTest, FigureEightBifurcationIsFoundAtTheNode) {
  const ManifoldEquations eq(ParseSystem(testing::kLemniscate));
  for (int detect : {1, 2}) {
    const AtlasOptions o = Options(1, 0.2, detect);
    const AtlasBuild b = BuildAtlas(eq, Eigen::Vector2d(std::sqrt(2.0), 0), o);
    const Atlas& a = b.atlas;
    ExpectCentresOnManifold(eq, a, o.chart.epsilon);
    EXPECT_EQ(a.CountOpen(), 0);
    ASSERT_GE(a.CountSingular(), 1) << "detect " << detect;
    for (const Chart& c : a.charts())
      if (c.singular) {
        EXPECT_LT(c.frame.centre.norm(), 1e-4);
      }
    EXPECT_EQ(Uncovered(a, LemniscatePoints()), 0);
  }
}

std::vector<Eigen::VectorXd> PlanePoints(bool x_plane) {
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double u = -0.55 + 1.1 * i / 20;
      const double v = -0.55 + 1.1 * j / 20;
      points.push_back(x_plane ? Eigen::Vector3d(0, u, v) : Eigen::Vector3d(u, 0, v));
    }
  return points;
}

TEST(AtlasTest, CrossingPlanesAreBothTracedWithBifurcationDetection) {
  const ManifoldEquations eq(ParseSystem(testing::kCrossingPlanes));
  const Eigen::Vector3d start(0, 0.5, 0.1);  // on the plane x = 0
  {
    const AtlasBuild b = BuildAtlas(eq, start, Options(2, 0.3, 0));
    EXPECT_EQ(Uncovered(b.atlas, PlanePoints(true)), 0);
    EXPECT_GT(Uncovered(b.atlas, PlanePoints(false)), 0);  // the other plane is never reached
    EXPECT_EQ(b.atlas.CountSingular(), 0);
  }
  for (int detect : {1, 2}) {
    const AtlasOptions o = Options(2, 0.3, detect);
    const AtlasBuild b = BuildAtlas(eq, start, o);
    const Atlas& a = b.atlas;
    ExpectCentresOnManifold(eq, a, o.chart.epsilon);
    EXPECT_EQ(a.CountOpen(), 0);
    EXPECT_GT(a.CountFrontier(), 0);  // the planes leave the box [-1, 1]^3
    ASSERT_GE(a.CountSingular(), 1);
    for (const Chart& c : a.charts())
      if (c.singular) {
        // Next to a singular point the chart map is ill-conditioned: the located point is on
        // the manifold (to EPSILON) but only about 1e-3 from the singular line (R = 0.3).
        EXPECT_LT(std::hypot(c.frame.centre(0), c.frame.centre(1)), 1e-2);
      }
    EXPECT_EQ(Uncovered(a, PlanePoints(true)), 0) << "detect " << detect;
    EXPECT_EQ(Uncovered(a, PlanePoints(false)), 0) << "detect " << detect;
  }
}

TEST(AtlasTest, SameSeedSameAtlasAndTextRoundTrips) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  const std::vector<std::string> names{"x", "y", "z"};
  const AtlasBuild a = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), Options(2, 0.4, 0, 5));
  const AtlasBuild b = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), Options(2, 0.4, 0, 5));
  const std::string text = AtlasText(a.atlas, names);
  EXPECT_EQ(text, AtlasText(b.atlas, names));
  const AtlasFile read = ParseAtlasText(text, "s.atlas");
  EXPECT_EQ(read.variables, names);
  EXPECT_EQ(AtlasText(read.atlas, read.variables), text);
  // Another seed picks other corners: still a valid closed atlas.
  const AtlasBuild c = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), Options(2, 0.4, 0, 6));
  EXPECT_EQ(c.atlas.CountOpen(), 0);
  EXPECT_EQ(Uncovered(c.atlas, SpherePoints(500)), 0);
}

TEST(AtlasTest, MaxChartsStopsTheContinuation) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  AtlasOptions o = Options(2, 0.2);
  o.max_charts = 10;
  const AtlasBuild b = BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), o);
  EXPECT_EQ(b.atlas.size(), 10);
  EXPECT_GT(b.atlas.CountOpen(), 0);
}

TEST(AtlasTest, BadStartPointsAreRefused) {
  const ManifoldEquations eq(ParseSystem(testing::kSphere));
  EXPECT_THROW(BuildAtlas(eq, Eigen::Vector3d(0, 0, 0.9), Options(2)), std::invalid_argument);
  EXPECT_THROW(BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), Options(1)), std::invalid_argument);
  EXPECT_THROW(BuildAtlas(eq, Eigen::Vector2d(0, 1), Options(2)), std::invalid_argument);
}

TEST(AtlasFormatTest, MalformedTextIsLocated) {
  try {
    ParseAtlasText("CUIK_ATLAS 1\nambient 2 manifold x\n", "bad.atlas");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 20);
  }
  EXPECT_THROW(ParseAtlasText("CUIK_ATLAS 1\nambient 2", "bad.atlas"), InputError);
}

}  // namespace
}  // namespace cuik::atlas
