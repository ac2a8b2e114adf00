// The atlas's view of matrix (loop) equations: analytic derivatives against finite differences,
// the entries kept, the structural rank of the redundant rotation rows, and the chart maps and an
// atlas on a loop equation compared with the same mechanism written as scalar equations in the
// same variables.
#include <gtest/gtest.h>

#include <cmath>

#include "atlas/atlas_builder.h"
#include "atlas/chart.h"
#include "atlas/manifold.h"
#include "expr/cuik_parser.h"
#include "numeric/matrix_equation.h"

namespace cuik::atlas {
namespace {

System Parse(const std::string& text) { return ParseCuik(text, "test.cuik", Params{}); }

// Every kind of factor the JOINTS formulation (and hand-written files) use, with inverses,
// constant arguments and a variable used twice; not a solvable loop, only a function to derive.
const char* kSpatial = R"([SYSTEM VARS]
 a : [-3, 3]
 b : [-3, 3]
 c : [-3, 3]
 d : [-2, 2]
 e : [-2, 2]
[SYSTEM EQS]
 Rx(a)*Ty(e)*Rz(c)^-1*Tx(d)*Ry(b)*Tr(0,-1,0,0.4; 1,0,0,1.1; 0,0,1,-0.2)^-1*Tz(a)*Ry(0.3)*Tv(1,2,3,b)^-1*Rz(d)*Tx(d)^-1 = Id;
)";

// The FORMATS.md example: three unit bars closing on a fixed frame, a planar loop.
const char* kPlanarLoop = R"([SYSTEM VARS]
 q1 ~ [-pi,pi] q2 ~ [-pi,pi] q3 ~ [-pi,pi]
[SYSTEM EQS]
 Rz(q1)*Tx(1)*Rz(q2)*Tx(1)*Rz(q3)*Tx(1)*Tr(0,-1,0,0.4; 1,0,0,1.1; 0,0,1,0)^-1 = Id;
)";

// A four-bar in absolute link angles (crank t1 from O, coupler t2, rocker t3 from D = (3, 0)):
// as one loop equation whose rotations cancel, and as the two scalar closure equations.
const char* kFourBarVars = R"([SYSTEM VARS]
 t1 : [-1.5, 1.5]
 t2 : [-3.1, 3.1]
 t3 : [-3.1, 3.1]
[SYSTEM EQS]
)";
const char* kFourBarLoop =
    " Rz(t1)*Tx(1)*Rz(t1)^-1*Rz(t2)*Tx(3.2)*Rz(t2)^-1*Rz(t3)*Tx(2.4)^-1*Rz(t3)^-1*Tx(3)^-1 = Id;\n";
const char* kFourBarScalar =
    " cos(t1) + 3.2*cos(t2) - 2.4*cos(t3) = 3;\n sin(t1) + 3.2*sin(t2) - 2.4*sin(t3) = 0;\n";

double MaxFiniteDifferenceError(const ManifoldEquations& eq, const Eigen::VectorXd& x) {
  const int n = eq.rows(), m = eq.ambient_dim();
  Eigen::VectorXd f(n), fp(n), fm(n);
  Eigen::MatrixXd j(n, m);
  eq.Evaluate(x, f, j);
  double worst = 0;
  const double h = 1e-6;
  for (int v = 0; v < m; ++v) {
    Eigen::VectorXd y = x;
    y(v) += h;
    eq.Residuals(y, fp);
    y(v) -= 2 * h;
    eq.Residuals(y, fm);
    worst = std::max(worst, ((fp - fm) / (2 * h) - j.col(v)).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(MatrixRowsTest, AnalyticJacobianMatchesCentralDifferences) {
  const ManifoldEquations eq(Parse(kSpatial));
  ASSERT_EQ(eq.rows(), 12);  // a spatial product: no entry vanishes identically
  Eigen::VectorXd f(12);
  Eigen::MatrixXd j(12, 5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = 2.0 * Eigen::VectorXd::Random(5);
    EXPECT_LT(MaxFiniteDifferenceError(eq, x), 1e-7) << "at trial " << trial;
    // Residuals and Evaluate agree.
    Eigen::VectorXd g(12);
    eq.Evaluate(x, f, j);
    eq.Residuals(x, g);
    EXPECT_LT((f - g).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(MatrixRowsTest, ResidualsAreTheEntriesOfTheProductMinusIdentity) {
  const System s = Parse(kSpatial);
  const ManifoldEquations eq(s);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(5);
  const std::vector<double> point(x.data(), x.data() + 5);
  const Eigen::Matrix4d p = EvaluateProduct(s.matrix_equations[0].products[0], point) - Eigen::Matrix4d::Identity();
  Eigen::VectorXd f(eq.rows());
  eq.Residuals(x, f);
  const MatrixRows& rows = eq.matrix_rows();
  for (int i = 0; i < rows.rows(); ++i) {
    const auto [r, c] = rows.entry(0, i);
    EXPECT_NEAR(f(rows.first_row(0) + i), p(r, c), 1e-14);
  }
  EXPECT_NEAR(f.cwiseAbs().maxCoeff(), MatrixResidual(s.matrix_equations[0], point), 1e-14);
}

TEST(MatrixRowsTest, PlanarLoopKeepsOnlyTheInPlaneEntries) {
  const ManifoldEquations eq(Parse(kPlanarLoop));
  ASSERT_EQ(eq.rows(), 6);  // R00 R01 R10 R11 (rotation about z) and the x, y translations
  for (int i = 0; i < 6; ++i) {
    const auto [r, c] = eq.matrix_rows().entry(0, i);
    EXPECT_LT(r, 2);
    EXPECT_NE(c, 2);
  }
  // A loop whose rotations cancel keeps only its two translation rows.
  const ManifoldEquations bar(Parse(std::string(kFourBarVars) + kFourBarLoop));
  EXPECT_EQ(bar.rows(), 2);
}

TEST(MatrixRowsTest, RotationRowsHaveStructuralRankThreeAnywhere) {
  // Nine rotation rows of a product of rotations: rank <= 3 at every point, on the loop or not.
  const ManifoldEquations eq(Parse(kSpatial));
  Eigen::VectorXd f(12);
  Eigen::MatrixXd j(12, 5);
  for (int trial = 0; trial < 10; ++trial) {
    eq.Evaluate(2.0 * Eigen::VectorXd::Random(5), f, j);
    Eigen::MatrixXd rotation(9, 5);
    int n = 0;
    for (int i = 0; i < 12; ++i)
      if (eq.matrix_rows().entry(0, i).second < 3) rotation.row(n++) = j.row(i);
    ASSERT_EQ(n, 9);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(rotation);
    EXPECT_LT(svd.singularValues()(3), 1e-12 * svd.singularValues()(0));
    EXPECT_GT(svd.singularValues()(2), 1e-6);
    EXPECT_EQ(KernelOf(j, 1e-8).rank, 5);  // 12 rows, 5 variables: full column rank generically
  }
}

// A point of the four-bar: the crank at t1, the coupler-rocker elbow on the upper side.
Eigen::Vector3d FourBarPoint(double t1) {
  const Eigen::Vector2d p(std::cos(t1), std::sin(t1)), dd(3, 0);
  const Eigen::Vector2d r = dd - p;
  const double l = r.norm(), b = 3.2, c = 2.4;
  const double along = (b * b - c * c + l * l) / (2 * l), h = std::sqrt(b * b - along * along);
  const Eigen::Vector2d u = r / l, n(-u.y(), u.x());
  const Eigen::Vector2d q = p + along * u + h * n;  // coupler tip
  return {t1, std::atan2(q.y() - p.y(), q.x() - p.x()), std::atan2(q.y(), q.x() - 3)};
}

TEST(MatrixRowsTest, ChartMapsOnALoopAreInverse) {
  const ManifoldEquations eq(Parse(std::string(kFourBarVars) + kFourBarLoop));
  ChartSettings s;
  s.k = 1;
  ChartWorkspace ws;
  const Eigen::VectorXd c = FourBarPoint(0.3);
  std::string why;
  const auto frame = MakeChartFrame(eq, c, s, ws, &why);
  ASSERT_TRUE(frame) << why;
  for (double t : {-0.35, -0.1, 0.2, 0.38}) {
    Eigen::VectorXd x;
    const Eigen::VectorXd tv = Eigen::VectorXd::Constant(1, t);
    EXPECT_LE(ChartToManifold(eq, *frame, tv, x, s, ws), s.epsilon);
    EXPECT_NEAR(ManifoldToChart(eq.topology(), *frame, x)(0), t, s.epsilon);
  }
}

TEST(MatrixRowsTest, LoopAtlasMatchesTheScalarAtlasInTheSameVariables) {
  const ManifoldEquations loop(Parse(std::string(kFourBarVars) + kFourBarLoop));
  const ManifoldEquations scalar(Parse(std::string(kFourBarVars) + kFourBarScalar));
  const Eigen::VectorXd start = FourBarPoint(0.2);
  AtlasOptions o;
  o.chart.radius = 0.1;
  o.chart.k = ManifoldDimensionAt(loop, start, o.chart.epsilon);
  ASSERT_EQ(o.chart.k, 1);
  ASSERT_EQ(ManifoldDimensionAt(scalar, start, o.chart.epsilon), 1);
  const AtlasBuild a = BuildAtlas(loop, start, o);
  const AtlasBuild b = BuildAtlas(scalar, start, o);
  EXPECT_EQ(a.atlas.CountOpen(), 0);
  EXPECT_EQ(b.atlas.CountOpen(), 0);
  EXPECT_GE(a.atlas.size(), 10);
  EXPECT_NEAR(a.atlas.size(), b.atlas.size(), 2);
  // The same curve: every centre of one lies on the other's equations and in one of its charts.
  Eigen::VectorXd f(2);
  for (const auto& [from, to, eq_to] : {std::tuple{&a, &b, &scalar}, std::tuple{&b, &a, &loop}}) {
    for (const Chart& chart : from->atlas.charts()) {
      eq_to->Residuals(chart.frame.centre, f);
      EXPECT_LE(f.norm(), 10 * o.chart.epsilon);
      EXPECT_GE(to->atlas.FindChart(chart.frame.centre), 0);
    }
  }
}

TEST(MatrixRowsTest, FactorsWithoutAPointValueAreLocatedInputErrors) {
  EXPECT_THROW(ManifoldEquations(Parse(R"([SYSTEM VARS]
 a : [-1, 1]
[SYSTEM EQS]
 dRx(a)*Tx(1) = Id;
)")),
               InputError);
}

}  // namespace
}  // namespace cuik::atlas
