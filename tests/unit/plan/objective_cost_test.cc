// The T-RRT cost: a `.cuik` problem's [SEARCH] MIN expression, a world's avoid-limits terms.
#include <gtest/gtest.h>

#include "expr/cuik_parser.h"
#include "plan/objective_cost.h"
#include "plan_test_support.h"

namespace cuik::plan {
namespace {

TEST(ObjectiveCostTest, EvaluatesTheMinExpression) {
  const System s = ParseCuik("[SYSTEM VARS]\n x : [-2, 2]\n y : [-2, 2]\n[SYSTEM EQS]\n x^2 + y^2 = 1;\n"
                             "[SEARCH]\n MIN x^2 - 2*x*y + 3\n",
                             "min.cuik", Params{});
  ASSERT_TRUE(HasObjective(s));
  const CostFunction cost = ObjectiveCost(s);
  EXPECT_NEAR(cost(Eigen::Vector2d(0.6, 0.8)), 0.36 - 0.96 + 3, 1e-12);
  EXPECT_NEAR(cost(Eigen::Vector2d(0, 1)), 3, 1e-12);
  const System none = ParseCuik("[SYSTEM VARS]\n x : [-2, 2]\n[SYSTEM EQS]\n x^2 = 1;\n", "n.cuik", Params{});
  EXPECT_FALSE(HasObjective(none));
}

TEST(ObjectiveCostTest, AWorldsAvoidLimitsTermsOnTheSimplifiedSystem) {
  // welding_plan's carriage (range [-3, 3]) avoids its limits: cost (x / 3)^2, x = 1.3 at the
  // start and the goal.
  const auto w = testing::LoadWelding();
  ASSERT_TRUE(w->options.cost);
  EXPECT_NEAR(w->options.cost(w->query.start), (1.3 / 3) * (1.3 / 3), 1e-6);
  EXPECT_NEAR(w->options.cost(w->query.goal), (1.3 / 3) * (1.3 / 3), 1e-6);
}

}  // namespace
}  // namespace cuik::plan
