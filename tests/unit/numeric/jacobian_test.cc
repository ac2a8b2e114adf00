#include "numeric/jacobian.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace cuik {
namespace {

// x0^2 x1 + 3 sin(x2) x0 = 1; x1 * cos(x1)^2 - x2^3 = 0 (x1 in two factors); x0 <= 4 (inequality).
System Sample() {
  System s;
  for (int i = 0; i < 3; ++i) {
    Variable v;
    v.name = "x" + std::to_string(i);
    v.range = {-2, 2};
    s.variables.push_back(v);
  }
  Equation a;
  a.terms = {{1, {{0, FactorKind::kPower, 2}, {1, FactorKind::kPower, 1}}},
             {3, {{2, FactorKind::kSin, 1}, {0, FactorKind::kPower, 1}}}};
  a.rhs = 1;
  Equation b;
  b.terms = {{1, {{1, FactorKind::kPower, 1}, {1, FactorKind::kCos, 2}}},
             {-1, {{2, FactorKind::kPower, 3}}}};
  Equation c;
  c.terms = {{1, {{0, FactorKind::kPower, 1}}}};
  c.cmp = Comparison::kLessEqual;
  c.rhs = 4;
  for (Equation* eq : {&a, &b, &c}) {
    eq->Normalize();
    s.equations.push_back(*eq);
  }
  return s;
}

// Central finite difference of row r's residual.
double FiniteDifference(const System& s, int eq, int var, std::vector<double> x) {
  const double h = 1e-6;
  x[var] += h;
  const double up = EvaluateLhs(s.equations[eq], x);
  x[var] -= 2 * h;
  const double down = EvaluateLhs(s.equations[eq], x);
  return (up - down) / (2 * h);
}

TEST(JacobianTest, SelectsEqualitiesOfNewtonRolesOnly) {
  System s = Sample();
  s.equations[1].role = EquationRole::kVelocity;
  EXPECT_EQ(NewtonEquations(s), std::vector<int>({0}));
  s.equations[1].role = EquationRole::kDummy;
  EXPECT_EQ(NewtonEquations(s), std::vector<int>({0, 1}));
}

TEST(JacobianTest, SparsityFollowsTheVariablesOfEachEquation) {
  const System s = Sample();
  Jacobian j(s, NewtonEquations(s));
  EXPECT_EQ(j.rows(), 2);
  EXPECT_EQ(j.cols(), 3);
  EXPECT_EQ(j.nonzeros(), 5);
  EXPECT_TRUE(j.IsStructurallyNonZero(0, 0) && j.IsStructurallyNonZero(0, 1) &&
              j.IsStructurallyNonZero(0, 2));
  EXPECT_FALSE(j.IsStructurallyNonZero(1, 0));
  Eigen::MatrixXd m;
  j.EvaluateAt({0.3, -0.7, 1.1}, m);
  EXPECT_EQ(m(1, 0), 0.0);
}

TEST(JacobianTest, PointJacobianMatchesFiniteDifferences) {
  const System s = Sample();
  Jacobian j(s, NewtonEquations(s));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  Eigen::MatrixXd m;
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> x = {u(rng), u(rng), u(rng)};
    j.EvaluateAt(x, m);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(m(r, c), FiniteDifference(s, r, c, x), 1e-6 * (1 + std::fabs(m(r, c))))
            << r << "," << c;
  }
}

TEST(JacobianTest, IntervalJacobianEnclosesPointJacobiansInTheBox) {
  const System s = Sample();
  Jacobian j(s, NewtonEquations(s));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Interval> enclosure;
  Eigen::MatrixXd m;
  for (int trial = 0; trial < 100; ++trial) {
    Box box;
    for (int i = 0; i < 3; ++i) {
      const double lo = -2 + 3 * u(rng);
      box.push_back({lo, lo + u(rng)});
    }
    j.EvaluateOver(box, enclosure);
    for (int k = 0; k < 20; ++k) {
      std::vector<double> x;
      for (const Interval& side : box) x.push_back(side.lo + u(rng) * (side.hi - side.lo));
      j.EvaluateAt(x, m);
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c) {
          const Interval& e = enclosure[r * 3 + c];
          EXPECT_TRUE(e.lo <= m(r, c) + 1e-12 && m(r, c) - 1e-12 <= e.hi)
              << r << "," << c << ": " << m(r, c) << " not in " << e;
        }
    }
  }
}

TEST(JacobianTest, ResidualEnclosureAtAPointContainsTheFloatingPointResidual) {
  const System s = Sample();
  Jacobian j(s, NewtonEquations(s));
  const std::vector<double> x = {0.25, -1.5, 0.75};
  std::vector<Interval> f;
  j.ResidualsOver(Box(x.begin(), x.end()), f);
  Eigen::VectorXd g;
  j.ResidualsAt(x, g);
  ASSERT_EQ(f.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(f[r].Contains(g(r)));
    EXPECT_LT(f[r].Width(), 1e-12);
  }
}

}  // namespace
}  // namespace cuik
