#include "prune/lp_relaxation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "lp_test_systems.h"

namespace cuik {
namespace {

using testing::AddEquation;
using testing::AddVariable;
using testing::Func;
using testing::InitialBox;
using testing::Poly;

// Contracts to a fixpoint (at most `passes` calls); returns the last result.
ContractResult Fixpoint(LpRelaxationContractor& ctc, Box& box, int passes = 30) {
  ContractResult r = ContractResult::kUnchanged;
  for (int i = 0; i < passes; ++i) {
    r = ctc.Contract(box);
    if (r != ContractResult::kReduced) break;
  }
  return r;
}

// The most important property: a planted solution is never lost and its box is never declared
// empty, over thousands of random boxes of all sizes.
void CheckPlantedSolutionsKept(const LpRelaxationOptions& options) {
  std::mt19937 rng(99);
  int boxes = 0, reduced = 0;
  uint64_t lps = 0;
  for (int sys = 0; sys < 60; ++sys) {
    const testing::PlantedSystem ps = testing::RandomPlantedSystem(rng, sys % 3 == 0, sys % 4 == 1);
    LpRelaxationContractor ctc(ps.system, options);
    for (int b = 0; b < 60; ++b, ++boxes) {
      Box box = testing::RandomBoxAround(rng, ps.solution);
      const Box before = box;
      ContractResult r = ContractResult::kUnchanged;
      for (int pass = 0; pass < 4; ++pass) {
        r = ctc.Contract(box);
        ASSERT_NE(r, ContractResult::kEmpty) << "system " << sys << " box " << b;
        if (r != ContractResult::kReduced) break;
      }
      for (size_t i = 0; i < box.size(); ++i) {
        ASSERT_TRUE(box[i].Contains(ps.solution[i]))
            << "system " << sys << " box " << b << " var " << i << ": " << ps.solution[i]
            << " not in " << box[i] << " (was " << before[i] << ")";
        ASSERT_TRUE(before[i].Contains(box[i]));
      }
      if (box != before) ++reduced;
    }
    EXPECT_EQ(ctc.stats().empty_proofs, 0u);
    lps += ctc.stats().lps_solved;
  }
  EXPECT_GT(reduced, boxes / 10);  // the contractor does real work on these systems
  EXPECT_GT(lps, 1000u);
}

TEST(LpRelaxation, NeverLosesAPlantedSolution) { CheckPlantedSolutionsKept({}); }

// The same with the solver's LP savings: skipped narrow variables, skipped LPs whose bound an
// earlier optimum nearly attains, and propagation between LPs.
TEST(LpRelaxation, NeverLosesAPlantedSolutionWithSkipsAndPropagation) {
  LpRelaxationOptions options;
  options.min_width = 0.05;
  options.attained_fraction = 0.05;
  options.propagate_between = true;
  CheckPlantedSolutionsKept(options);
}

System CircleAndLine() {
  System s;
  const int x = AddVariable(s, "x", {-1.5, 1.5});
  const int y = AddVariable(s, "y", {-1.5, 1.5});
  AddEquation(s, {Poly(1, {{x, 2}}), Poly(1, {{y, 2}})}, Comparison::kEqual, 1);
  AddEquation(s, {Poly(1, {{x, 1}}), Poly(1, {{y, 1}})}, Comparison::kEqual, 1.2);
  return s;
}

// x^2 + y^2 = 1, x + y = 1.2: both solutions have coordinates in [0.2258, 0.9742].
TEST(LpRelaxation, CircleAndLineShrinksTheBox) {
  const System s = CircleAndLine();
  LpRelaxationContractor ctc(s);
  Box box = InitialBox(s);
  ASSERT_EQ(ctc.Contract(box), ContractResult::kReduced);
  EXPECT_NE(Fixpoint(ctc, box), ContractResult::kEmpty);
  const double r = std::sqrt(1.44 - 4 * 0.22);
  const double lo = (1.2 - r) / 2, hi = (1.2 + r) / 2;
  for (const Interval& side : box) {
    EXPECT_LE(side.lo, lo);
    EXPECT_GE(side.hi, hi);
    EXPECT_LT(side.Width(), 1.0) << side;  // from 3.0
  }
  EXPECT_GT(ctc.stats().lps_solved, 4u);
  EXPECT_EQ(ctc.stats().lp_failures, 0u);
}

// x^2 + y^2 = 1, x = y on a box where interval evaluation of each row cannot see that there is
// no solution: the LP is infeasible and the elastic certificate proves it.
TEST(LpRelaxation, ProvesABoxWithoutSolutionsEmpty) {
  System s;
  const int x = AddVariable(s, "x", {0.8, 1.0});
  const int y = AddVariable(s, "y", {-1.0, 1.0});
  AddEquation(s, {Poly(1, {{x, 2}}), Poly(1, {{y, 2}})}, Comparison::kEqual, 1);
  AddEquation(s, {Poly(1, {{x, 1}}), Poly(-1, {{y, 1}})}, Comparison::kEqual, 0);
  LpRelaxationContractor ctc(s);
  Box box = InitialBox(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_EQ(ctc.stats().empty_proofs, 1u);
  EXPECT_GE(ctc.stats().lps_solved, 1u);  // decided by an LP, not by a single row
  // A box holding the solution (1/sqrt2, 1/sqrt2) is not emptied.
  Box good{{0.6, 1.0}, {-1.0, 1.0}};
  EXPECT_NE(Fixpoint(ctc, good), ContractResult::kEmpty);
  EXPECT_TRUE(good[0].Contains(std::sqrt(0.5)) && good[1].Contains(std::sqrt(0.5)));
}

// With every side narrower than min_width no variable gets an LP of its own, but one LP still
// runs, and its infeasibility still empties the box.
TEST(LpRelaxation, NarrowBoxStillGetsOneFeasibilityLp) {
  System s;
  const int x = AddVariable(s, "x", {0.8, 1.0});
  const int y = AddVariable(s, "y", {-1.0, 1.0});
  AddEquation(s, {Poly(1, {{x, 2}}), Poly(1, {{y, 2}})}, Comparison::kEqual, 1);
  AddEquation(s, {Poly(1, {{x, 1}}), Poly(-1, {{y, 1}})}, Comparison::kEqual, 0);
  LpRelaxationOptions options;
  options.min_width = 10.0;
  LpRelaxationContractor ctc(s, options);
  Box box = InitialBox(s);
  EXPECT_EQ(ctc.Contract(box), ContractResult::kEmpty);
  EXPECT_EQ(ctc.stats().lps_solved, 2u);  // the LP and its elastic infeasibility certificate
  Box good{{0.6, 1.0}, {-1.0, 1.0}};
  EXPECT_NE(ctc.Contract(good), ContractResult::kEmpty);
  EXPECT_EQ(ctc.stats().lps_solved, 3u);  // one LP for the feasible box
  EXPECT_TRUE(good[0].Contains(std::sqrt(0.5)) && good[1].Contains(std::sqrt(0.5)));
}

// The welding0D system of the CUIK paper (l1 = l2 = 1, l3 = 1.3, P = (0.25, 2.05), theta = pi/2).
System Welding() {
  System s;
  const int u1x = AddVariable(s, "u1_x", {-1, 1}), u1y = AddVariable(s, "u1_y", {-1, 1});
  const int u2x = AddVariable(s, "u2_x", {-1, 1}), u2y = AddVariable(s, "u2_y", {-1, 1});
  const int u3x = AddVariable(s, "u3_x", {-1, 1}), u3y = AddVariable(s, "u3_y", {-1, 1});
  const double theta = std::numbers::pi / 2;
  AddEquation(s, {Poly(1, {{u1x, 2}}), Poly(1, {{u1y, 2}})}, Comparison::kEqual, 1);
  AddEquation(s, {Poly(1, {{u2x, 2}}), Poly(1, {{u2y, 2}})}, Comparison::kEqual, 1);
  AddEquation(s, {Poly(1, {{u3x, 1}})}, Comparison::kEqual, std::cos(theta));
  AddEquation(s, {Poly(1, {{u3y, 1}})}, Comparison::kEqual, std::sin(theta));
  AddEquation(s, {Poly(1, {{u1x, 1}}), Poly(1, {{u2x, 1}}), Poly(1.3, {{u3x, 1}})},
              Comparison::kEqual, 0.25);
  AddEquation(s, {Poly(1, {{u1y, 1}}), Poly(1, {{u2y, 1}}), Poly(1.3, {{u3y, 1}})},
              Comparison::kEqual, 2.05);
  return s;
}

TEST(LpRelaxation, WeldingContracts) {
  const System s = Welding();
  LpRelaxationContractor ctc(s);
  Box box = InitialBox(s);
  EXPECT_NE(Fixpoint(ctc, box), ContractResult::kEmpty);
  // The two solutions: u1 + u2 = (0.25 - 1.3 cos(theta), 0.75), both unit vectors.
  const double sx = 0.25 - 1.3 * std::cos(std::numbers::pi / 2), sy = 2.05 - 1.3;
  const double len = std::hypot(sx, sy), h = std::sqrt(1 - len * len / 4);
  const double nx = -sy / len, ny = sx / len;
  for (double sign : {1.0, -1.0}) {
    const double u1[2] = {sx / 2 + sign * h * nx, sy / 2 + sign * h * ny};
    const double sol[6] = {u1[0], u1[1], sx - u1[0], sy - u1[1], 0.0, 1.0};
    for (int i = 0; i < 6; ++i)  // sol is a floating-point approximation: 1e-9 of slack
      EXPECT_TRUE(Interval(box[i].lo - 1e-9, box[i].hi + 1e-9).Contains(sol[i]))
          << i << " " << sol[i] << " " << box[i];
  }
  EXPECT_LT(box[4].Width(), 1e-6);
  EXPECT_LT(box[5].Width(), 1e-6);
  EXPECT_LT(box[1].Width(), 0.7);  // u1_y in [0.0845, 0.6655] from [-1, 1]
  EXPECT_LT(box[3].Width(), 0.7);
  EXPECT_LT(box[0].Width() + box[2].Width(), 3.8);
}

TEST(LpRelaxation, RespectsTheOptimiseMaskAndEpsilon) {
  const System s = CircleAndLine();
  LpRelaxationOptions only_x;
  only_x.optimise = {true, false};
  LpRelaxationContractor ctc(s, only_x);
  Box box = InitialBox(s);
  ctc.Contract(box);
  EXPECT_EQ(ctc.stats().lps_solved, 2u);
  EXPECT_EQ(box[1], Interval(-1.5, 1.5));
  EXPECT_LT(box[0].Width(), 3.0);
  // Sides narrower than epsilon are not LP-reduced.
  LpRelaxationContractor all(s);
  Box thin{{0.2258, 0.2258 + 1e-7}, {0.97, 0.98}};
  all.Contract(thin);
  EXPECT_EQ(all.stats().lps_solved, 2u);
}

// Throughput on the welding system (reported, and a loose sanity floor).
TEST(LpRelaxation, Throughput) {
  const System s = Welding();
  LpRelaxationContractor ctc(s);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto start = std::chrono::steady_clock::now();
  // Boxes around one solution (u1 = (-0.7464, 0.6655), u2 = (0.9964, 0.0845), u3 = (0, 1)).
  const double sol[6] = {-0.7464, 0.6655, 0.9964, 0.0845, 0.0, 1.0};
  for (int b = 0; b < 300; ++b) {
    Box box = InitialBox(s);
    for (int i = 0; i < 6; ++i) {
      const double w = 0.5 * std::fabs(u(rng));
      box[i] = Intersect(box[i], {sol[i] - w - 0.01, sol[i] + w + 0.01});
    }
    ctc.Contract(box);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double rate = ctc.stats().lps_solved / seconds;
  std::cout << "[ LP rate ] " << ctc.stats().lps_solved << " LPs in " << seconds << " s = " << rate
            << " LPs/s (welding, 6 vars, 6 eqs); failures " << ctc.stats().lp_failures << ", empty "
            << ctc.stats().empty_proofs << "\n";
  EXPECT_GT(rate, 100.0);
}

}  // namespace
}  // namespace cuik
