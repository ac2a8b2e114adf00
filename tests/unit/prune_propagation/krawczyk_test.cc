#include "prune/krawczyk.h"

#include <gtest/gtest.h>

#include "../support/system_builder.h"

#include <cmath>
#include <vector>

namespace cuik {
namespace {

Factor Pw(int var, int exponent = 1) { return {var, FactorKind::kPower, exponent}; }
Monomial Term(double c, std::vector<Factor> factors) { return {c, std::move(factors)}; }

void AddVar(System& s, double lo, double hi) {
  Variable v;
  v.name = "x" + std::to_string(s.variables.size());
  v.range = {lo, hi};
  s.variables.push_back(v);
}

using test::AddEq;

// x^2 + y^2 = 1, x - y = 0: regular roots at ±(1/sqrt 2, 1/sqrt 2).
System CircleLine() {
  System s;
  AddVar(s, -2, 2);
  AddVar(s, -2, 2);
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(1, {Pw(1, 2)})}, Comparison::kEqual, 1.0);
  AddEq(s, {Term(1, {Pw(0)}), Term(-1, {Pw(1)})}, Comparison::kEqual, 0.0);
  return s;
}

Box BoxAround(double x, double y, double side, double offset) {
  return {Interval(x - side / 2 + offset, x + side / 2 + offset),
          Interval(y - side / 2 - offset, y + side / 2 - offset)};
}

TEST(KrawczykTest, VerifiesARegularRootAndShrinksItsBox) {
  const System s = CircleLine();
  KrawczykContractor ctc(s);
  ASSERT_TRUE(ctc.applicable());
  const double r = std::sqrt(0.5);
  Box box = BoxAround(r, r, 1e-3, 1e-4);  // off-centre on purpose
  const Box before = box;
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_TRUE(ctc.last_box_verified());
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(box[i].Contains(r));
    EXPECT_TRUE(before[i].Contains(box[i]));
    EXPECT_LT(box[i].Width(), 1e-5);  // quadratic contraction: ~ side^2
  }
  // Iterating converges to a tight enclosure that stays verified.
  for (int k = 0; k < 5; ++k) ctc.Contract(box);
  EXPECT_TRUE(box[0].Contains(r) && box[1].Contains(r));
  EXPECT_LT(box[0].Width(), 1e-14);
  EXPECT_EQ(ctc.stats().contractions, 6u);
}

TEST(KrawczykTest, ProvesASmallBoxWithoutRootEmpty) {
  const System s = CircleLine();
  KrawczykContractor ctc(s);
  Box box = BoxAround(0.9, 0.1, 1e-3, 0.0);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_FALSE(ctc.last_box_verified());
  EXPECT_EQ(ctc.stats().empty_proofs, 1u);
  // Close to, but not around, the root: still empty.
  const double r = std::sqrt(0.5);
  Box near = BoxAround(r + 2e-3, r + 2e-3, 1e-3, 0.0);
  EXPECT_EQ(ctc.Contract(near), ContractResult::kEmpty);
}

TEST(KrawczykTest, LargeBoxWithTwoRootsIsNotVerified) {
  const System s = CircleLine();
  KrawczykContractor ctc(s);
  Box box = {Interval(-2, 2), Interval(-2, 2)};
  EXPECT_NE(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_FALSE(ctc.last_box_verified());
  const double r = std::sqrt(0.5);
  EXPECT_TRUE(box[0].Contains(r) && box[0].Contains(-r));
}

TEST(KrawczykTest, NonSquareSystemsAreLeftAlone) {
  System s = CircleLine();
  AddVar(s, -1, 1);  // 2 equations, 3 variables
  KrawczykContractor ctc(s);
  EXPECT_FALSE(ctc.applicable());
  Box box = {Interval(0.9, 0.901), Interval(0.1, 0.101), Interval(-1, 1)};
  const Box before = box;
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);
  EXPECT_EQ(box, before);
  EXPECT_FALSE(ctc.last_box_verified());

  // Inequalities and non-dynamic or velocity equations do not count towards squareness.
  System t = CircleLine();
  AddVar(t, -1, 1);
  AddEq(t, {Term(1, {Pw(2)})}, Comparison::kLessEqual, 0.5);
  AddEq(t, {Term(1, {Pw(2)})}, Comparison::kEqual, 0.5, EquationRole::kNonDynamic);
  AddEq(t, {Term(1, {Pw(2)})}, Comparison::kEqual, 0.5, EquationRole::kVelocity);
  EXPECT_FALSE(KrawczykContractor(t).applicable());
  AddEq(t, {Term(1, {Pw(2)})}, Comparison::kEqual, 0.5, EquationRole::kDummy);
  EXPECT_TRUE(KrawczykContractor(t).applicable());
}

TEST(KrawczykTest, SingularCentreJacobianIsSkipped) {
  // x^2 = 0, y = 0: the Jacobian at the centre (0, 0) of a symmetric box is singular.
  System s;
  AddVar(s, -1, 1);
  AddVar(s, -1, 1);
  AddEq(s, {Term(1, {Pw(0, 2)})}, Comparison::kEqual, 0.0);
  AddEq(s, {Term(1, {Pw(1)})}, Comparison::kEqual, 0.0);
  KrawczykContractor ctc(s);
  Box box = {Interval(-0.5, 0.5), Interval(-0.5, 0.5)};
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);
  EXPECT_FALSE(ctc.last_box_verified());
}

TEST(KrawczykTest, UnboundedBoxesAreSkipped) {
  const System s = CircleLine();
  KrawczykContractor ctc(s);
  Box box = {Interval(0, INFINITY), Interval(0, 1)};
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);
}

TEST(KrawczykTest, DegenerateBoxAtAnExactRootIsKeptButNotVerified) {
  // (1/2, 1/2) solves x + y = 1, x - y = 0 exactly; a point box has no interior to verify in.
  System s;
  AddVar(s, -2, 2);
  AddVar(s, -2, 2);
  AddEq(s, {Term(1, {Pw(0)}), Term(1, {Pw(1)})}, Comparison::kEqual, 1.0);
  AddEq(s, {Term(1, {Pw(0)}), Term(-1, {Pw(1)})}, Comparison::kEqual, 0.0);
  KrawczykContractor ctc(s);
  Box box = {Interval(0.5), Interval(0.5)};
  EXPECT_NE(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_TRUE(box[0].Contains(0.5) && box[1].Contains(0.5));
  EXPECT_FALSE(ctc.last_box_verified());
}

}  // namespace
}  // namespace cuik
