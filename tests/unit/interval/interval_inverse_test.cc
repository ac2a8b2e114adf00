// Soundness of the projections used by constraint propagation: for random x in a random interval
// X and y = f(x), Inverse*Into(enclosure of y, X) must contain x.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "interval/interval.h"

namespace cuik {
namespace {

constexpr double kPi = std::numbers::pi;

// A random interval containing x, sometimes with x on a bound or degenerate.
Interval RandomAround(std::mt19937& rng, double x, double max_scale) {
  std::uniform_real_distribution<double> u(0, 1);
  const double scale = max_scale * std::pow(10.0, -8.0 * u(rng));
  const double a = u(rng) < 0.2 ? 0.0 : scale * u(rng);
  const double b = u(rng) < 0.2 ? 0.0 : scale * u(rng);
  return {std::min(x, x - a), std::max(x, x + b)};
}

TEST(IntervalInverseTest, PowProjectionKeepsEveryPreimage) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3, 3);
  int narrowed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double x = u(rng);
    const int n = 1 + trial % 5;
    const Interval box = RandomAround(rng, x, 4.0);
    const Interval y = Pow(Interval(x), n);
    const Interval r = InversePowInto(y, n, box);
    ASSERT_TRUE(r.Contains(x)) << "x=" << x << " n=" << n << " X=" << box << " -> " << r;
    ASSERT_TRUE(box.Contains(r));
    if (r.Width() < 0.5 * box.Width()) ++narrowed;
  }
  EXPECT_GT(narrowed, 1000);
}

TEST(IntervalInverseTest, SinCosProjectionsKeepEveryPreimage) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-10, 10);
  int narrowed = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    // Half of the points sit on or next to a branch end k*pi/2, the hard case.
    double x = u(rng);
    if (trial % 2 == 0) x = std::round(x / (kPi / 2)) * (kPi / 2) + (trial % 4 == 0 ? 0.0 : 1e-10);
    const Interval box = RandomAround(rng, x, 4.0);
    const Interval ys = Sin(Interval(x));
    const Interval yc = Cos(Interval(x));
    const Interval rs = InverseSinInto(ys, box);
    const Interval rc = InverseCosInto(yc, box);
    ASSERT_TRUE(rs.Contains(x)) << "sin x=" << x << " X=" << box << " -> " << rs;
    ASSERT_TRUE(rc.Contains(x)) << "cos x=" << x << " X=" << box << " -> " << rc;
    if (rs.Width() < 0.5 * box.Width()) ++narrowed;
  }
  EXPECT_GT(narrowed, 1000);
}

TEST(IntervalInverseTest, ExpProjectionKeepsEveryPreimage) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int trial = 0; trial < 20000; ++trial) {
    const double x = u(rng);
    const Interval box = RandomAround(rng, x, 4.0);
    const Interval r = InverseExpInto(Exp(Interval(x)), box);
    ASSERT_TRUE(r.Contains(x)) << "x=" << x << " X=" << box << " -> " << r;
  }
}

TEST(IntervalInverseTest, ProjectionsOfImpossibleValuesAreEmpty) {
  EXPECT_TRUE(InversePowInto({-2, -1}, 2, {-5, 5}).IsEmpty());
  EXPECT_TRUE(InverseSinInto({1.5, 2}, {-1, 1}).IsEmpty());
  EXPECT_TRUE(InverseCosInto({-3, -2}, {0, 1}).IsEmpty());
  EXPECT_TRUE(InverseExpInto({-1, 0}, {-5, 5}).IsEmpty());   // exp(x) = 0 has no solution
  EXPECT_TRUE(InversePowInto({4, 4}, 2, {3, 5}).IsEmpty());  // x = ±2 lies outside [3, 5]
}

}  // namespace
}  // namespace cuik
