// Removal of unused variables, velocity parts and orphan dummies; the map of removed variables;
// the objective; restarting boxes; the cautious elimination.
#include <gtest/gtest.h>

#include "builder.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

using testing::AddEq;
using testing::AddVar;
using testing::Mono;

Params NoSimplification() {
  Params p;
  p.simplification_level = 0;
  p.dummify = 0;
  return p;
}

TEST(Removal, UnusedNonSystemVariablesGoSystemOnesStay) {
  System s;
  const int a = AddVar(s, "a", {-1, 1});
  AddVar(s, "free_sys", {-2, 2});                            // unused, system: stays
  AddVar(s, "free_sec", {-3, 3}, VariableKind::kSecondary);  // unused: removed
  const int b = AddVar(s, "b", {0, 1}, VariableKind::kCartesian);
  const int d = AddVar(s, "d", {0, 1}, VariableKind::kDummy);  // only in its dummy equation
  const int e = AddVar(s, "e", {0, 4}, VariableKind::kDummy);  // used by a system equation
  const int v = AddVar(s, "diff_a", {-9, 9}, VariableKind::kVelocity);
  AddVar(s, "free_cart", {-1, 1}, VariableKind::kCartesian);  // unused: removed
  AddEq(s, {Mono(1, {{a, 1}}), Mono(1, {{b, 1}}), Mono(1, {{e, 1}})}, 1);
  AddEq(s, {Mono(1, {{a, 2}}), Mono(-1, {{d, 1}})}, 0, Comparison::kEqual, EquationRole::kDummy);
  AddEq(s, {Mono(1, {{b, 2}}), Mono(-1, {{e, 1}})}, 0, Comparison::kEqual, EquationRole::kDummy);
  AddEq(s, {Mono(1, {{v, 1}}), Mono(2, {{a, 1}})}, 0, Comparison::kEqual, EquationRole::kVelocity);
  const PreparedSystem p = Prepare(s, NoSimplification());
  ASSERT_FALSE(p.inconsistent);
  std::vector<std::string> names;
  for (const Variable& var : p.system.variables) names.push_back(var.name);
  EXPECT_EQ(names, (std::vector<std::string>{"a", "free_sys", "b", "e"}));
  ASSERT_EQ(p.system.equations.size(), 2u);
  EXPECT_EQ(p.system.equations[1].role, EquationRole::kDummy);  // b^2 - e = 0 stays
  const std::vector<VariableImage>& im = p.map.images();
  EXPECT_TRUE(im[2].free);
  EXPECT_TRUE(im[4].free);
  EXPECT_TRUE(im[6].free);
  EXPECT_FALSE(im[1].free);
  // Removed variables come back with their whole range.
  const Box full = p.map.ToOriginal(Box{{0, 0.5}, {-1, 1}, {0.25, 0.5}, {1, 2}});
  EXPECT_EQ(full[2], Interval(-3, 3));
  EXPECT_EQ(full[6], Interval(-9, 9));
  EXPECT_EQ(full[0], Interval(0, 0.5));
  EXPECT_EQ(full[5], Interval(1, 2));
  const std::string text = p.DescribeMapping(s);
  EXPECT_NE(text.find("% free_sec : [-3, 3] (unused, removed)\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("free_sys"), std::string::npos) << text;
}

TEST(Removal, VariablesOnlyTheMapNeedsAreKept) {
  System s;  // s1 + s2 = 1 is the only equation: s1 = 1 - s2 needs s2 to stay
  const int s1 = AddVar(s, "s1", {0, 1}, VariableKind::kSecondary);
  const int s2 = AddVar(s, "s2", {0, 1}, VariableKind::kSecondary);
  AddEq(s, {Mono(1, {{s1, 1}}), Mono(1, {{s2, 1}})}, 1);
  const PreparedSystem p = Prepare(s, Params{});
  ASSERT_EQ(p.system.variables.size(), 1u);
  EXPECT_EQ(p.system.variables[0].name, "s2");
  EXPECT_TRUE(p.system.equations.empty());
  const std::vector<double> back = p.map.ToOriginal(std::vector<double>{0.25});
  EXPECT_EQ(back, (std::vector<double>{0.75, 0.25}));
  (void)s2;
}

TEST(Prepare, ObjectiveIsRewrittenAndRestartBoxesAreCropped) {
  System s;
  const int x = AddVar(s, "x", {-1, 1}, VariableKind::kSecondary);
  const int y = AddVar(s, "y", {-1, 1});
  AddEq(s, {Mono(1, {{x, 1}}), Mono(1, {{y, 1}})}, 1);  // x = 1 - y
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}})}, 1);
  s.search = SearchOrder::kMinimize;
  s.objective = {Mono(2, {{x, 2}})};
  s.objective_constant = 0.5;
  Params params;
  params.dummify = 0;
  const PreparedSystem p = Prepare(s, params);
  ASSERT_EQ(p.system.variables.size(), 1u);
  // 2 (1 - y)^2 + 0.5 = 2 y^2 - 4 y + 2.5; check at a few points.
  for (double yy : {-1.0, 0.0, 0.5, 1.0}) {
    Equation obj;
    obj.terms = p.system.objective;
    EXPECT_EQ(EvaluateLhs(obj, std::vector<double>{yy}) + p.system.objective_constant,
              2 * (1 - yy) * (1 - yy) + 0.5);
  }
  // y's range: 1 - [-1,1] = [0, 2] within [-1,1].
  EXPECT_LE(p.system.variables[0].range.lo, 0.0);
  EXPECT_GT(p.system.variables[0].range.lo, -1e-15);
  // Restart: x in [0, 0.25] forces y in [0.75, 1].
  const Box restart = p.map.ToSimplified(Box{{0, 0.25}, {-1, 1}});
  EXPECT_LE(restart[0].lo, 0.75);
  EXPECT_GT(restart[0].lo, 0.75 - 1e-15);
  EXPECT_EQ(restart[0].hi, 1.0);
}

TEST(Prepare, CautiousEliminationOnlyWhenExact) {
  System s;
  const int x = AddVar(s, "x", {-2, 2}), y = AddVar(s, "y", {-2, 2}), z = AddVar(s, "z", {-2, 2});
  AddEq(s, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}})}, 1);
  AddEq(s, {Mono(2, {{x, 2}}), Mono(2, {{y, 2}}), Mono(1, {{z, 1}}), Mono(1, {{x, 1}})}, 3);
  Params params;
  params.dummify = 0;
  const PreparedSystem p = Prepare(s, params);
  ASSERT_EQ(p.system.equations.size(), 2u);
  EXPECT_EQ(p.classes[0], EquationClass::kCircle);
  EXPECT_EQ(p.classes[1], EquationClass::kLinear);  // z + x = 1
  EXPECT_EQ(p.system.equations[1].rhs, 1.0);

  System t;  // ratio 1/3: not exact, left alone
  AddVar(t, "x", {-2, 2});
  AddVar(t, "y", {-2, 2});
  AddVar(t, "z", {-2, 2});
  AddEq(t, {Mono(3, {{x, 2}}), Mono(3, {{y, 2}})}, 2);
  AddEq(t, {Mono(1, {{x, 2}}), Mono(1, {{y, 2}}), Mono(1, {{z, 1}}), Mono(1, {{x, 1}})}, 1);
  const PreparedSystem q = Prepare(t, params);
  ASSERT_EQ(q.system.equations.size(), 2u);
  EXPECT_EQ(q.system.equations[1].terms.size(), 4u);
  // Level 1 does not eliminate.
  params.simplification_level = 1;
  EXPECT_EQ(Prepare(s, params).system.equations[1].terms.size(), 4u);
}

}  // namespace
}  // namespace cuik
