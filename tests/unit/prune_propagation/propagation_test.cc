#include "prune/propagation.h"

#include <gtest/gtest.h>

#include "../support/system_builder.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace cuik {
namespace {

Factor Pw(int var, int exponent = 1) { return {var, FactorKind::kPower, exponent}; }
Factor Fn(FactorKind kind, int var, int exponent = 1) { return {var, kind, exponent}; }
Monomial Term(double c, std::vector<Factor> factors) { return {c, std::move(factors)}; }

void AddVar(System& s, const std::string& name, double lo, double hi) {
  Variable v;
  v.name = name;
  v.range = {lo, hi};
  s.variables.push_back(v);
}

using test::AddEq;

Box Ranges(const System& s) {
  Box b;
  for (const Variable& v : s.variables) b.push_back(v.range);
  return b;
}

TEST(PropagationTest, CircleAndFixedXTightensYToTheHullOfBothRoots) {
  System s;
  AddVar(s, "x", -2, 2);
  AddVar(s, "y", -2, 2);
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(1, {Pw(1, 2)})}, Comparison::kEqual, 1.0);
  AddEq(s, {Term(1, {Pw(0)})}, Comparison::kEqual, 0.5);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  const double root = std::sqrt(0.75);
  EXPECT_TRUE(box[0].Contains(0.5));
  EXPECT_LT(box[0].Width(), 1e-12);
  EXPECT_TRUE(box[1].Contains(root) && box[1].Contains(-root));
  EXPECT_NEAR(box[1].lo, -root, 1e-9);
  EXPECT_NEAR(box[1].hi, root, 1e-9);
}

TEST(PropagationTest, BilinearDividesByTheOtherFactor) {
  System s;
  AddVar(s, "x", 2, 4);
  AddVar(s, "y", -10, 10);
  AddEq(s, {Term(1, {Pw(0), Pw(1)})}, Comparison::kEqual, 1.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_LE(box[1].lo, 0.25);
  EXPECT_GE(box[1].hi, 0.5);
  EXPECT_NEAR(box[1].lo, 0.25, 1e-12);
  EXPECT_NEAR(box[1].hi, 0.5, 1e-12);
  EXPECT_EQ(box[0].lo, 2.0);  // x*y = 1 with y in [0.25, 0.5] allows all of [2, 4]
  EXPECT_EQ(box[0].hi, 4.0);
}

TEST(PropagationTest, InconsistentSystemsAreProvenEmpty) {
  System s;
  AddVar(s, "x", -2, 2);
  AddVar(s, "y", -2, 2);
  // x + y = 3 forces x, y >= 1, so x^2 + y^2 >= 2 > 1.
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(1, {Pw(1, 2)})}, Comparison::kEqual, 1.0);
  AddEq(s, {Term(1, {Pw(0)}), Term(1, {Pw(1)})}, Comparison::kEqual, 3.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_EQ(ctc.stats().empty_proofs, 1u);
  EXPECT_EQ(ctc.stats().contractions, 1u);

  System t;
  AddVar(t, "x", -2, 2);
  AddEq(t, {Term(1, {Pw(0, 2)})}, Comparison::kEqual, -1.0);
  PropagationContractor ctc2(t);
  Box box2 = Ranges(t);
  EXPECT_EQ(ctc2.Contract(box2), ContractResult::kEmpty);
}

TEST(PropagationTest, InequalitiesBoundOneSide) {
  System s;
  AddVar(s, "x", 0.75, 2);
  AddVar(s, "y", -5, 5);
  AddEq(s, {Term(1, {Pw(0)}), Term(1, {Pw(1)})}, Comparison::kLessEqual, 1.0);
  AddEq(s, {Term(2, {Pw(1)})}, Comparison::kGreaterEqual, -1.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_NEAR(box[1].hi, 0.25, 1e-12);
  EXPECT_GE(box[1].hi, 0.25);
  EXPECT_NEAR(box[1].lo, -0.5, 1e-12);
  EXPECT_LE(box[1].lo, -0.5);
  EXPECT_EQ(box[0].lo, 0.75);
  EXPECT_NEAR(box[0].hi, 1.5, 1e-12);  // x <= 1 - y <= 1.5
}

TEST(PropagationTest, TrigonometricAndExponentialFactorsAreInverted) {
  System s;
  AddVar(s, "t", 0, 1.5);
  AddVar(s, "u", 0, 1.5);
  AddVar(s, "v", -3, 3);
  AddEq(s, {Term(1, {Fn(FactorKind::kSin, 0)})}, Comparison::kEqual, 0.5);
  AddEq(s, {Term(4, {Fn(FactorKind::kCos, 1, 2)})}, Comparison::kEqual, 1.0);  // cos(u)^2 = 1/4
  AddEq(s, {Term(1, {Fn(FactorKind::kExp, 2)})}, Comparison::kEqual, 2.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  const double pi = std::numbers::pi;
  EXPECT_TRUE(box[0].Contains(pi / 6));
  EXPECT_LT(box[0].Width(), 1e-12);
  EXPECT_TRUE(box[1].Contains(pi / 3));  // cos(u) = -1/2 has no root in [0, 1.5]
  EXPECT_LT(box[1].Width(), 1e-12);
  EXPECT_TRUE(box[2].Contains(std::log(2.0)));
  EXPECT_LT(box[2].Width(), 1e-12);
}

TEST(PropagationTest, TrigonometricRangesAcrossBranchEndsAreStillInverted) {
  const double pi = std::numbers::pi;
  System s;
  AddVar(s, "t", -pi, pi);
  AddVar(s, "u", -pi, pi);
  AddVar(s, "w", -pi / 2, 0.0);
  AddEq(s, {Term(1, {Fn(FactorKind::kSin, 0)})}, Comparison::kEqual, 0.5);
  AddEq(s, {Term(1, {Fn(FactorKind::kCos, 1)})}, Comparison::kGreaterEqual, 0.5);
  AddEq(s, {Term(1, {Fn(FactorKind::kSin, 2)})}, Comparison::kLessEqual, -0.5);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_TRUE(box[0].Contains(pi / 6) && box[0].Contains(5 * pi / 6));
  EXPECT_NEAR(box[0].lo, pi / 6, 1e-9);
  EXPECT_NEAR(box[0].hi, 5 * pi / 6, 1e-9);
  EXPECT_TRUE(box[1].Contains(-pi / 3) && box[1].Contains(pi / 3));
  EXPECT_NEAR(box[1].lo, -pi / 3, 1e-9);
  EXPECT_NEAR(box[1].hi, pi / 3, 1e-9);
  EXPECT_TRUE(box[2].Contains(-pi / 2) && box[2].Contains(-pi / 6));
  EXPECT_EQ(box[2].lo, -pi / 2);
  EXPECT_NEAR(box[2].hi, -pi / 6, 1e-9);
}

TEST(PropagationTest, ChainsPropagateThroughTheQueueWhateverTheEquationOrder) {
  // x4 = x3 = x2 = x1 = x0 = 1, written last-link-first so that one pass is not enough.
  System s;
  const int n = 6;
  for (int i = 0; i < n; ++i) AddVar(s, "x" + std::to_string(i), -10, 10);
  for (int i = n - 1; i >= 1; --i)
    AddEq(s, {Term(1, {Pw(i)}), Term(-1, {Pw(i - 1)})}, Comparison::kEqual, 0.0);
  AddEq(s, {Term(1, {Pw(0)})}, Comparison::kEqual, 1.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(box[i].Contains(1.0)) << i;
    EXPECT_LT(box[i].Width(), 1e-12) << i;
  }
}

TEST(PropagationTest, MaxSweepsBoundsTheWork) {
  // x = y/2, y = x/2 contracts [-1,1]^2 geometrically towards 0: more sweeps, smaller box.
  System s;
  AddVar(s, "x", -1, 1);
  AddVar(s, "y", -1, 1);
  AddEq(s, {Term(1, {Pw(0)}), Term(-0.5, {Pw(1)})}, Comparison::kEqual, 0.0);
  AddEq(s, {Term(1, {Pw(1)}), Term(-0.5, {Pw(0)})}, Comparison::kEqual, 0.0);
  PropagationOptions few;
  few.max_sweeps = 2;
  PropagationOptions many;
  many.max_sweeps = 20;
  many.epsilon = 0.0;
  many.min_relative_gain = 0.0;
  PropagationContractor ctc_few(s, few), ctc_many(s, many);
  Box a = Ranges(s), b = Ranges(s);
  EXPECT_EQ(ctc_few.Contract(a), ContractResult::kReduced);
  EXPECT_EQ(ctc_many.Contract(b), ContractResult::kReduced);
  // Each revision of one equation halves one side: 2 sweeps = 4 revisions -> widths >= 2/2^4.
  EXPECT_GE(a[0].Width(), 2.0 / 16);
  EXPECT_LT(b[0].Width(), 2.0 / 1e10);
  EXPECT_TRUE(a[0].Contains(0.0) && b[0].Contains(0.0) && b[1].Contains(0.0));
}

TEST(PropagationTest, NarrowSidesAreNotContractedButStillProveEmptiness) {
  System s;
  AddVar(s, "x", 0, 1e-7);
  AddEq(s, {Term(1, {Pw(0)})}, Comparison::kEqual, 5e-8);
  PropagationContractor ctc(s);  // epsilon 1e-6 > width
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);
  EXPECT_EQ(box[0].hi, 1e-7);

  PropagationOptions fine;
  fine.epsilon = 0.0;
  PropagationContractor ctc_fine(s, fine);
  EXPECT_EQ(ctc_fine.Contract(box), ContractResult::kReduced);
  EXPECT_LT(box[0].Width(), 1e-20);

  Box outside = {Interval(1e-7, 2e-7)};
  EXPECT_EQ(ctc.Contract(outside), ContractResult::kEmpty);
}

TEST(PropagationTest, VelocityEquationsAreIgnoredOthersAreUsed) {
  System s;
  AddVar(s, "x", -1, 1);
  AddEq(s, {Term(1, {Pw(0, 2)})}, Comparison::kEqual, -4.0, EquationRole::kVelocity);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);

  for (EquationRole role :
       {EquationRole::kCoord, EquationRole::kDummy, EquationRole::kNonDynamic}) {
    System t;
    AddVar(t, "x", -1, 1);
    AddEq(t, {Term(1, {Pw(0, 2)})}, Comparison::kEqual, -4.0, role);
    PropagationContractor c(t);
    Box b = Ranges(t);
    EXPECT_EQ(c.Contract(b), ContractResult::kEmpty);
  }
}

TEST(PropagationTest, UnchangedWhenNothingCanBeRemoved) {
  System s;
  AddVar(s, "x", -1, 1);
  AddVar(s, "y", -1, 1);
  AddEq(s, {Term(1, {Pw(0)}), Term(1, {Pw(1)})}, Comparison::kEqual, 0.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kUnchanged);
  EXPECT_EQ(box, Ranges(s));
}

TEST(PropagationTest, DivisorSpanningZeroIsSkippedNotMisused) {
  // x*y = 1 with y spanning 0: nothing can be said about x from y, but y gets [1/4, 1] from x.
  System s;
  AddVar(s, "x", 1, 4);
  AddVar(s, "y", -1, 1);
  AddEq(s, {Term(1, {Pw(0), Pw(1)})}, Comparison::kEqual, 1.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_NEAR(box[1].lo, 0.25, 1e-12);
  EXPECT_EQ(box[1].hi, 1.0);
  EXPECT_EQ(box[0].lo, 1.0);
  EXPECT_EQ(box[0].hi, 4.0);
}

TEST(PropagationTest, UnboundedSidesDoNotProduceFalseEmptiness) {
  const double inf = std::numeric_limits<double>::infinity();
  System s;
  AddVar(s, "x", -inf, inf);
  AddVar(s, "y", -inf, inf);
  AddEq(s, {Term(1, {Pw(0, 2)}), Term(-1, {Pw(1, 2)})}, Comparison::kEqual, 0.0);
  AddEq(s, {Term(1, {Pw(0), Pw(1)}), Term(1, {Pw(1)})}, Comparison::kEqual, 2.0);
  PropagationContractor ctc(s);
  Box box = Ranges(s);
  EXPECT_NE(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_TRUE(box[0].Contains(1.0) && box[1].Contains(1.0));
}

}  // namespace
}  // namespace cuik
