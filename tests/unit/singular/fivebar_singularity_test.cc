// The five-bar leg's singularity curves (examples/fivebar_sing): at every box centre the right
// Jacobian block is nearly rank-deficient (and exactly so after Newton on the extended system),
// far more than at regular configurations; and the boxes match the geometry: forward
// singularities have the two shins aligned, inverse ones a thigh and its shin aligned (the foot
// at 1.6 +- 1 from that hip).
#include <gtest/gtest.h>

#include <cmath>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "numeric/jacobian.h"
#include "numeric/newton.h"
#include "singular/regular_rows.h"
#include "singular/singular_problem.h"
#include "singular_support.h"

namespace cuik::singular {
namespace {

const std::string kWorld = std::string(CUIK_SOURCE_DIR) + "/examples/fivebar_sing/fivebar_sing.world";
constexpr double kHip = 0.2, kThigh = 1.0, kShin = 1.6;

struct Solved {
  SingularProblem problem;
  SingularRun run;
};

// n_solutions > 0 stops the search after that many boxes (every box is still checked).
Solved Solve(SingularityKind kind, double sigma, int n_solutions, int threads) {
  ProblemRequest request;
  request.problem = kWorld;
  request.overrides = {"SIGMA=" + std::to_string(sigma), "N_SOLUTIONS=" + std::to_string(n_solutions)};
  std::string base;
  const ProblemTexts texts = WorldParamTexts(request, &base);
  const Params params = ParamsFromTexts(texts);
  auto world = LoadWorldProblem(kWorld, params, Representation::kFlinks);
  Solved s;
  s.problem = SingularityProblem(*world->mechanism, params, {"thigh1.rz", "thigh2.rz"},
                                 {"shin1@1.6:0:0.x", "shin1@1.6:0:0.y"}, kind);
  SingularSolveOptions options;
  options.threads = threads;
  s.run = SolveSingular(s.problem, texts, "fivebar_sing_test.cuik", "singularities", options);
  return s;
}

// A solved box centre in the extension system's indexing.
std::vector<double> CentreOf(const Solved& s, const SolutionBox& box) {
  const ReadyProblem& ready = s.run.problem.ready;
  const std::vector<double> centre = ready.prepared.map.ToOriginal(Center(box.box));
  std::vector<double> point(s.problem.extension.system.variables.size());
  for (size_t v = 0; v < point.size(); ++v)
    point[v] = centre[ready.original.FindVariable(s.problem.extension.system.variables[v].name)];
  return point;
}

// The same Jacobian block's smallest singular value at random regular configurations (the
// kinematic equations alone), for scale: the median of several.
double RegularScale(const JacobianExtension& ext) {
  System kinematic = ext.system;
  kinematic.equations.resize(ext.base_equations);
  const auto samples = SampleSolutions(kinematic, 15, 11);
  EXPECT_GE(samples.size(), 9u);
  std::vector<double> values;
  for (auto p : samples) {
    p.resize(ext.system.variables.size(), 0.0);
    values.push_back(SmallestSingularValue(ext, p));
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

void CheckRankDeficiency(const Solved& s, double sigma) {
  const JacobianExtension& ext = s.problem.extension;
  ASSERT_FALSE(s.run.result.solutions.empty());
  const double regular = RegularScale(ext);
  Box domain;
  for (const Variable& v : ext.system.variables) domain.push_back(v.range);
  double worst_centre = 0, worst_refined = 0;
  for (const SolutionBox& box : s.run.result.solutions) {
    const std::vector<double> centre = CentreOf(s, box);
    worst_centre = std::max(worst_centre, SmallestSingularValue(ext, centre));
    const NewtonResult refined = RefineWithNewton(ext.system, centre, domain, 1e-12, 40);
    if (refined.status == NewtonStatus::kConvergedInBox)
      worst_refined = std::max(worst_refined, SmallestSingularValue(ext, refined.point));
  }
  std::cerr << "smallest singular value: worst box centre " << worst_centre << ", after Newton "
            << worst_refined << ", median regular configuration " << regular << "\n";
  EXPECT_LT(worst_centre, sigma / 10);
  EXPECT_LT(worst_refined, 1e-8);
  EXPECT_GT(regular, sigma) << "the bound does not separate singular from regular configurations";
}

TEST(FivebarSingularityTest, ForwardSingularitiesAlignTheShins) {
  constexpr double kSigma = 0.2;
  const Solved s = Solve(SingularityKind::kForward, kSigma, 0, 2);
  ASSERT_GT(s.run.projected.size(), 50u);
  for (const Box& b : s.run.projected) {
    const double t1 = b[0].Mid(), t2 = b[1].Mid(), x = b[2].Mid(), y = b[3].Mid();
    const double k1x = -kHip + kThigh * std::cos(t1), k1y = kThigh * std::sin(t1);
    const double k2x = kHip + kThigh * std::cos(t2), k2y = kThigh * std::sin(t2);
    EXPECT_LT(std::abs((k1x - x) * (k2y - y) - (k1y - y) * (k2x - x)), 0.05);
  }
  CheckRankDeficiency(s, kSigma);
}

TEST(FivebarSingularityTest, InverseSingularitiesAlignAThighAndItsShin) {
  // The inverse set is slower to isolate: the search stops after 100 boxes (one thread; with
  // more, boxes in flight may add a few), all checked.
  constexpr double kSigma = 0.2;
  const Solved s = Solve(SingularityKind::kInverse, kSigma, 100, 1);
  ASSERT_GE(s.run.projected.size(), 100u);
  for (const Box& b : s.run.projected) {
    const double x = b[2].Mid(), y = b[3].Mid();
    double off = 1e300;
    for (double hip : {-kHip, kHip})
      for (double r : {kShin - kThigh, kShin + kThigh}) off = std::min(off, std::abs(std::hypot(x - hip, y) - r));
    EXPECT_LT(off, 0.1);
  }
  CheckRankDeficiency(s, kSigma);
}

}  // namespace
}  // namespace cuik::singular
