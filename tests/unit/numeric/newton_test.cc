#include "numeric/newton.h"

#include <gtest/gtest.h>

#include "../support/system_builder.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace cuik {
namespace {

Factor Pw(int var, int exponent = 1) { return {var, FactorKind::kPower, exponent}; }
Monomial Term(double c, std::vector<Factor> factors) { return {c, std::move(factors)}; }

void AddVar(System& s, double lo, double hi, bool circular = false) {
  Variable v;
  v.name = "x" + std::to_string(s.variables.size());
  v.range = {lo, hi};
  v.circular = circular;
  s.variables.push_back(v);
}

using test::AddEq;

// x^2 + y^2 = 1, x - y = 0 on [-2, 2]^2: roots ±(r, r), r = 1/sqrt 2.
System CircleLine(double lo = -2, double hi = 2) {
  System s;
  AddVar(s, lo, hi);
  AddVar(s, lo, hi);
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(1, {Pw(1, 2)})}, Comparison::kEqual, 1.0);
  AddEq(s, {Term(1, {Pw(0)}), Term(-1, {Pw(1)})}, Comparison::kEqual, 0.0);
  return s;
}

const double kR = std::sqrt(0.5);

TEST(NewtonTest, ConvergesQuadraticallyOnCircleLine) {
  const System s = CircleLine();
  const Box box = {Interval(0.5, 1.0), Interval(0.5, 1.0)};
  const NewtonResult r = RefineWithNewton(s, {0.9, 0.6}, box, 1e-12, 50);
  EXPECT_EQ(r.status, NewtonStatus::kConvergedInBox);
  EXPECT_LT(r.residual, 1e-12);
  EXPECT_LE(r.iterations, 8);
  EXPECT_NEAR(r.point[0], kR, 1e-12);
  EXPECT_NEAR(r.point[1], kR, 1e-12);
  // The error after k + 1 steps is bounded by C * (error after k)^2 while above rounding level.
  std::vector<double> errors;
  for (int k = 1; k <= 4; ++k) {
    const NewtonResult step = RefineWithNewton(s, {0.9, 0.6}, box, 0.0, k);
    EXPECT_EQ(step.iterations, k);
    errors.push_back(std::hypot(step.point[0] - kR, step.point[1] - kR));
  }
  int checked = 0;
  for (size_t k = 0; k + 1 < errors.size(); ++k) {
    if (errors[k] < 1e-7) break;
    EXPECT_LT(errors[k + 1], 2.0 * errors[k] * errors[k]) << k;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(NewtonTest, StartAtTheRootTakesNoStep) {
  const System s = CircleLine();
  const Box box = {Interval(-1, 1), Interval(-1, 1)};
  const NewtonResult r = RefineWithNewton(s, {0.5, 0.5}, box, 1e-9, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.status, NewtonStatus::kDiverged);  // residual 0.5, no step allowed
  const System linear = [] {
    System t;
    AddVar(t, -2, 2);
    AddEq(t, {Term(2, {Pw(0)})}, Comparison::kEqual, 1.0);
    return t;
  }();
  const NewtonResult exact = RefineWithNewton(linear, {0.5}, {Interval(0, 1)}, 1e-9, 10);
  EXPECT_EQ(exact.iterations, 0);
  EXPECT_EQ(exact.status, NewtonStatus::kConvergedInBox);
}

TEST(NewtonTest, ClassifiesWhereItConverged) {
  const System s = CircleLine();
  // The root (r, r) is outside this box but inside the ranges.
  const Box far = {Interval(1.5, 2), Interval(1.5, 2)};
  const NewtonResult in_domain = RefineWithNewton(s, {1.0, 0.8}, far, 1e-10, 50);
  EXPECT_EQ(in_domain.status, NewtonStatus::kConvergedInDomain);
  EXPECT_LT(in_domain.residual, 1e-10);

  // With ranges [0, 0.5] the root r = 0.707 is outside the domain.
  const System narrow = CircleLine(0.0, 0.5);
  const Box box = {Interval(0, 0.5), Interval(0, 0.5)};
  const NewtonResult outside = RefineWithNewton(narrow, {0.4, 0.45}, box, 1e-10, 50);
  EXPECT_EQ(outside.status, NewtonStatus::kConvergedOutside);
  EXPECT_LT(outside.residual, 1e-10);
}

TEST(NewtonTest, ViolatedInequalityMeansOutside) {
  System s = CircleLine();
  AddEq(s, {Term(1, {Pw(0)})}, Comparison::kLessEqual, 0.5);  // x <= 1/2 excludes (r, r)
  const Box box = {Interval(0, 1), Interval(0, 1)};
  const NewtonResult r = RefineWithNewton(s, {0.8, 0.7}, box, 1e-10, 50);
  EXPECT_LT(r.residual, 1e-10);  // the inequality is not part of the iteration
  EXPECT_EQ(r.status, NewtonStatus::kConvergedOutside);

  System t = CircleLine();
  AddEq(t, {Term(1, {Pw(0)})}, Comparison::kGreaterEqual, 0.5);  // satisfied at (r, r)
  EXPECT_EQ(RefineWithNewton(t, {0.8, 0.7}, box, 1e-10, 50).status, NewtonStatus::kConvergedInBox);
}

TEST(NewtonTest, NoRealRootDiverges) {
  System s;
  AddVar(s, -3, 3);
  AddEq(s, {Term(1, {Pw(0, 2)})}, Comparison::kEqual, -1.0);  // x^2 = -1
  const NewtonResult r = RefineWithNewton(s, {0.7}, {Interval(-3, 3)}, 1e-10, 40);
  EXPECT_EQ(r.status, NewtonStatus::kDiverged);
  EXPECT_EQ(r.iterations, 40);
  EXPECT_GE(r.residual, 1.0 - 1e-12);  // x^2 + 1 >= 1 everywhere
}

TEST(NewtonTest, UnderdeterminedSystemReachesTheManifold) {
  // One circle, two variables: the pseudo-inverse gives the minimum-norm step.
  System s;
  AddVar(s, -2, 2);
  AddVar(s, -2, 2);
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(1, {Pw(1, 2)})}, Comparison::kEqual, 1.0);
  const NewtonResult r =
      RefineWithNewton(s, {1.2, 0.9}, {Interval(-2, 2), Interval(-2, 2)}, 1e-12, 30);
  EXPECT_EQ(r.status, NewtonStatus::kConvergedInBox);
  EXPECT_NEAR(std::hypot(r.point[0], r.point[1]), 1.0, 1e-12);
  EXPECT_NEAR(r.point[1] / r.point[0], 0.9 / 1.2, 1e-9);  // radial steps keep the direction
}

TEST(NewtonTest, OnlyEqualitiesOfNewtonRolesAreIterated) {
  // The velocity and non-dynamic equations would be inconsistent with the system ones.
  System s = CircleLine();
  AddEq(s, {Term(1, {Pw(0)})}, Comparison::kEqual, 5.0, EquationRole::kVelocity);
  AddEq(s, {Term(1, {Pw(1)})}, Comparison::kEqual, 5.0, EquationRole::kNonDynamic);
  const NewtonResult r =
      RefineWithNewton(s, {0.9, 0.6}, {Interval(0, 1), Interval(0, 1)}, 1e-12, 50);
  EXPECT_EQ(r.status, NewtonStatus::kConvergedInBox);
  EXPECT_NEAR(r.point[0], kR, 1e-12);
}

TEST(NewtonTest, CircularVariablesAreWrappedIntoTheirRange) {
  // sin(t) = 0 started near 2*pi converges to 2*pi, reported as 0 in [-pi, pi].
  const double pi = std::numbers::pi;
  System s;
  AddVar(s, -pi, pi, /*circular=*/true);
  AddEq(s, {Term(1, {{0, FactorKind::kSin, 1}})}, Comparison::kEqual, 0.0);
  const NewtonResult r = RefineWithNewton(s, {2 * pi - 0.2}, {Interval(-0.5, 0.5)}, 1e-12, 30);
  EXPECT_EQ(r.status, NewtonStatus::kConvergedInBox);
  EXPECT_NEAR(r.point[0], 0.0, 1e-12);

  System t = s;
  t.variables[0].circular = false;  // the same start is then outside the domain
  EXPECT_EQ(RefineWithNewton(t, {2 * pi - 0.2}, {Interval(-0.5, 0.5)}, 1e-12, 30).status,
            NewtonStatus::kConvergedOutside);
}

}  // namespace
}  // namespace cuik
