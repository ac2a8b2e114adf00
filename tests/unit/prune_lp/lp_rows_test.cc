#include "prune/lp_rows.h"

#include <gtest/gtest.h>

#include <random>

#include "lp_test_systems.h"

namespace cuik {
namespace {

using testing::PlantedSystem;
using testing::RandomBoxAround;
using testing::RandomPlantedSystem;

// Value of a row's linear form at the LP point of x (x, then every aux monomial), enclosed.
Interval RowValueAt(const SparseLpRow& row, const LpRelaxationRows& rel,
                    const std::vector<double>& x) {
  Interval v(0.0);
  for (size_t k = 0; k < row.cols.size(); ++k) {
    const int col = row.cols[k];
    Interval z;
    if (col < rel.num_vars()) {
      z = Interval(x[col]);
    } else {
      const QuadraticMonomial& q = rel.aux()[col - rel.num_vars()];
      z = Interval(x[q.var_a]) * Interval(x[q.var_b]);
    }
    v += Interval(row.coefs[k]) * z;
  }
  return v;
}

int NumAuxRows(const LpRelaxationRows& rel) {
  int r = 0;
  for (const QuadraticMonomial& q : rel.aux()) r += q.IsSquare() ? 3 : 4;
  return r;
}

// Every row holds at the planted solution, for boxes of every size (which exercises the
// quadratic, McCormick and Taylor forms), and the square/McCormick rows hold at every point of
// the box.
TEST(LpRows, RowsAreValidOnRandomPlantedSystems) {
  std::mt19937 rng(2024);
  int rows_checked = 0, bounded_rows = 0;
  for (int sys = 0; sys < 200; ++sys) {
    const PlantedSystem ps = RandomPlantedSystem(rng, sys % 3 == 0, sys % 4 == 0);
    LpRelaxationRows rel(ps.system, LpRowOptions{});
    const int first_aux_row = rel.num_rows() - NumAuxRows(rel);
    for (int b = 0; b < 40; ++b) {
      const Box box = RandomBoxAround(rng, ps.solution);
      ASSERT_TRUE(rel.Build(box)) << "a row excluded the planted solution, system " << sys;
      for (int r = 0; r < rel.num_rows(); ++r) {
        const SparseLpRow& row = rel.rows()[r];
        if (row.bounds.IsBounded() || std::isfinite(row.bounds.lo) || std::isfinite(row.bounds.hi))
          ++bounded_rows;
        ++rows_checked;
        EXPECT_FALSE(Intersect(RowValueAt(row, rel, ps.solution), row.bounds).IsEmpty())
            << "system " << sys << " box " << b << " row " << r;
      }
      std::uniform_real_distribution<double> u(0, 1);
      std::vector<double> x(box.size());
      for (int trial = 0; trial < 5; ++trial) {
        for (size_t i = 0; i < box.size(); ++i)
          x[i] = std::clamp(box[i].lo + u(rng) * (box[i].hi - box[i].lo), box[i].lo, box[i].hi);
        for (int r = first_aux_row; r < rel.num_rows(); ++r) {
          const SparseLpRow& row = rel.rows()[r];
          EXPECT_FALSE(Intersect(RowValueAt(row, rel, x), row.bounds).IsEmpty())
              << "system " << sys << " aux row " << r;
        }
      }
    }
  }
  EXPECT_GT(bounded_rows, rows_checked / 4);  // most rows are real constraints, not free
}

// x^2 on [1, 3]: the secant is w <= 4x - 3, the tangents w >= 2x - 1, 4x - 4, 6x - 9.
TEST(LpRows, SquareRowsAreTheSecantAndTangents) {
  System s;
  const int x = testing::AddVariable(s, "x", {1, 3});
  const int y = testing::AddVariable(s, "y", {0, 10});
  testing::AddEquation(s, {testing::Poly(1, {{x, 2}}), testing::Poly(-1, {{y, 1}})},
                       Comparison::kEqual, 0);
  LpRelaxationRows rel(s, LpRowOptions{});
  ASSERT_EQ(rel.num_rows(), 4);
  ASSERT_TRUE(rel.Build(testing::InitialBox(s)));
  // Row 1: w - 4x in [-4, -3] (midpoint tangent, secant).
  const SparseLpRow& secant = rel.rows()[1];
  ASSERT_EQ(secant.cols.size(), 2u);
  EXPECT_EQ(secant.coefs[0], -4.0);
  EXPECT_EQ(secant.coefs[1], 1.0);
  EXPECT_NEAR(secant.bounds.lo, -4.0, 1e-12);
  EXPECT_LE(secant.bounds.lo, -4.0);
  EXPECT_NEAR(secant.bounds.hi, -3.0, 1e-12);
  EXPECT_GE(secant.bounds.hi, -3.0);
  // Rows 2, 3: w - 2x >= -1, w - 6x >= -9, no upper side.
  EXPECT_NEAR(rel.rows()[2].bounds.lo, -1.0, 1e-12);
  EXPECT_EQ(rel.rows()[2].bounds.hi, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(rel.rows()[3].bounds.lo, -9.0, 1e-12);
}

// A row that cannot hold anywhere on the box proves it empty; a small box switches the equation
// row to its Taylor form (coefficients on x and y instead of the aux column).
TEST(LpRows, ViolatedRowAndTaylorSwitch) {
  System s;
  const int x = testing::AddVariable(s, "x", {-1, 1});
  const int y = testing::AddVariable(s, "y", {-1, 1});
  testing::AddEquation(s, {testing::Poly(1, {{x, 2}}), testing::Poly(1, {{y, 2}})},
                       Comparison::kEqual, 1);
  LpRelaxationRows rel(s, LpRowOptions{});
  EXPECT_FALSE(rel.Build(Box{{0.0, 0.5}, {0.0, 0.5}}));  // x^2 + y^2 <= 0.5 < 1
  ASSERT_TRUE(rel.Build(Box{{0.7, 0.72}, {0.7, 0.72}}));
  const SparseLpRow& taylor = rel.rows()[0];
  ASSERT_EQ(taylor.cols, (std::vector<int>{x, y}));
  EXPECT_NEAR(taylor.coefs[0], 1.42, 1e-12);  // 2 * centre
  ASSERT_TRUE(rel.Build(Box{{0.0, 1.0}, {0.0, 1.0}}));
  EXPECT_EQ(rel.rows()[0].cols, (std::vector<int>{2, 3}));  // the two aux columns
}

}  // namespace
}  // namespace cuik
