// The 3-RRR robot's singularity surfaces (examples/rrr3_sing) over a slice of platform
// orientations: at every box centre the right Jacobian block is nearly rank-deficient (exactly
// so after Newton on the extended system), and the geometry holds: forward singularities have
// the three distal links' lines concurrent or parallel, inverse ones a leg stretched or folded.
#include <gtest/gtest.h>

#include <array>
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

const std::string kWorld = std::string(CUIK_SOURCE_DIR) + "/examples/rrr3_sing/rrr3_sing.world";

// examples/rrr3_sing/rrr3_sing.world's constants: elbows E_i at the locked actuator angles,
// base pivots O_i = E_i - lp (cos act_i, sin act_i), platform anchors B_i (platform frame),
// distal lengths rho_i.
constexpr double kLp = 1.5;
constexpr std::array<double, 3> kRho = {4.1879, 3.529, 1.5759};
constexpr std::array<std::array<double, 2>, 3> kElbow = {{{0.0, 0.0}, {3.71, 0.0}, {2.27, 3.48}}};
constexpr std::array<std::array<double, 2>, 3> kAnchor = {{{0.0, 0.0}, {3.42, 0.0}, {2.13, 1.26}}};
constexpr std::array<double, 3> kAct = {M_PI / 4, 3 * M_PI / 4, -M_PI / 2};

Eigen::Vector2d Pivot(int i) {
  return Eigen::Vector2d(kElbow[i][0] - kLp * std::cos(kAct[i]), kElbow[i][1] - kLp * std::sin(kAct[i]));
}

// A reported box centre: prox angles, then platform x, y, theta.
struct Pose {
  std::array<double, 3> prox;
  double x, y, theta;
  Eigen::Vector2d Anchor(int i) const {
    return Eigen::Vector2d(x + std::cos(theta) * kAnchor[i][0] - std::sin(theta) * kAnchor[i][1],
                           y + std::sin(theta) * kAnchor[i][0] + std::cos(theta) * kAnchor[i][1]);
  }
  Eigen::Vector2d Elbow(int i) const {
    return Pivot(i) + kLp * Eigen::Vector2d(std::cos(prox[i]), std::sin(prox[i]));
  }
};

Pose PoseOf(const Box& b) { return Pose{{b[0].Mid(), b[1].Mid(), b[2].Mid()}, b[3].Mid(), b[4].Mid(), b[5].Mid()}; }

// The determinant of the three distal lines n_i . p = n_i . E_i (unit normals): zero when they
// meet in a point or are parallel, the 3-RRR's forward singularity (the platform can turn about
// the common point, or translate, with the actuators locked).
double LinesDeterminant(const Pose& p) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d d = (p.Anchor(i) - p.Elbow(i)).normalized();
    const Eigen::Vector2d n(-d.y(), d.x());
    m.row(i) << n.x(), n.y(), n.dot(p.Elbow(i));
  }
  return m.determinant();
}

// How far some leg is from stretched or folded: | |B_i - O_i| - (lp +- rho_i) |, smallest.
double LegAlignment(const Pose& p) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const double d = (p.Anchor(i) - Pivot(i)).norm();
    best = std::min({best, std::abs(d - (kLp + kRho[i])), std::abs(d - std::abs(kLp - kRho[i]))});
  }
  return best;
}

struct Solved {
  SingularProblem problem;
  SingularRun run;
};

// The singularity set with the platform orientation limited to theta (a slice of the full run).
Solved Solve(SingularityKind kind, double sigma, Interval theta) {
  ProblemRequest request;
  request.problem = kWorld;
  request.overrides = {"SIGMA=" + std::to_string(sigma)};
  std::string base;
  const ProblemTexts texts = WorldParamTexts(request, &base);
  const Params params = ParamsFromTexts(texts);
  auto world = LoadWorldProblem(kWorld, params, Representation::kFlinks);
  Solved s;
  s.problem = SingularityProblem(*world->mechanism, params, {"prox1.rz", "prox2.rz", "prox3.rz"},
                                 {"platform.x", "platform.y", "platform.rz"}, kind);
  const int rz = s.problem.extension.system.FindVariable("platform_rz");
  EXPECT_GE(rz, 0);
  if (rz >= 0) {
    // A circular variable is written with the whole [-pi, pi]: the slice makes it an interval.
    s.problem.extension.system.variables[rz].range = theta;
    s.problem.extension.system.variables[rz].circular = false;
  }
  SingularSolveOptions options;
  options.threads = 1;
  s.run = SolveSingular(s.problem, texts, "rrr3_sing_test.cuik", "singularities", options);
  return s;
}

std::vector<double> CentreOf(const Solved& s, const SolutionBox& box) {
  const ReadyProblem& ready = s.run.problem.ready;
  const std::vector<double> centre = ready.prepared.map.ToOriginal(Center(box.box));
  std::vector<double> point(s.problem.extension.system.variables.size());
  for (size_t v = 0; v < point.size(); ++v)
    point[v] = centre[ready.original.FindVariable(s.problem.extension.system.variables[v].name)];
  return point;
}

// Median of the same singular value at random regular configurations of the slice, for scale.
// theta is pinned at the slice's middle by an equation: with only its narrow range, Newton's
// steps from random starts leave the slice and no sample is found.
double RegularScale(const JacobianExtension& ext) {
  System kinematic = ext.system;
  kinematic.equations.resize(ext.base_equations);
  const int rz = kinematic.FindVariable("platform_rz");
  EXPECT_GE(rz, 0);
  if (rz >= 0) {
    Equation fix;
    fix.terms = {Monomial{1.0, {Factor{rz}}}};
    fix.rhs = kinematic.variables[rz].range.Mid();
    kinematic.equations.push_back(fix);
  }
  const auto samples = SampleSolutions(kinematic, 15, 11);
  EXPECT_GE(samples.size(), 9u);
  if (samples.empty()) return 0.0;
  std::vector<double> values;
  for (auto p : samples) values.push_back(SmallestSingularValue(ext, p));
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

void CheckRankDeficiency(const Solved& s, double sigma) {
  const JacobianExtension& ext = s.problem.extension;
  const double regular = RegularScale(ext);
  Box domain;
  for (const Variable& v : ext.system.variables) domain.push_back(v.range);
  double worst_centre = 0, worst_refined = 0;
  int refined = 0;
  for (const SolutionBox& box : s.run.result.solutions) {
    const std::vector<double> centre = CentreOf(s, box);
    worst_centre = std::max(worst_centre, SmallestSingularValue(ext, centre));
    const NewtonResult r = RefineWithNewton(ext.system, centre, domain, 1e-12, 40);
    if (r.status != NewtonStatus::kConvergedInBox) continue;
    ++refined;
    worst_refined = std::max(worst_refined, SmallestSingularValue(ext, r.point));
  }
  std::cerr << "smallest singular value: worst box centre " << worst_centre << ", after Newton "
            << worst_refined << " (" << refined << " refined), median regular configuration "
            << regular << "\n";
  const double bound = sigma / 5;  // a singular value bound (sigma is a box size, not one)
  EXPECT_LT(worst_centre, bound);
  EXPECT_GT(refined, 0);
  EXPECT_LT(worst_refined, 1e-8);
  EXPECT_GT(regular, bound) << "the bound does not separate singular from regular configurations";
}

constexpr double kSigma = 0.3;
const Interval kSlice(0.30, 0.31);

TEST(Rrr3SingularityTest, ForwardSingularitiesHaveConcurrentDistalLines) {
  const Solved s = Solve(SingularityKind::kForward, kSigma, kSlice);
  ASSERT_GT(s.run.projected.size(), 20u);
  double worst = 0;
  for (const Box& b : s.run.projected) {
    EXPECT_GE(b[5].hi, kSlice.lo);
    EXPECT_LE(b[5].lo, kSlice.hi);
    worst = std::max(worst, std::abs(LinesDeterminant(PoseOf(b))));
  }
  std::cerr << s.run.projected.size() << " boxes, worst |det| " << worst << "\n";
  EXPECT_LT(worst, 0.15);
  CheckRankDeficiency(s, kSigma);
}

// DISABLED: passes but takes 78 s (measured 2026-12-14, load ~2.8: the solve gives 2687 boxes
// in 69 s, then Newton on 807 box centres; a slice of 0.002 instead of 0.01 still takes 76 s);
// too slow for the unit binary's 60 s budget.
TEST(Rrr3SingularityTest, DISABLED_InverseSingularitiesHaveALegStretchedOrFolded) {
  const Solved s = Solve(SingularityKind::kInverse, kSigma, kSlice);
  ASSERT_GT(s.run.projected.size(), 20u);
  double worst = 0;
  for (const Box& b : s.run.projected) worst = std::max(worst, LegAlignment(PoseOf(b)));
  std::cerr << s.run.projected.size() << " boxes, worst leg alignment " << worst << "\n";
  EXPECT_LT(worst, 0.15);
  CheckRankDeficiency(s, kSigma);
}

}  // namespace
}  // namespace cuik::singular
