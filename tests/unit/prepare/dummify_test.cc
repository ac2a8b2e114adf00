// Dummification: which equations are rewritten at each DUMMIFY level, sharing of the dummies,
// their ranges, and their defining equations.
#include "prepare/dummify.h"

#include <gtest/gtest.h>

#include "builder.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

using testing::AddEq;
using testing::AddVar;
using testing::Mono;

// x in [-1,2], y in [1,3], z in [-2,-1]; a circle, two general quadratics sharing x^2 and x*y,
// a quadratic inequality, a cubic and a single monomial.
System Quadratics() {
  System s;
  const int x = AddVar(s, "x", {-1, 2}), y = AddVar(s, "y", {1, 3}), z = AddVar(s, "z", {-2, -1});
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}})}, 4);                             // circle
  AddEq(s, {Mono(2, {{x, 2}}), Mono(1, {{x, 1}, {y, 1}}), Mono(1, {{z, 1}})}, 1);  // general
  AddEq(s, {Mono(1, {{x, 2}}), Mono(-3, {{y, 1}, {x, 1}}), Mono(1, {{y, 1}, {z, 1}})}, 2);
  AddEq(s, {Mono(1, {{z, 2}}), Mono(1, {{x, 1}, {z, 1}})}, 9, Comparison::kLessEqual);
  AddEq(s, {Mono(1, {{x, 3}}), Mono(1, {{y, 2}})}, 5);  // cubic
  AddEq(s, {Mono(1, {{x, 1}, {z, 1}})}, -1);            // single
  return s;
}

Params DummifyLevel(int level) {
  Params p;
  p.simplification_level = 0;
  p.dummify = level;
  return p;
}

std::vector<std::string> NamesFrom(const System& s, size_t first) {
  std::vector<std::string> out;
  for (size_t i = first; i < s.variables.size(); ++i) out.push_back(s.variables[i].name);
  return out;
}

TEST(Dummify, LevelOneSharesDummiesAndKeepsCircles) {
  const System original = Quadratics();
  const PreparedSystem p = Prepare(original, DummifyLevel(1));
  ASSERT_FALSE(p.inconsistent);
  // Order of first appearance; x^2 and x*y shared by equations 2 and 3; the inequality dummified.
  const std::vector<std::string> expected{"dummy_x_2", "dummy_x_y", "dummy_y_z", "dummy_z_2",
                                          "dummy_x_z"};
  EXPECT_EQ(NamesFrom(p.system, 3), expected);
  const auto range = [&](const char* name) {
    return p.system.variables[p.system.FindVariable(name)].range;
  };
  EXPECT_TRUE(range("dummy_x_2").Contains(Interval(0, 4)));
  EXPECT_LE(range("dummy_x_2").lo, 0.0);
  EXPECT_LT(range("dummy_x_2").hi, 4 + 1e-12);
  EXPECT_TRUE(range("dummy_x_y").Contains(Interval(-3, 6)));
  EXPECT_LT(range("dummy_x_y").Width(), 9 + 1e-12);
  EXPECT_TRUE(range("dummy_y_z").Contains(Interval(-6, -1)));
  for (size_t k = 3; k < p.system.variables.size(); ++k)
    EXPECT_EQ(p.system.variables[k].kind, VariableKind::kDummy);
  // 6 original equations + one defining equation per dummy, each x^2 - d = 0 or x*y - d = 0.
  ASSERT_EQ(p.system.equations.size(), 11u);
  for (size_t e = 6; e < 11; ++e) {
    const Equation& eq = p.system.equations[e];
    EXPECT_EQ(eq.role, EquationRole::kDummy);
    EXPECT_EQ(eq.rhs, 0.0);
    ASSERT_EQ(eq.terms.size(), 2u);
    EXPECT_TRUE(p.classes[e] == EquationClass::kParabola || p.classes[e] == EquationClass::kSaddle);
  }
  // Rewritten equations are linear; the circle, cubic and single monomial are untouched.
  EXPECT_EQ(p.classes[0], EquationClass::kCircle);
  EXPECT_EQ(p.classes[1], EquationClass::kLinear);
  EXPECT_EQ(p.classes[2], EquationClass::kLinear);
  EXPECT_EQ(p.classes[3], EquationClass::kLinear);
  EXPECT_EQ(p.system.equations[4].Degree(), 3);
  EXPECT_EQ(p.classes[5], EquationClass::kBilinearMonomial);
  // Dummy values are monomials of the point: the map computes them.
  const std::vector<double> point{1.5, 2, -1.25};
  const std::vector<double> s = p.map.ToSimplified(point);
  EXPECT_EQ(s[p.system.FindVariable("dummy_x_y")], 3.0);
  EXPECT_EQ(s[p.system.FindVariable("dummy_z_2")], 1.5625);
  for (size_t e = 6; e < 11; ++e) EXPECT_EQ(Residual(p.system.equations[e], s), 0.0);
  EXPECT_EQ(p.map.ToOriginal(s), point);
}

TEST(Dummify, LevelsTwoToFourAndZero) {
  const System original = Quadratics();
  // Level 2 also rewrites the circle (sharing dummy_x_2, adding dummy_y_2).
  const PreparedSystem two = Prepare(original, DummifyLevel(2));
  EXPECT_EQ(two.classes[0], EquationClass::kLinear);
  EXPECT_GE(two.system.FindVariable("dummy_y_2"), 0);
  EXPECT_EQ(two.system.variables.size(), 3u + 6u);
  // Level 3 keeps the circle and the inequality.
  const PreparedSystem three = Prepare(original, DummifyLevel(3));
  EXPECT_EQ(three.classes[0], EquationClass::kCircle);
  EXPECT_EQ(three.system.equations[3].Degree(), 2);
  EXPECT_EQ(three.system.FindVariable("dummy_z_2"), -1);
  // Level 4 rewrites the circle but keeps the inequality.
  const PreparedSystem four = Prepare(original, DummifyLevel(4));
  EXPECT_EQ(four.classes[0], EquationClass::kLinear);
  EXPECT_EQ(four.system.equations[3].Degree(), 2);
  // Level 0: nothing.
  const PreparedSystem zero = Prepare(original, DummifyLevel(0));
  EXPECT_EQ(zero.system.variables.size(), 3u);
  EXPECT_EQ(zero.system.equations.size(), 6u);
}

TEST(Dummify, KeptShapes) {
  System s;
  const int x = AddVar(s, "x", {-1, 1}), y = AddVar(s, "y", {-1, 1}), z = AddVar(s, "z", {-1, 1});
  AddEq(s, {Mono(1, {{x, 2}}), Mono(-2, {{y, 1}})}, 1);                    // parabola
  AddEq(s, {Mono(1, {{x, 1}, {y, 1}}), Mono(3, {{z, 1}})}, 1);             // saddle
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}}), Mono(1, {{z, 2}})}, 1);  // sphere
  AddEq(s, {Mono(1, {{x, 2}}), Mono(-1, {{z, 1}})}, 0, Comparison::kEqual, EquationRole::kDummy);
  for (int level = 1; level <= 4; ++level) {
    EXPECT_TRUE(KeptByDummify(s.equations[0], level));
    EXPECT_TRUE(KeptByDummify(s.equations[1], level));
    EXPECT_EQ(KeptByDummify(s.equations[2], level), level == 1 || level == 3);
    EXPECT_TRUE(KeptByDummify(s.equations[3], level));  // dummy equations never change
  }
}

TEST(Dummify, NamesNeverCaptureUserVariables) {
  System s;
  const int x = AddVar(s, "x", {-1, 1}), y = AddVar(s, "y", {-1, 1});
  AddVar(s, "dummy_x_2", {5, 6});
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{x, 1}, {y, 1}}), Mono(1, {{2, 1}})}, 1);
  System copy = s;
  const auto defs = Dummify(copy, 1);
  ASSERT_EQ(defs.size(), 2u);
  EXPECT_EQ(copy.variables[3].name, "dummy_x_2_");
  EXPECT_EQ(copy.variables[4].name, "dummy_x_y");
}

}  // namespace
}  // namespace cuik
