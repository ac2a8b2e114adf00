// `cuik plan --avoid-singularities` on the five-bar query of examples/fivebar_avoid: the margin is
// part of every planner's validity test, so every planned state keeps sigma_min >= S (checked with
// a measure built independently, and by the knee distance, which vanishes on the locus); a path
// known to cross the locus passes `cuik check` without --inputs and fails with them.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../cli/cli_support.h"
#include "fivebar_avoid_support.h"
#include "io/file_text.h"
#include "plan/path_format.h"
#include "plan/planner_registry.h"

namespace cuik::testing {
namespace {

constexpr double kMargin = 0.1;

double SmallestSigma(const singular::ForwardSingularityMeasure& m, const plan::Path& path) {
  double s = 1e300;
  for (const Eigen::VectorXd& x : path.points) s = std::min(s, m.SmallestSingularValue(x));
  return s;
}

// A measure independent of the planner's: other samples for its rows, inputs by variables.
std::unique_ptr<singular::ForwardSingularityMeasure> Independent(const AtlasProblem& p) {
  const std::vector<singular::MeasureInput> inputs = HipAngleInputs(p);
  return std::make_unique<singular::ForwardSingularityMeasure>(p.prepared.system, inputs, 1234);
}

TEST(AvoidPlanTest, EveryPlannerKeepsTheMarginOrFails) {
  const auto q = LoadAvoid();
  const AtlasProblem& p = *q->problem;
  const auto independent = Independent(p);
  plan::ConstrainedSpace avoiding = q->space;
  avoiding.valid = WithSingularMargin(avoiding.valid, q->measure, kMargin);
  plan::PlannerLimits limits = PlanningLimits(p.loaded.ready.params, 1);
  limits.max_seconds = 4;
  const plan::PlannerOptions options = PlanningOptions(p);
  int solved = 0;
  for (const std::string name : {"atlasrrt", "ccrrt", "cbirrt"}) {
    for (uint64_t seed = 1; seed <= 2; ++seed) {
      limits.seed = seed;
      const plan::PlanResult r = plan::MakePlanner(name)->Plan(avoiding, q->query, limits, options);
      std::cerr << fmt::format("{} seed {}: {}", name, seed, r.solved ? "solved" : "not solved");
      if (!r.solved) {
        std::cerr << "\n";
        continue;
      }
      ++solved;
      const double sigma = SmallestSigma(*independent, r.path);
      double knees = 1e300;
      for (const Eigen::VectorXd& x : r.path.points) knees = std::min(knees, KneeDistance(p, x));
      std::cerr << fmt::format(", {} points, smallest sigma_min {:.4g}, knee distance {:.4g}\n", r.path.points.size(),
                               sigma, knees);
      EXPECT_GE(sigma, kMargin) << name << " seed " << seed;
      EXPECT_GT(knees, 0.05) << name << " seed " << seed;
      EXPECT_LE((r.path.points.front() - q->query.start).norm(), 1e-12);
      EXPECT_LE((r.path.points.back() - q->query.goal).norm(), 1e-12);
      for (size_t i = 1; i < r.path.points.size(); ++i)
        ASSERT_LE((r.path.points[i] - r.path.points[i - 1]).norm(), 3 * avoiding.delta) << name << " step " << i;
    }
  }
  EXPECT_GE(solved, 1) << "no planner found a path keeping the margin";
}

TEST(AvoidPlanTest, UnconstrainedPlansComeCloseToTheLocus) {
  // Not a requirement of the planner, a property of the query: without the margin, paths pass
  // close to where the knees meet (the foot swings round cheaply there).
  const auto q = LoadAvoid();
  plan::PlannerLimits limits = PlanningLimits(q->problem->loaded.ready.params, 1);
  limits.max_seconds = 4;
  double lowest = 1e300;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    limits.seed = seed;
    const plan::PlanResult r = plan::MakePlanner("atlasrrt")->Plan(q->space, q->query, limits, PlanningOptions(*q->problem));
    if (!r.solved) continue;
    const double sigma = SmallestSigma(*q->measure, r.path);
    std::cerr << fmt::format("unconstrained seed {}: smallest sigma_min {:.4g}\n", seed, sigma);
    lowest = std::min(lowest, sigma);
  }
  EXPECT_LT(lowest, kMargin);
}

// Hip angles on a straight line through the point where the knees meet, the foot moving
// continuously (it stays on the same side of the fixed line direction, so the assembly mode
// flips as K2 - K1 turns over): a valid path that crosses the locus.
plan::Path CrossingPath(const AtlasProblem& p) {
  plan::Path path;
  Eigen::Vector2d foot(0, -1e9);
  for (int i = 0; i <= 300; ++i) {
    const double e = -0.3 + 0.6 * (i + 0.5) / 301.0;
    const double t1 = BranchT1() + e, t2 = BranchT2() - e;
    const Eigen::Vector2d k1(-kHip + std::cos(t1), std::sin(t1)), k2(kHip + std::cos(t2), std::sin(t2));
    const Eigen::Vector2d d = k2 - k1, mid = (k1 + k2) / 2;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized() * std::sqrt(kShin * kShin - d.squaredNorm() / 4);
    const Eigen::Vector2d a = mid + n, b = mid - n;
    foot = i == 0 ? a : ((a - foot).norm() < (b - foot).norm() ? a : b);
    path.points.push_back(PointOf(p, t1, t2, foot));
  }
  return path;
}

class AvoidCliTest : public CliTest {
 protected:
  std::string Copy() {
    for (const char* ext : {".world", ".param", ".joints"})
      fs::copy_file(kAvoidBase + ext, dir_ / (std::string("fivebar_avoid") + ext));
    return (dir_ / "fivebar_avoid").string();
  }
};

TEST_F(AvoidCliTest, CheckRejectsAPathAcrossTheLocus) {
  const std::string base = Copy();
  const auto q = LoadAvoid();
  const plan::Path path = CrossingPath(*q->problem);
  double knees = 1e300;
  for (const Eigen::VectorXd& x : path.points) knees = std::min(knees, KneeDistance(*q->problem, x));
  ASSERT_LT(knees, 0.01);
  const std::string file = base + "_cross_path.sol";
  WriteTextFileAtomically(file, plan::PathFileText(PathRows(*q->problem, path)));
  const CommandRun plain = Cuik("check " + base + " " + file);
  EXPECT_EQ(plain.exit_code, 0) << "the crossing path is otherwise valid:\n" << plain.output;
  const CommandRun checked =
      Cuik(fmt::format("check {} {} --inputs thigh1.rz,thigh2.rz --singular-margin {}", base, file, kMargin));
  EXPECT_EQ(checked.exit_code, 1) << checked.output;
  EXPECT_NE(checked.output.find("NEAR SINGULAR"), std::string::npos) << checked.output;
  EXPECT_NE(checked.output.find("smallest sigma_min"), std::string::npos) << checked.output;
}

TEST_F(AvoidCliTest, PlannedPathPassesTheCheckWithTheMargin) {
  const std::string base = Copy();
  const std::string margin = fmt::format("--inputs thigh1.rz,thigh2.rz --singular-margin {}", kMargin);
  const CommandRun plan = Cuik("plan " + base + " --seed 1 --avoid-singularities " + margin);
  ASSERT_TRUE(plan.exit_code == 0 || plan.exit_code == 1) << plan.output;
  EXPECT_NE(plan.output.find("forward singularities avoided"), std::string::npos) << plan.output;
  if (plan.exit_code == 1) {
    EXPECT_NE(plan.output.find("NOT SOLVED"), std::string::npos) << plan.output;
    return;
  }
  const CommandRun check = Cuik("check " + base + " " + base + "_path.sol " + margin);
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("0 failing"), std::string::npos) << check.output;
  // A start inside the margin is refused as such.
  const CommandRun tight = Cuik("plan " + base + " --avoid-singularities --inputs thigh1.rz,thigh2.rz --singular-margin 50");
  EXPECT_EQ(tight.exit_code, 2) << tight.output;
  EXPECT_NE(tight.output.find("within the singularity margin"), std::string::npos) << tight.output;
}

}  // namespace
}  // namespace cuik::testing
