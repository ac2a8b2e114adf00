// add-jacobian on small systems with known critical sets, symbolic derivatives against finite
// differences, and the written text parsing back to the same equations.
#include "singular/add_jacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "expr/cuik_parser.h"
#include "singular/regular_rows.h"
#include "singular_support.h"

namespace cuik::singular {
namespace {

System Parse(const std::string& text) { return ParseCuik(text, "test.cuik", Params{}); }

SolvedText SolveJacobian(const std::string& text, const std::vector<std::string>& keep,
                         double sigma) {
  const System s = Parse(text);
  const JacobianExtension ext = AddJacobian(s, VariableIndices(s, keep), DifferentiableRows(s));
  return SolveText(CuikText(ext.system), {"SIGMA=" + std::to_string(sigma)});
}

TEST(AddJacobianTest, CircleProjectedOnXGivesPlusMinusR) {
  const SolvedText r = SolveJacobian(
      "[SYSTEM VARS]\n x : [-3,3]\n y : [-3,3]\n[SYSTEM EQS]\n x^2 + y^2 = 4;\n", {"x"}, 1e-3);
  ASSERT_FALSE(r.boxes.empty());
  bool plus = false, minus = false;
  for (const Box& b : r.boxes) {
    const double x = b[r.Var("x")].Mid();
    EXPECT_NEAR(std::abs(x), 2.0, 1e-2);
    EXPECT_NEAR(b[r.Var("y")].Mid(), 0.0, 1e-2);
    (x > 0 ? plus : minus) = true;
  }
  EXPECT_TRUE(plus && minus);
}

TEST(AddJacobianTest, SphereProjectedOnXYGivesTheEquator) {
  const SolvedText r = SolveJacobian(
      "[SYSTEM VARS]\n x : [-2,2]\n y : [-2,2]\n z : [-2,2]\n[SYSTEM EQS]\n"
      " x^2 + y^2 + z^2 = 1;\n", {"x", "y"}, 0.05);
  ASSERT_GT(r.boxes.size(), 20u);
  double angles_seen = 0;
  std::vector<bool> sector(8, false);
  for (const Box& b : r.boxes) {
    const double x = b[r.Var("x")].Mid(), y = b[r.Var("y")].Mid();
    EXPECT_NEAR(std::hypot(x, y), 1.0, 0.05);
    EXPECT_NEAR(b[r.Var("z")].Mid(), 0.0, 0.05);
    sector[static_cast<int>((std::atan2(y, x) + M_PI) / (2 * M_PI) * 8) % 8] = true;
  }
  for (bool s : sector) angles_seen += s;
  EXPECT_EQ(angles_seen, 8);  // the whole equator, not a piece of it
}

TEST(AddJacobianTest, ParabolaProjectedOnYGivesItsVertex) {
  // y = x^2 - 1 projected on y: critical where dy/dx = 0, the vertex (0, -1) only.
  const SolvedText r = SolveJacobian(
      "[SYSTEM VARS]\n x : [-2,2]\n y : [-2,4]\n[SYSTEM EQS]\n y - x^2 = -1;\n", {"y"}, 1e-3);
  ASSERT_FALSE(r.boxes.empty());
  for (const Box& b : r.boxes) {
    EXPECT_NEAR(b[r.Var("x")].Mid(), 0.0, 1e-2);
    EXPECT_NEAR(b[r.Var("y")].Mid(), -1.0, 1e-2);
  }
}

TEST(AddJacobianTest, TrigonometricCurveFoldsWhereTheDerivativeVanishes) {
  // x = cos(t) with t in [-pi, pi] projected on x folds at t = 0 and t = +-pi (x = +-1).
  const SolvedText r = SolveJacobian(
      "[SYSTEM VARS]\n t : [-pi,pi]\n x : [-2,2]\n[SYSTEM EQS]\n x - cos(t) = 0;\n", {"x"}, 1e-3);
  ASSERT_FALSE(r.boxes.empty());
  for (const Box& b : r.boxes) EXPECT_NEAR(std::abs(b[r.Var("x")].Mid()), 1.0, 1e-2);
}

TEST(AddJacobianTest, SymbolicDerivativesMatchFiniteDifferences) {
  const System s = Parse(
      "[SYSTEM VARS]\n a : [-1,1]\n b : [-1,1]\n c : [-1,1]\n[SYSTEM EQS]\n"
      " 2*a^3*b*sin(c)^2 - 3*cos(a)*b^2 + a*sin(a)*cos(c)^3 + 5*c = 0.5;\n");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> p = {u(rng), u(rng), u(rng)};
    for (int v = 0; v < 3; ++v) {
      Equation d;
      d.terms = DifferentiateEquation(s.equations[0], v);
      const double h = 1e-6;
      std::vector<double> lo = p, hi = p;
      lo[v] -= h, hi[v] += h;
      const double fd = (EvaluateLhs(s.equations[0], hi) - EvaluateLhs(s.equations[0], lo)) / (2 * h);
      EXPECT_NEAR(EvaluateLhs(d, p), fd, 1e-6) << "variable " << v;
    }
  }
}

TEST(AddJacobianTest, WrittenSystemParsesBackToTheSameEquations) {
  const System s = Parse(
      "[SYSTEM VARS]\n x : [-3,3]\n y : [-3,3]\n t : [-pi,pi]\n[SYSTEM EQS]\n"
      " x^2 + y^2 = 4;\n x - 2*cos(t) = 0;\n");
  const JacobianExtension ext = AddJacobian(s, {0}, DifferentiableRows(s));
  const System back = Parse(CuikText(ext.system));
  ASSERT_EQ(back.variables.size(), ext.system.variables.size());
  ASSERT_EQ(back.equations.size(), ext.system.equations.size());
  std::mt19937 rng(5);
  std::vector<double> p(back.variables.size());
  std::vector<double> q(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    p[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
    q[back.FindVariable(ext.system.variables[i].name)] = p[i];
  }
  for (size_t e = 0; e < back.equations.size(); ++e)
    EXPECT_NEAR(Residual(back.equations[e], q), Residual(ext.system.equations[e], p), 1e-12);
  EXPECT_EQ(back.variables[back.FindVariable("lambda_0")].range.lo, 0.0);  // one fixed sign
}

TEST(AddJacobianTest, RejectsWhatItCannotDifferentiate) {
  const System s = Parse("[SYSTEM VARS]\n x : [-1,1]\n y : [-1,1]\n[SYSTEM EQS]\n x - tan(y) = 0;\n"
                         " x + y <= 1;\n");
  EXPECT_THROW(AddJacobian(s, {0}, {0}), std::invalid_argument);
  EXPECT_THROW(AddJacobian(s, {0}, {1}), std::invalid_argument);  // an inequality
  EXPECT_THROW(AddJacobian(s, {0}, {}), std::invalid_argument);
  EXPECT_THROW(VariableIndices(s, {"x", "nope"}), std::invalid_argument);
}

TEST(RegularRowsTest, DropsARedundantEquation) {
  // The third equation is the sum of the first two: it gets no multiplier.
  const System s = Parse(
      "[SYSTEM VARS]\n x : [-2,2]\n y : [-2,2]\n z : [-2,2]\n[SYSTEM EQS]\n"
      " x^2 + y^2 = 1;\n z - x = 0;\n x^2 + y^2 + z - x = 1;\n");
  const auto samples = SampleSolutions(s, 4, 7);
  ASSERT_FALSE(samples.empty());
  for (const auto& p : samples) EXPECT_LT(MaxResidual(s, p), 1e-9);
  EXPECT_EQ(IndependentRows(s, DifferentiableRows(s), samples), (std::vector<int>{0, 1}));
  // z is a function of x on the solution set: only x is an independent coordinate.
  EXPECT_EQ(IndependentCoordinates(s, {0, 1}, {0, 2}, samples), (std::vector<int>{0}));
}

}  // namespace
}  // namespace cuik::singular
