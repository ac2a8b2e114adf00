// Targeted checks of the simplification rules: which substitutions happen, which are refused, and
// what the rewritten equations and the map look like.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "builder.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

using testing::AddEq;
using testing::AddVar;
using testing::FunctionTerm;
using testing::Mono;

Params Level(int simplification, int dummify = 0) {
  Params p;
  p.simplification_level = simplification;
  p.dummify = dummify;
  return p;
}

int Find(const PreparedSystem& p, const std::string& name) { return p.system.FindVariable(name); }

TEST(Simplify, SquareEqualToZeroFixesTheVariable) {
  System s;
  const int x = AddVar(s, "x", {-1, 1}), y = AddVar(s, "y", {-5, 5});
  const int z = AddVar(s, "z", {-5, 5});
  AddEq(s, {Mono(3, {{x, 2}})}, 0);
  AddEq(s, {Mono(1, {{x, 1}, {y, 1}}), Mono(1, {{y, 1}}), Mono(1, {{z, 2}})}, 2);
  AddEq(s, {Mono(1, {{z, 2}})}, 1);  // two roots: never substituted
  const PreparedSystem p = Prepare(s, Level(1));
  ASSERT_FALSE(p.inconsistent);
  EXPECT_TRUE(p.map.images()[x].terms.empty());
  EXPECT_EQ(p.map.images()[x].constant, 0.0);
  // x*y + y + z^2 = 2 became y + z^2 = 2: not a level-1 source (z^2 = 1 is not either).
  ASSERT_EQ(p.system.variables.size(), 2u);
  EXPECT_EQ(p.system.variables[0].name, "y");
  ASSERT_EQ(p.system.equations.size(), 2u);
  EXPECT_EQ(p.system.equations[0].terms.size(), 2u);
  EXPECT_EQ(p.system.equations[0].rhs, 2.0);
  EXPECT_EQ(p.DescribeMapping(s), "% x = 0 (constant)\n");
  EXPECT_FALSE(Prepare(s, Level(0)).map.images()[x].terms.empty());
}

TEST(Simplify, PrefersEliminatingNonSystemVariablesAndExpandsPowers) {
  System s;
  const int x = AddVar(s, "x", {-2, 2});
  const int c = AddVar(s, "c", {0, 4}, VariableKind::kSecondary);
  const int w = AddVar(s, "w", {-3, 3});
  AddEq(s, {Mono(1, {{x, 1}}), Mono(1, {{c, 1}})}, 1);  // x + c = 1: c is the one to go
  AddEq(s, {Mono(1, {{c, 3}}), Mono(1, {{w, 1}})}, 0);  // c^3 + w = 0
  const PreparedSystem p = Prepare(s, Level(2));
  ASSERT_FALSE(p.inconsistent);
  ASSERT_EQ(p.system.variables.size(), 2u);
  EXPECT_EQ(p.system.variables[0].name, "x");
  EXPECT_EQ(p.system.variables[1].name, "w");
  // c = 1 - x: x's range is cropped to 1 - [0,4] = [-3,1] within [-2,2].
  EXPECT_LE(p.system.variables[0].range.lo, -2.0);
  EXPECT_GE(p.system.variables[0].range.hi, 1.0);
  EXPECT_LT(p.system.variables[0].range.hi, 1.0 + 1e-15);
  // (1 - x)^3 + w = 0  ->  -x^3 + 3x^2 - 3x + w = -1.
  const Equation& eq = p.system.equations.at(0);
  EXPECT_EQ(eq.rhs, -1.0);
  std::vector<double> coefficient(4, 0.0);
  for (const Monomial& m : eq.terms)
    if (m.factors[0].var == 0) coefficient[m.factors[0].exponent] = m.coefficient;
  EXPECT_EQ(coefficient[1], -3.0);
  EXPECT_EQ(coefficient[2], 3.0);
  EXPECT_EQ(coefficient[3], -1.0);
  EXPECT_EQ(p.DescribeMapping(s), "% c = 1 - x\n");
}

TEST(Simplify, LevelTwoNeedsAnExactScalingLevelThreeDoesNot) {
  System s;
  const int x = AddVar(s, "x", {-2, 2}), y = AddVar(s, "y", {-2, 2});
  AddEq(s, {Mono(3, {{x, 1}}), Mono(7, {{y, 1}})}, 1);  // x = 1/3 - 7/3 y: inexact
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}})}, 1);
  EXPECT_EQ(Prepare(s, Level(2)).system.variables.size(), 2u);
  const PreparedSystem p = Prepare(s, Level(3));
  ASSERT_EQ(p.system.variables.size(), 1u);
  EXPECT_EQ(p.system.variables[0].name, "y");  // ties go to the first variable: x is eliminated
  // 3x + 7y = 1 and x^2 + y^2 = 1 give 58 y^2 - 14 y - 8 = 0: both roots must survive.
  const double disc = 14.0 * 14.0 + 4 * 58 * 8;
  for (double sign : {-1.0, 1.0}) {
    const double yy = (14 + sign * std::sqrt(disc)) / 116;
    const double xx = (1 - 7 * yy) / 3;
    EXPECT_TRUE(p.system.variables[0].range.Contains(yy));
    const Box back = p.map.ToOriginal(Box{Interval(yy)});
    EXPECT_FALSE(Intersect(back[x], Interval(xx - 1e-14, xx + 1e-14)).IsEmpty());
    EXPECT_NEAR(EvaluateLhs(p.system.equations.at(0), std::vector<double>{yy}),
                p.system.equations[0].rhs, 1e-12);
  }
}

TEST(Simplify, InconsistenciesNameTheirCause) {
  System s;
  const int x = AddVar(s, "x", {-1, 1}), y = AddVar(s, "y", {-1, 1});
  AddEq(s, {Mono(2, {{x, 1}})}, 6, Comparison::kEqual, EquationRole::kSystem, 12);  // x = 3
  const PreparedSystem a = Prepare(s, Level(1));
  EXPECT_TRUE(a.inconsistent);
  EXPECT_NE(a.inconsistency.find("test.cuik:12:1"), std::string::npos) << a.inconsistency;

  System t;
  AddVar(t, "x", {-1, 1});
  AddVar(t, "y", {-1, 1});
  AddEq(t, {Mono(1, {{x, 1}}), Mono(1, {{y, 1}})}, 10, Comparison::kEqual, EquationRole::kSystem,
        4);
  EXPECT_TRUE(Prepare(t, Level(2)).inconsistent);
  EXPECT_FALSE(Prepare(t, Level(1)).inconsistent);

  System u;  // x = 1/2 then x^2 + y >= 3 needs y >= 2.75: fine as an inequality; 0 <= -1 is not
  AddVar(u, "x", {-1, 1});
  AddVar(u, "y", {-1, 1});
  AddEq(u, {Mono(2, {{x, 1}})}, 1);
  AddEq(u, {Mono(4, {{x, 2}})}, 0, Comparison::kLessEqual);  // becomes 0 <= -1
  AddEq(u, {Mono(4, {{x, 2}}), Mono(1, {{y, 1}})}, 3, Comparison::kGreaterEqual);
  const PreparedSystem c = Prepare(u, Level(1));
  EXPECT_TRUE(c.inconsistent);
  EXPECT_NE(c.inconsistency.find("0 <= -1"), std::string::npos) << c.inconsistency;

  System v;  // a constant equation that holds within tolerance is dropped
  AddVar(v, "x", {-1, 1});
  AddEq(v, {Mono(2, {{x, 1}})}, 1);
  AddEq(v, {Mono(4, {{x, 2}})}, 1 + 1e-9);
  AddEq(v, {Mono(4, {{x, 2}})}, 3, Comparison::kLessEqual);
  const PreparedSystem d = Prepare(v, Level(1));
  EXPECT_FALSE(d.inconsistent) << d.inconsistency;
  EXPECT_TRUE(d.system.equations.empty());
}

TEST(Simplify, FunctionsOnlyAcceptConstantsAndSymmetricRenames) {
  System s;
  const int x = AddVar(s, "x", {-3, 3}), y = AddVar(s, "y", {-2, 2});
  const int z = AddVar(s, "z", {-3, 3}), u = AddVar(s, "u", {-3, 3});
  const int v = AddVar(s, "v", {-3, 3}), a = AddVar(s, "a", {-3, 3}), b = AddVar(s, "b", {-3, 3});
  AddEq(s,
        {FunctionTerm(1, FactorKind::kSin, x),
         Monomial{2, {{x, FactorKind::kCos, 1}, {y, FactorKind::kPower, 1}}}},
        0.5);
  AddEq(s, {Mono(1, {{x, 1}}), Mono(1, {{z, 1}})}, 0);  // x = -z: sin, cos follow
  AddEq(s, {FunctionTerm(1, FactorKind::kExp, u), Mono(1, {{v, 1}})}, 2);
  AddEq(s, {Mono(1, {{u, 1}}), Mono(1, {{v, 1}})}, 1);  // offset: u stays, v = 1 - u ok
  AddEq(s, {FunctionTerm(1, FactorKind::kTan, a), FunctionTerm(1, FactorKind::kTan, b)}, 0.25);
  AddEq(s, {Mono(3, {{a, 1}}), Mono(7, {{b, 1}})}, 0);  // level 3 only: capped at 2
  const PreparedSystem p = Prepare(s, Level(3));
  ASSERT_FALSE(p.inconsistent) << p.inconsistency;
  EXPECT_EQ(Find(p, "x"), -1);
  EXPECT_GE(Find(p, "z"), 0);
  EXPECT_GE(Find(p, "u"), 0);
  EXPECT_EQ(Find(p, "v"), -1);
  EXPECT_GE(Find(p, "a"), 0);
  EXPECT_GE(Find(p, "b"), 0);
  // sin(x) + 2 cos(x) y = 0.5 became -sin(z) + 2 cos(z) y = 0.5.
  const int zi = Find(p, "z");
  const Equation& e0 = p.system.equations.at(0);
  ASSERT_EQ(e0.terms.size(), 2u);
  for (const Monomial& m : e0.terms) {
    const bool is_sin = m.factors.size() == 1;
    const Factor& fn = m.factors.back();  // factors sort by variable: y before z
    EXPECT_EQ(fn.var, zi);
    EXPECT_EQ(fn.kind, is_sin ? FactorKind::kSin : FactorKind::kCos);
    EXPECT_EQ(m.coefficient, is_sin ? -1.0 : 2.0);
  }
  // A point check on the planted values z = 0.3 (x = -0.3): both sides agree.
  const double zz = 0.3, yy = (0.5 - std::sin(-zz)) / (2 * std::cos(-zz));
  std::vector<double> pt(p.system.variables.size(), 0.0);
  pt[zi] = zz;
  pt[Find(p, "y")] = yy;
  EXPECT_NEAR(EvaluateLhs(e0, pt), 0.5, 1e-15);
}

TEST(Simplify, CircularAndMatrixVariablesAreProtected) {
  System s;
  const int t = AddVar(s, "t", {-std::numbers::pi, std::numbers::pi});
  s.variables[t].circular = true;
  const int w = AddVar(s, "w", {-3, 3}), q = AddVar(s, "q", {-3, 3}), r = AddVar(s, "r", {-3, 3});
  AddEq(s, {Mono(1, {{t, 1}}), Mono(1, {{w, 1}})}, 1);  // t circular, w inside sin: no move
  AddEq(s, {FunctionTerm(1, FactorKind::kSin, w), Mono(1, {{r, 1}})}, 0);
  AddEq(s, {Mono(1, {{q, 1}})}, 0.5);  // q is a matrix-equation argument
  MatrixEquation loop;
  loop.products = {{MatrixFactor{"rz", {}, {q}, false, 1.0, -1}}};
  s.matrix_equations.push_back(loop);
  const PreparedSystem p = Prepare(s, Level(2));
  ASSERT_FALSE(p.inconsistent);
  EXPECT_GE(Find(p, "t"), 0);
  EXPECT_GE(Find(p, "w"), 0);
  EXPECT_GE(Find(p, "q"), 0);
  EXPECT_GE(Find(p, "r"), 0);  // sin(w) + r = 0 is not polynomial: never a source
  EXPECT_EQ(p.system.equations.size(), 3u);
  // Once t is fixed by a constant (allowed for circular variables), w follows.
  AddEq(s, {Mono(4, {{t, 1}})}, 2);
  const PreparedSystem fixed = Prepare(s, Level(2));
  ASSERT_FALSE(fixed.inconsistent) << fixed.inconsistency;
  EXPECT_EQ(Find(fixed, "t"), -1);
  EXPECT_EQ(Find(fixed, "w"), -1);
  EXPECT_EQ(fixed.map.images()[w].constant, 0.5);
}

}  // namespace
}  // namespace cuik
