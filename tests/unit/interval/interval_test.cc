#include "interval/interval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace cuik {
namespace {

TEST(IntervalTest, SumContainsExactDecimalResult) {
  // 0.1 + 0.2 is not 0.3 in floating point; the enclosure must contain both candidates.
  const Interval s = Interval(0.1) + Interval(0.2);
  EXPECT_LE(s.lo, 0.3);
  EXPECT_GE(s.hi, 0.3);
  EXPECT_LT(s.lo, s.hi);
}

TEST(IntervalTest, SquareOfSpanningIntervalStartsAtZero) {
  const Interval s = Sqr({-2.0, 1.0});
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_GE(s.hi, 4.0);
  EXPECT_LE(s.hi, 4.0 + 1e-12);
}

TEST(IntervalTest, ProductUsesAllCorners) {
  const Interval p = Interval(-1.0, 2.0) * Interval(-3.0, 0.5);
  EXPECT_LE(p.lo, -6.0);
  EXPECT_GE(p.hi, 3.0);
}

TEST(IntervalTest, DivisionByZeroSpanningIsEntire) {
  const Interval q = Interval(1.0, 2.0) / Interval(-1.0, 1.0);
  EXPECT_TRUE(std::isinf(q.lo) && std::isinf(q.hi));
}

TEST(IntervalTest, SinCosReachExtremaInside) {
  const Interval s = Sin({1.0, 2.0});  // contains pi/2
  EXPECT_EQ(s.hi, 1.0);
  EXPECT_LE(s.lo, std::sin(1.0));
  const Interval c = Cos({3.0, 3.5});  // contains pi
  EXPECT_EQ(c.lo, -1.0);
}

// Property: for random intervals and random points inside them, every operation's enclosure holds
// the point result (computed in long double as a reference).
TEST(IntervalTest, RandomPointsStayInsideEnclosures) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-5.0, 5.0), t(0.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    double a = u(rng), b = u(rng), c = u(rng), d = u(rng);
    Interval x{std::min(a, b), std::max(a, b)}, y{std::min(c, d), std::max(c, d)};
    const double px = x.lo + t(rng) * (x.hi - x.lo);
    const double py = y.lo + t(rng) * (y.hi - y.lo);
    const long double lx = px, ly = py;
    EXPECT_TRUE((x + y).Contains(static_cast<double>(lx + ly)) || (x + y).Contains(px + py));
    EXPECT_LE((x * y).lo, lx * ly);
    EXPECT_GE((x * y).hi, lx * ly);
    EXPECT_LE(Sqr(x).lo, lx * lx);
    EXPECT_GE(Pow(x, 3).hi, lx * lx * lx);
    EXPECT_LE(Pow(x, 3).lo, lx * lx * lx);
    EXPECT_LE(Sin(x).lo, std::sin(lx));
    EXPECT_GE(Sin(x).hi, std::sin(lx));
    EXPECT_LE(Cos(x).lo, std::cos(lx));
    EXPECT_GE(Cos(x).hi, std::cos(lx));
    EXPECT_LE(Exp(x).lo, std::exp(lx));
    EXPECT_GE(Exp(x).hi, std::exp(lx));
    if (y.lo > 0 || y.hi < 0) {
      EXPECT_LE((x / y).lo, lx / ly);
      EXPECT_GE((x / y).hi, lx / ly);
    }
  }
}

TEST(IntervalTest, InverseProjectionsKeepPreimages) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), t(0.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    double a = u(rng), b = u(rng);
    Interval x{std::min(a, b), std::max(a, b)};
    const double px = x.lo + t(rng) * (x.hi - x.lo);
    // The enclosure of the point's image must project back onto the point.
    const Interval p(px);
    EXPECT_TRUE(InverseSinInto(Sin(p), x).Contains(px)) << x << " " << px;
    EXPECT_TRUE(InverseCosInto(Cos(p), x).Contains(px)) << x << " " << px;
    EXPECT_TRUE(InversePowInto(Sqr(p), 2, x).Contains(px)) << x << " " << px;
    EXPECT_TRUE(InversePowInto(Pow(p, 3), 3, x).Contains(px)) << x << " " << px;
    EXPECT_TRUE(InverseExpInto(Exp(p), x).Contains(px)) << x << " " << px;
  }
}

}  // namespace
}  // namespace cuik
