// The paper's welding example (welding0D.cuik): three unit vectors, the third fixed by the tool
// orientation theta = pi/2, end effector at (0.25, 2.05) with l1 = l2 = 1, l3 = 1.3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "builder.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

using testing::AddEq;
using testing::AddVar;
using testing::Mono;

System Welding() {
  const double l1 = 1, l2 = 1, l3 = 1.3, x = 0.25, y = 2.05, theta = std::numbers::pi / 2;
  System s;
  const int u1x = AddVar(s, "u1_x", {-1, 1}), u1y = AddVar(s, "u1_y", {-1, 1});
  const int u2x = AddVar(s, "u2_x", {-1, 1}), u2y = AddVar(s, "u2_y", {-1, 1});
  const int u3x = AddVar(s, "u3_x", {-1, 1}), u3y = AddVar(s, "u3_y", {-1, 1});
  AddEq(s, {Mono(1, {{u1x, 2}}), Mono(1, {{u1y, 2}})}, 1);
  AddEq(s, {Mono(1, {{u2x, 2}}), Mono(1, {{u2y, 2}})}, 1);
  AddEq(s, {Mono(1, {{u3x, 1}})}, std::cos(theta));
  AddEq(s, {Mono(1, {{u3y, 1}})}, std::sin(theta));
  AddEq(s, {Mono(l1, {{u1x, 1}}), Mono(l2, {{u2x, 1}}), Mono(l3, {{u3x, 1}})}, x);
  AddEq(s, {Mono(l1, {{u1y, 1}}), Mono(l2, {{u2y, 1}}), Mono(l3, {{u3y, 1}})}, y);
  return s;
}

double Coefficient(const Equation& eq, int var, int exponent) {
  for (const Monomial& m : eq.terms)
    if (m.factors.size() == 1 && m.factors[0].var == var && m.factors[0].exponent == exponent)
      return m.coefficient;
  return 0.0;
}

TEST(Welding, LevelTwoReducesToALineAndACircleInU2) {
  const System original = Welding();
  Params params;  // SIMPLIFICATION_LEVEL 2, DUMMIFY 1
  const PreparedSystem p = Prepare(original, params);
  ASSERT_FALSE(p.inconsistent) << p.inconsistency;
  ASSERT_EQ(p.system.variables.size(), 2u);
  EXPECT_EQ(p.system.variables[0].name, "u2_x");
  EXPECT_EQ(p.system.variables[1].name, "u2_y");
  ASSERT_EQ(p.system.equations.size(), 2u);

  int line = -1, circle = -1;
  for (int e = 0; e < 2; ++e) {
    if (p.classes[e] == EquationClass::kLinear) line = e;
    if (p.classes[e] == EquationClass::kCircle) circle = e;
  }
  ASSERT_GE(line, 0);
  ASSERT_GE(circle, 0);
  // The paper: 0.5*u2_x + 1.5*u2_y = 0.625 (up to the rounding of cos(pi/2) and 2.05 - 1.3).
  const Equation& l = p.system.equations[line];
  const double k = 0.625 / l.rhs;
  EXPECT_NEAR(k * Coefficient(l, 0, 1), 0.5, 1e-12);
  EXPECT_NEAR(k * Coefficient(l, 1, 1), 1.5, 1e-12);
  const Equation& c = p.system.equations[circle];
  EXPECT_EQ(Coefficient(c, 0, 2), 1.0);
  EXPECT_EQ(Coefficient(c, 1, 2), 1.0);
  EXPECT_EQ(c.rhs, 1.0);

  // The search box shrinks to about [-0.75, 1] x [-0.25, 1] (widened a little for the rounding
  // of 1.3*cos(pi/2)), never losing those points.
  const Interval rx = p.system.variables[0].range, ry = p.system.variables[1].range;
  EXPECT_NEAR(rx.lo, -0.75, 1e-10);
  EXPECT_LE(rx.lo, -0.75 + 1e-15);
  EXPECT_EQ(rx.hi, 1.0);
  EXPECT_NEAR(ry.lo, -0.25, 1e-10);
  EXPECT_EQ(ry.hi, 1.0);
}

TEST(Welding, MapRecoversTheEliminatedVectors) {
  const System original = Welding();
  const PreparedSystem p = Prepare(original, Params{});
  ASSERT_FALSE(p.inconsistent);
  // A real solution: u2 on the line and the circle; then u1 = (0.25, 0.75) - u2, u3 = (0, 1).
  // 0.5 a + 1.5 b = 0.625, a^2 + b^2 = 1  =>  10 b^2 - 7.5 b + 0.5625 = 0 (b = (7.5 +- d) / 20).
  const double b = (7.5 + std::sqrt(7.5 * 7.5 - 4 * 10 * 0.5625)) / 20;
  const double a = (0.625 - 1.5 * b) / 0.5;
  const std::vector<double> full = p.map.ToOriginal(std::vector<double>{a, b});
  ASSERT_EQ(full.size(), 6u);
  EXPECT_NEAR(full[0], 0.25 - a, 1e-12);
  EXPECT_NEAR(full[1], 0.75 - b, 1e-12);
  EXPECT_NEAR(full[4], 0.0, 1e-15);
  EXPECT_EQ(full[5], 1.0);
  for (const Equation& eq : original.equations) EXPECT_NEAR(Residual(eq, full), 0.0, 1e-12);
  // Boxes: a small box around the solution maps to boxes enclosing the full solution.
  const Box small{{a - 1e-9, a + 1e-9}, {b - 1e-9, b + 1e-9}};
  const Box big = p.map.ToOriginal(small);
  for (size_t i = 0; i < full.size(); ++i) EXPECT_TRUE(big[i].Contains(full[i])) << i;
  EXPECT_LT(big[0].Width(), 1e-8);

  const std::string text = p.DescribeMapping(original);
  EXPECT_NE(text.find("% u3_y = 1 (constant)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("% u1_x = 0.25 - u2_x\n"), std::string::npos) << text;
  EXPECT_NE(text.find("% u1_y = 0.75 - u2_y\n"), std::string::npos) << text;
  EXPECT_NE(text.find("% u3_x = 6.12323399574e-17 (constant)\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("% u2_x"), std::string::npos) << text;
}

TEST(Welding, LevelOneOnlyFixesTheThirdVector) {
  Params params;
  params.simplification_level = 1;
  params.dummify = 0;
  const PreparedSystem p = Prepare(Welding(), params);
  ASSERT_FALSE(p.inconsistent);
  EXPECT_EQ(p.system.variables.size(), 4u);
  EXPECT_EQ(p.system.equations.size(), 4u);
  params.simplification_level = 0;
  const PreparedSystem q = Prepare(Welding(), params);
  EXPECT_EQ(q.system.variables.size(), 6u);
  EXPECT_EQ(q.system.equations.size(), 6u);
}

}  // namespace
}  // namespace cuik
