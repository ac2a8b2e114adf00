#include "system/derivatives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cuik {
namespace {

// 1.5 * x^2 * sin(x) * cos(y)^2 * y * exp(x): every factor kind a variable can carry twice.
Monomial Mixed() {
  Monomial m{1.5,
             {{0, FactorKind::kPower, 2}, {0, FactorKind::kSin, 1}, {1, FactorKind::kCos, 2},
              {1, FactorKind::kPower, 1}, {0, FactorKind::kExp, 1}}};
  m.Canonicalize();
  return m;
}

double Value(const Monomial& m, double x, double y) {
  Equation e;
  e.terms = {m};
  return EvaluateLhs(e, std::vector<double>{x, y});
}

TEST(DerivativesTest, MatchCentralDifferences) {
  const Monomial m = Mixed();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const double h = 1e-5;
  for (int t = 0; t < 200; ++t) {
    const double x = u(rng), y = u(rng);
    const Box point{Interval(x), Interval(y)};
    const double dx = (Value(m, x + h, y) - Value(m, x - h, y)) / (2 * h);
    const double dy = (Value(m, x, y + h) - Value(m, x, y - h)) / (2 * h);
    EXPECT_NEAR(Derivative(m, 0, point).Mid(), dx, 1e-6 * (1 + std::fabs(dx)));
    EXPECT_NEAR(Derivative(m, 1, point).Mid(), dy, 1e-6 * (1 + std::fabs(dy)));
    const double dxx = (Value(m, x + h, y) - 2 * Value(m, x, y) + Value(m, x - h, y)) / (h * h);
    const double dxy = (Value(m, x + h, y + h) - Value(m, x + h, y - h) - Value(m, x - h, y + h) +
                        Value(m, x - h, y - h)) / (4 * h * h);
    EXPECT_NEAR(SecondDerivative(m, 0, 0, point).Mid(), dxx, 1e-3 * (1 + std::fabs(dxx)));
    EXPECT_NEAR(SecondDerivative(m, 0, 1, point).Mid(), dxy, 1e-3 * (1 + std::fabs(dxy)));
    EXPECT_NEAR(SecondDerivative(m, 1, 0, point).Mid(), dxy, 1e-3 * (1 + std::fabs(dxy)));
  }
}

TEST(DerivativesTest, IntervalEnclosesPointDerivatives) {
  const Monomial m = Mixed();
  const Box box{{-0.5, 0.7}, {0.2, 1.1}};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> t(0, 1);
  const Interval gx = Derivative(m, 0, box);
  for (int i = 0; i < 1000; ++i) {
    const Box p{Interval(-0.5 + 1.2 * t(rng)), Interval(0.2 + 0.9 * t(rng))};
    EXPECT_TRUE(gx.Contains(Derivative(m, 0, p).Mid()));
  }
}

}  // namespace
}  // namespace cuik
