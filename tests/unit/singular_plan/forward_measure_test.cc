// The forward-singularity measure (singular/forward_measure.h) on the five-bar leg: it vanishes
// where `cuik singularities --kind forward` puts the locus (its solved boxes, refined by Newton
// on that problem's own equations, mapped to the planner's variables) and where the knees
// coincide (the analytic locus), and is far from zero elsewhere; bad splits are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "diag/diagnostic.h"
#include "fivebar_avoid_support.h"
#include "numeric/newton.h"
#include "singular/regular_rows.h"
#include "singular/singular_problem.h"

namespace cuik::testing {
namespace {

TEST(ForwardMeasureTest, VanishesOnTheLocusThatCuikSingularitiesSolves) {
  const auto q = LoadAvoid();
  const AtlasProblem& p = *q->problem;
  // The forward problem of `cuik singularities` for the same hips (its own system: FLINKS with
  // the limits re-encoded, the angles as variables), stopped after 30 boxes.
  ProblemRequest request;
  request.problem = kAvoidBase + ".world";
  request.overrides = {"SIGMA=0.2", "N_SOLUTIONS=30"};
  std::string base;
  const ProblemTexts texts = WorldParamTexts(request, &base);
  const Params params = ParamsFromTexts(texts);
  auto world = LoadWorldProblem(request.problem, params, Representation::kFlinks);
  const singular::SingularProblem problem = singular::SingularityProblem(
      *world->mechanism, params, kHipInputs, {"shin1@1.6:0:0.x", "shin1@1.6:0:0.y"}, singular::SingularityKind::kForward);
  SingularSolveOptions options;
  const SingularRun run = SolveSingular(problem, texts, "fivebar_avoid_fsing.cuik", "forward", options);
  ASSERT_GE(run.result.solutions.size(), 20u);
  const System& ext = problem.extension.system;
  Box domain;
  for (const Variable& v : ext.variables) domain.push_back(v.range);
  int refined = 0;
  double worst = 0;
  for (const SolutionBox& box : run.result.solutions) {
    const std::vector<double> centre = run.problem.ready.prepared.map.ToOriginal(Center(box.box));
    std::vector<double> point(ext.variables.size());
    for (size_t v = 0; v < point.size(); ++v) point[v] = centre[run.problem.ready.original.FindVariable(ext.variables[v].name)];
    const NewtonResult r = RefineWithNewton(ext, point, domain, 1e-12, 40);
    if (r.status != NewtonStatus::kConvergedInBox) continue;
    ++refined;
    Eigen::VectorXd x(p.prepared.system.variables.size());
    for (int v = 0; v < x.size(); ++v) {
      const int id = ext.FindVariable(p.prepared.system.variables[v].name);
      ASSERT_GE(id, 0) << p.prepared.system.variables[v].name;
      x(v) = r.point[id];
    }
    worst = std::max(worst, q->measure->SmallestSingularValue(x));
    EXPECT_LT(KneeDistance(p, x), 1e-6);
  }
  ASSERT_GE(refined, 10);
  EXPECT_LT(worst, 1e-7);
}

TEST(ForwardMeasureTest, ZeroExactlyWhereTheKneesCoincide) {
  const auto q = LoadAvoid();
  const AtlasProblem& p = *q->problem;
  const double t1 = BranchT1(), t2 = BranchT2();
  const Eigen::Vector2d knee(-kHip + std::cos(t1), std::sin(t1));
  for (double phi = -3.0; phi < 3.1; phi += 0.5) {
    const Eigen::VectorXd x = PointOf(p, t1, t2, knee + kShin * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
    EXPECT_LT(q->measure->SmallestSingularValue(x), 1e-9) << "foot angle " << phi;
  }
  // Random configurations: the measure is small only where the knees are close, and grows with
  // their distance (sigma_min / d between fixed bounds over the whole surface).
  const auto samples = singular::SampleSolutions(p.prepared.system, 60, 5);
  ASSERT_GE(samples.size(), 40u);
  double lo = 1e300, hi = 0;
  for (const auto& s : samples) {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
    const double ratio = q->measure->SmallestSingularValue(x) / KneeDistance(p, x);
    lo = std::min(lo, ratio), hi = std::max(hi, ratio);
  }
  std::cerr << "sigma_min / knee distance over " << samples.size() << " samples: [" << lo << ", " << hi << "]\n";
  EXPECT_GT(lo, 0.01);
  EXPECT_LT(hi, 100 * lo);
}

TEST(ForwardMeasureTest, RefusesSplitsWithoutASquareBlockAndUnknownInputs) {
  const auto q = LoadAvoid();
  EXPECT_THROW(MakeForwardMeasure(*q->problem, {"thigh1.rz"}), InputError);
  EXPECT_THROW(MakeForwardMeasure(*q->problem, {"thigh1.rz", "thigh1.rz"}), InputError);
  EXPECT_THROW(MakeForwardMeasure(*q->problem, {"thigh1.rz", "nothing_here"}), InputError);
  EXPECT_THROW(MakeForwardMeasure(*q->problem, {"ground.rz", "thigh2.rz"}), InputError);
  // Variables work as inputs too: the same locus (plus where a chosen coordinate is extremal).
  const auto by_variables = MakeForwardMeasure(*q->problem, {"thigh1_v_y", "thigh2_v_y"});
  const double t1 = BranchT1(), t2 = BranchT2();
  const Eigen::Vector2d knee(-kHip + std::cos(t1), std::sin(t1));
  EXPECT_LT(by_variables->SmallestSingularValue(PointOf(*q->problem, t1, t2, knee + Eigen::Vector2d(0, kShin))), 1e-9);
  EXPECT_GT(by_variables->SmallestSingularValue(q->query.start), 1e-3);
}

}  // namespace
}  // namespace cuik::testing
