#include "solve/bisector.h"

#include <gtest/gtest.h>

namespace cuik {
namespace {

System TwoVariableCircle() {
  System s;
  s.variables = {{"x", VariableKind::kSystem, {-1, 1}}, {"y", VariableKind::kSystem, {-4, 4}}};
  Equation e;
  e.terms = {{1.0, {{0, FactorKind::kPower, 2}}}, {1.0, {{1, FactorKind::kPower, 2}}}};
  e.rhs = 1;
  e.Normalize();
  s.equations.push_back(e);
  return s;
}

TEST(BisectorTest, LargestSideSplitsWidestVariableNearTheMiddle) {
  System s = TwoVariableCircle();
  Bisector b(s, {true, true}, SplitRule::kLargestSide, 1e-6);
  SearchNode root{{{-1, 1}, {-4, 4}}, ""};
  NodeRandom r(1, root.path);
  auto [lo, hi] = b.Split(root, root.box, b.ChooseVariable(root.box, r), r);
  EXPECT_EQ(lo.path, "0");
  EXPECT_EQ(hi.path, "1");
  EXPECT_EQ(lo.box[0], root.box[0]);
  EXPECT_EQ(lo.box[1].hi, hi.box[1].lo);
  EXPECT_GE(lo.box[1].hi, -4 + 0.45 * 8);
  EXPECT_LE(lo.box[1].hi, -4 + 0.55 * 8);
}

TEST(BisectorTest, ErrorRuleFavoursTheVariableWithMoreCurvatureTimesWidth) {
  System s = TwoVariableCircle();
  Bisector b(s, {true, true}, SplitRule::kLinearisationError, 1e-6);
  NodeRandom r(1, "");
  // Both squares have the same curvature: the wider side contributes more error.
  EXPECT_EQ(b.ChooseVariable({{-1, 1}, {-4, 4}}, r), 1);
  EXPECT_EQ(b.ChooseVariable({{-3, 3}, {-0.5, 0.5}}, r), 0);
}

TEST(BisectorTest, NarrowSidesAreNotSplittable) {
  System s = TwoVariableCircle();
  Bisector b(s, {true, false}, SplitRule::kLargestSide, 1e-6);
  NodeRandom r(1, "");
  EXPECT_EQ(b.ChooseVariable({{0.5, 0.5 + 1e-6}, {-4, 4}}, r), -1);
}

TEST(BisectorTest, ChoicesDependOnlyOnSeedAndPath) {
  System s = TwoVariableCircle();
  Bisector b(s, {true, true}, SplitRule::kRandom, 1e-6);
  SearchNode node{{{-1, 1}, {-4, 4}}, "0110"};
  NodeRandom r1(7, node.path), r2(7, node.path);
  auto a = b.Split(node, node.box, b.ChooseVariable(node.box, r1), r1);
  auto c = b.Split(node, node.box, b.ChooseVariable(node.box, r2), r2);
  EXPECT_EQ(a.first.box, c.first.box);
  EXPECT_EQ(a.second.box, c.second.box);
}

TEST(NodeRandomTest, DistinctPathsGiveDistinctStreams) {
  NodeRandom a(1, "0"), b(1, "1"), c(1, "0");
  const uint64_t x = a.Next();
  EXPECT_NE(x, b.Next());
  EXPECT_EQ(x, c.Next());
  for (int i = 0; i < 1000; ++i) {
    const double u = a.Uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace cuik
