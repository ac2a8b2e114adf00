// Charts: the two maps are inverse of each other, the tangent basis is orthonormal and in the
// kernel of the Jacobian, and the polytope starts as the box and is cut as documented.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "atlas/chart.h"
#include "atlas/chart_polytope.h"
#include "atlas_test_support.h"

namespace cuik::atlas {
namespace {

using testing::ParseSystem;

TEST(ChartTest, TangentBasisIsOrthonormalKernel) {
  const ManifoldEquations eq(ParseSystem(testing::kTorus));
  ChartSettings s;
  s.k = 2;
  s.epsilon = 1e-9;
  ChartWorkspace ws;
  const Eigen::Vector3d c(1.5, 0, 0);  // outer equator of the torus
  const auto frame = MakeChartFrame(eq, c, s, ws);
  ASSERT_TRUE(frame.has_value());
  const Eigen::MatrixXd& t = frame->tangent;
  EXPECT_LT((t.transpose() * t - Eigen::Matrix2d::Identity()).norm(), 1e-12);
  Eigen::VectorXd f(1);
  Eigen::MatrixXd j(1, 3);
  eq.Evaluate(c, f, j);
  EXPECT_LT((j * t).norm(), 1e-12);
  EXPECT_EQ(frame->rows, std::vector<int>{0});
}

TEST(ChartTest, MapsAreInverse) {
  for (const char* text : {testing::kSphere, testing::kTorus}) {
    const ManifoldEquations eq(ParseSystem(text));
    ChartSettings s;
    s.k = 2;
    s.epsilon = 1e-10;
    ChartWorkspace ws;
    const Eigen::Vector3d c = text == testing::kSphere ? Eigen::Vector3d(0.6, 0, 0.8)
                                                       : Eigen::Vector3d(0, 1, 0.5);
    const auto frame = MakeChartFrame(eq, c, s, ws);
    ASSERT_TRUE(frame.has_value());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.28, 0.28);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector2d t(u(rng), u(rng));
      Eigen::VectorXd x;
      ASSERT_LT(ChartToManifold(eq, *frame, t, x, s, ws), s.epsilon);
      EXPECT_LT((ManifoldToChart(eq.topology(), *frame, x) - t).norm(), 1e-9);
      // And back: a manifold point maps to t and t maps to the same point.
      Eigen::VectorXd y;
      ASSERT_LT(ChartToManifold(eq, *frame, ManifoldToChart(eq.topology(), *frame, x), y, s, ws), s.epsilon);
      EXPECT_LT((y - x).norm(), 1e-9);
    }
  }
}

TEST(ChartTest, FailsOffTheManifoldAndAtSingularPoints) {
  const ManifoldEquations eq(ParseSystem(testing::kLemniscate));
  ChartSettings s;
  s.k = 1;
  s.epsilon = 1e-9;
  ChartWorkspace ws;
  std::string why;
  EXPECT_FALSE(MakeChartFrame(eq, Eigen::Vector2d(0.5, 0.5), s, ws, &why).has_value());
  EXPECT_NE(why.find("not on the manifold"), std::string::npos);
  EXPECT_FALSE(MakeChartFrame(eq, Eigen::Vector2d(0, 0), s, ws, &why).has_value());
  EXPECT_NE(why.find("dimension 2"), std::string::npos);
  EXPECT_TRUE(MakeChartFrame(eq, Eigen::Vector2d(std::sqrt(2.0), 0), s, ws).has_value());
}

TEST(ChartTest, NeighbourTestRejectsFarAndTiltedCharts) {
  ChartSettings s;
  s.k = 1;
  s.radius = 0.4;
  ChartFrame a{Eigen::Vector2d(0, 0), Eigen::MatrixXd(Eigen::Vector2d(1, 0)), {0}};
  ChartFrame b{Eigen::Vector2d(0.5, 0), Eigen::MatrixXd(Eigen::Vector2d(1, 0)), {0}};
  EXPECT_TRUE(AreNeighbours(Topology(), a, b, s));
  b.centre = Eigen::Vector2d(0.81, 0);  // centres 2R apart or more
  EXPECT_FALSE(AreNeighbours(Topology(), a, b, s));
  b.centre = Eigen::Vector2d(0.3, 0);
  b.tangent = Eigen::Vector2d(std::cos(1.0), std::sin(1.0));  // |det| = 0.54 < 1 - CE
  EXPECT_FALSE(AreNeighbours(Topology(), a, b, s));
}

TEST(ChartPolytopeTest, BoxIsCutByHalfSpaces) {
  ChartPolytope p(2, 1.0);
  EXPECT_EQ(p.vertices().size(), 4u);
  EXPECT_EQ(p.ExternalCount(), 4);
  // Cut the +x side at 0.5: two vertices go, two appear on the plane.
  EXPECT_TRUE(p.Cut(Eigen::Vector2d(1, 0), 0.5, 7));
  EXPECT_EQ(p.vertices().size(), 4u);
  for (const auto& v : p.vertices()) EXPECT_LE(v.t(0), 0.5 + 1e-12);
  EXPECT_TRUE(p.Contains(Eigen::Vector2d(0.49, 0.9)));
  EXPECT_FALSE(p.Contains(Eigen::Vector2d(0.51, 0)));
  // A diagonal cut removes one corner and adds two vertices.
  EXPECT_TRUE(p.Cut(Eigen::Vector2d(-1, -1), 1.0, 8));
  EXPECT_EQ(p.vertices().size(), 5u);
  EXPECT_FALSE(p.Cut(Eigen::Vector2d(1, 0), 5.0, 9));  // misses the polytope
  // Cut everything outside the unit ball away: the chart closes.
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    p.Cut(Eigen::Vector2d(std::cos(a), std::sin(a)), 0.7, 10 + i);
  }
  EXPECT_FALSE(p.open());
}

TEST(ChartPolytopeTest, ThreeDimensionalCutKeepsVerticesOnFaces) {
  ChartPolytope p(3, 1.0);
  EXPECT_EQ(p.vertices().size(), 8u);
  p.Cut(Eigen::Vector3d(1, 1, 1), 1.5, 0);  // removes corner (+,+,+) only: 3 new vertices
  EXPECT_EQ(p.vertices().size(), 10u);
  for (const auto& v : p.vertices()) {
    EXPECT_EQ(v.faces.size(), 3u);
    for (int f : v.faces) {
      const auto& face = p.faces()[f];
      EXPECT_NEAR(face.normal.dot(v.t), face.offset, 1e-12);
    }
  }
}

}  // namespace
}  // namespace cuik::atlas

namespace cuik::atlas {
namespace {

TEST(ManifoldEquationsTest, JacobianMatchesFiniteDifferencesAndUnevaluableFactorsAreRefused) {
  const ManifoldEquations eq(testing::ParseSystem(R"([SYSTEM VARS]
 a : [-4, 4]
 b : [-4, 4]
 c : [-4, 4]
[SYSTEM EQS]
 a*sin(b)*c^2 + cos(a)^2 - b^3 = 0.5;
 a*b*c + exp(c) = 1;
)"));
  const Eigen::Vector3d x(0.3, -0.7, 1.1);
  Eigen::VectorXd f(2), g(2);
  Eigen::MatrixXd j(2, 3);
  eq.Evaluate(x, f, j);
  for (int v = 0; v < 3; ++v) {
    Eigen::Vector3d y = x;
    y(v) += 1e-7;
    eq.Residuals(y, g);
    EXPECT_NEAR((g(0) - f(0)) / 1e-7, j(0, v), 1e-5);
    EXPECT_NEAR((g(1) - f(1)) / 1e-7, j(1, v), 1e-5);
  }
  // Matrix equations are compiled too (tests/unit/atlas_joints); a factor without a point value
  // is refused with its location.
  System s = testing::ParseSystem(testing::kCircle);
  MatrixFactor patch;
  patch.function = "dpa_u";
  s.matrix_equations.emplace_back().products.push_back({patch});
  EXPECT_THROW(ManifoldEquations{s}, InputError);
}

}  // namespace
}  // namespace cuik::atlas
