#include <glpk.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "prune/lp_safe_bound.h"

namespace cuik {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SparseLpRow Row(std::vector<int> cols, std::vector<double> coefs, Interval bounds) {
  SparseLpRow r;
  r.cols = std::move(cols);
  r.coefs = std::move(coefs);
  r.bounds = bounds;
  return r;
}

// A GLPK copy of the LP min c^T z, rows, z in cols.
struct GlpkLp {
  glp_prob* lp = glp_create_prob();
  GlpkLp(const std::vector<SparseLpRow>& rows, const std::vector<Interval>& cols,
         const std::vector<double>& c) {
    glp_term_out(GLP_OFF);
    glp_set_obj_dir(lp, GLP_MIN);
    glp_add_cols(lp, static_cast<int>(cols.size()));
    glp_add_rows(lp, static_cast<int>(rows.size()));
    for (size_t j = 0; j < cols.size(); ++j) {
      glp_set_col_bnds(lp, j + 1, cols[j].lo == cols[j].hi ? GLP_FX : GLP_DB, cols[j].lo,
                       cols[j].hi);
      glp_set_obj_coef(lp, j + 1, c[j]);
    }
    for (size_t i = 0; i < rows.size(); ++i) {
      std::vector<int> ind{0};
      std::vector<double> val{0.0};
      for (size_t k = 0; k < rows[i].cols.size(); ++k) {
        ind.push_back(rows[i].cols[k] + 1);
        val.push_back(rows[i].coefs[k]);
      }
      glp_set_mat_row(lp, i + 1, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
      const Interval b = rows[i].bounds;
      const int type = std::isfinite(b.lo) ? (std::isfinite(b.hi) ? GLP_DB : GLP_LO)
                                           : (std::isfinite(b.hi) ? GLP_UP : GLP_FR);
      glp_set_row_bnds(lp, i + 1, type, std::isfinite(b.lo) ? b.lo : 0,
                       std::isfinite(b.hi) ? b.hi : 0);
    }
  }
  ~GlpkLp() { glp_delete_prob(lp); }
  // Runs the floating-point simplex; returns GLPK's status.
  int Simplex() {
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    EXPECT_EQ(glp_simplex(lp, &parm), 0);
    return glp_get_status(lp);
  }
  std::vector<double> Duals(size_t rows) const {
    std::vector<double> y(rows);
    for (size_t i = 0; i < rows; ++i) y[i] = glp_get_row_dual(lp, i + 1);
    return y;
  }
};

// min -x - 2y s.t. x + y <= 4, x + 3y <= 6, 0 <= x, y <= 10: optimum -5 at (3, 1) with duals
// (-1/2, -1/2).
struct HandLp {
  std::vector<SparseLpRow> rows{Row({0, 1}, {1, 1}, {-kInf, 4}), Row({0, 1}, {1, 3}, {-kInf, 6})};
  std::vector<Interval> cols{{0, 10}, {0, 10}};
  std::vector<double> c{-1, -2};
};

TEST(SafeBound, ExactDualGivesTheOptimum) {
  HandLp lp;
  std::vector<Interval> scratch;
  const double bound =
      SafeLowerBound(lp.rows, lp.cols, lp.c, std::vector<double>{-0.5, -0.5}, scratch);
  EXPECT_LE(bound, -5.0);
  EXPECT_GE(bound, -5.0 - 1e-12);
}

TEST(SafeBound, GlpkDualSignConventionMatches) {
  HandLp lp;
  GlpkLp g(lp.rows, lp.cols, lp.c);
  ASSERT_EQ(g.Simplex(), GLP_OPT);
  std::vector<Interval> scratch;
  const double bound = SafeLowerBound(lp.rows, lp.cols, lp.c, g.Duals(2), scratch);
  EXPECT_LE(bound, -5.0);
  EXPECT_GE(bound, -5.0 - 1e-9);
}

TEST(SafeBound, WrongDualsStayValid) {
  HandLp lp;
  std::vector<Interval> scratch;
  // y = 0: only the box: -10 - 20.
  EXPECT_LE(SafeLowerBound(lp.rows, lp.cols, lp.c, std::vector<double>{0, 0}, scratch),
            -30.0 + 1e-12);
  // Positive multipliers on <= rows would use their -inf lower side: dropped, same as y = 0.
  EXPECT_LE(SafeLowerBound(lp.rows, lp.cols, lp.c, std::vector<double>{1, 2}, scratch),
            -30.0 + 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int t = 0; t < 1000; ++t) {
    const std::vector<double> y{u(rng), u(rng)};
    EXPECT_LE(SafeLowerBound(lp.rows, lp.cols, lp.c, y, scratch), -5.0);
  }
}

TEST(SafeBound, UnboundedColumnWithWrongReducedCostGivesMinusInfinity) {
  HandLp lp;
  lp.cols[0] = {0, kInf};
  std::vector<Interval> scratch;
  // y = 0 leaves reduced cost -1 on x in [0, inf): no finite bound.
  EXPECT_EQ(SafeLowerBound(lp.rows, lp.cols, lp.c, std::vector<double>{0, 0}, scratch), -kInf);
  // The true duals make both reduced costs 0, so the unbounded column does not matter.
  const double bound =
      SafeLowerBound(lp.rows, lp.cols, lp.c, std::vector<double>{-0.5, -0.5}, scratch);
  EXPECT_LE(bound, -5.0);
  EXPECT_GE(bound, -5.0 - 1e-12);
}

TEST(SafeBound, FarkasCertificate) {
  // x + y >= 3 with x, y in [0, 1] is infeasible; y = 1 proves it, y = 0 or -1 does not.
  std::vector<SparseLpRow> rows{Row({0, 1}, {1, 1}, {3, kInf})};
  std::vector<Interval> cols{{0, 1}, {0, 1}};
  std::vector<Interval> scratch;
  EXPECT_TRUE(ProvesInfeasible(rows, cols, std::vector<double>{1.0}, scratch));
  EXPECT_FALSE(ProvesInfeasible(rows, cols, std::vector<double>{0.0}, scratch));
  EXPECT_FALSE(ProvesInfeasible(rows, cols, std::vector<double>{-1.0}, scratch));
  // Barely feasible (x + y >= 2): no multiplier may prove infeasibility.
  rows[0].bounds = {2, kInf};
  for (double y : {0.5, 1.0, 2.0, 1e9})
    EXPECT_FALSE(ProvesInfeasible(rows, cols, std::vector<double>{y}, scratch));
}

__extension__ typedef __float128 Quad;

// Minimum of a tiny bounded LP by enumerating the vertices (every choice of n active hyperplanes
// among row sides and column bounds) in quadruple precision: an oracle independent of GLPK and of
// the code under test, accurate to ~1e-28.
double BruteForceMinimum(const std::vector<SparseLpRow>& rows, const std::vector<Interval>& cols,
                         const std::vector<double>& c) {
  const int n = static_cast<int>(cols.size());
  std::vector<std::vector<Quad>> planes;  // dense a (n entries) then rhs
  auto dense = [&](const SparseLpRow& r) {
    std::vector<Quad> a(n + 1, 0);
    for (size_t k = 0; k < r.cols.size(); ++k) a[r.cols[k]] = r.coefs[k];
    return a;
  };
  for (const SparseLpRow& r : rows) {
    for (double side : {r.bounds.lo, r.bounds.hi}) {
      if (!std::isfinite(side)) continue;
      planes.push_back(dense(r));
      planes.back()[n] = side;
    }
  }
  for (int j = 0; j < n; ++j) {
    for (double side : {cols[j].lo, cols[j].hi}) {
      std::vector<Quad> a(n + 1, 0);
      a[j] = 1;
      a[n] = side;
      planes.push_back(a);
    }
  }
  const Quad tol = 1e-24;
  Quad best = 1e300;
  std::vector<int> pick(n);
  std::function<void(int, int)> choose = [&](int depth, int from) {
    if (depth == n) {
      std::vector<std::vector<Quad>> m;
      for (int p : pick) m.push_back(planes[p]);
      for (int col = 0; col < n; ++col) {  // Gaussian elimination with partial pivoting
        int piv = col;
        for (int r = col + 1; r < n; ++r)
          if ((m[r][col] < 0 ? -m[r][col] : m[r][col]) >
              (m[piv][col] < 0 ? -m[piv][col] : m[piv][col]))
            piv = r;
        if (m[piv][col] == 0) return;
        std::swap(m[col], m[piv]);
        for (int r = 0; r < n; ++r) {
          if (r == col) continue;
          const Quad f = m[r][col] / m[col][col];
          for (int k = col; k <= n; ++k) m[r][k] -= f * m[col][k];
        }
      }
      std::vector<Quad> z(n);
      for (int j = 0; j < n; ++j) z[j] = m[j][n] / m[j][j];
      for (int j = 0; j < n; ++j)
        if (z[j] < Quad(cols[j].lo) - tol || z[j] > Quad(cols[j].hi) + tol) return;
      for (const SparseLpRow& r : rows) {
        Quad a = 0;
        for (size_t k = 0; k < r.cols.size(); ++k) a += Quad(r.coefs[k]) * z[r.cols[k]];
        if ((std::isfinite(r.bounds.lo) && a < Quad(r.bounds.lo) - tol) ||
            (std::isfinite(r.bounds.hi) && a > Quad(r.bounds.hi) + tol))
          return;
      }
      Quad obj = 0;
      for (int j = 0; j < n; ++j) obj += Quad(c[j]) * z[j];
      if (obj < best) best = obj;
      return;
    }
    for (int p = from; p < static_cast<int>(planes.size()); ++p) {
      pick[depth] = p;
      choose(depth + 1, p + 1);
    }
  };
  choose(0, 0);
  return static_cast<double>(best);
}

// Random feasible LPs (2 or 3 columns): the safe bound from GLPK's duals, and from perturbed
// duals, never exceeds the brute-force optimum; with GLPK's duals it is close to it.
TEST(SafeBound, RandomLpsNeverExceedTheTrueOptimum) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  int close = 0;
  const int total = 400;
  for (int t = 0; t < total; ++t) {
    const int n = 2 + t % 2, m = 1 + t % 4;
    std::vector<Interval> cols(n);
    std::vector<double> z0(n), c(n);
    for (int j = 0; j < n; ++j) {
      const double a = 3 * u(rng), w = 0.1 + 2 * std::fabs(u(rng));
      cols[j] = {a, a + w};
      z0[j] = a + w * 0.5 * (1 + u(rng));
      c[j] = u(rng);
    }
    std::vector<SparseLpRow> rows;
    for (int i = 0; i < m; ++i) {
      SparseLpRow r;
      double az = 0;
      for (int j = 0; j < n; ++j) {
        r.cols.push_back(j);
        r.coefs.push_back(5 * u(rng));
        az += r.coefs.back() * z0[j];
      }
      const int kind = static_cast<int>(3 * (u(rng) + 1) / 2);
      const double slack = 1e-3 + std::fabs(u(rng));  // z0 stays feasible despite rounding of az
      r.bounds = kind == 0   ? Interval(az - slack, kInf)
                 : kind == 1 ? Interval(-kInf, az + slack)
                             : Interval(az - slack, az + slack);
      rows.push_back(r);
    }
    const double opt = BruteForceMinimum(rows, cols, c);
    GlpkLp g(rows, cols, c);
    ASSERT_EQ(g.Simplex(), GLP_OPT);
    const std::vector<double> y = g.Duals(m);
    std::vector<Interval> scratch;
    const double bound = SafeLowerBound(rows, cols, c, y, scratch);
    EXPECT_LE(bound, opt + 1e-20) << "LP " << t;
    if (bound >= opt - 1e-6) ++close;
    for (int k = 0; k < 5; ++k) {
      std::vector<double> bad = y;
      for (double& v : bad) v += 0.3 * u(rng);
      EXPECT_LE(SafeLowerBound(rows, cols, c, bad, scratch), opt + 1e-20) << "LP " << t;
    }
  }
  EXPECT_EQ(close, total);  // GLPK's duals are near-optimal, so the bound is tight
}

}  // namespace
}  // namespace cuik
