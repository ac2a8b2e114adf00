// The planar parallel platform's translational workspace (examples/planar_parallel_ws) over a
// strip of end-effector x, checked against an independent computation (planar_parallel_geometry.h):
// where a grid of reachability (a sweep over the platform orientation) changes, some box is near;
// every analytic critical point (a leg at a limit, stationary, or two legs at limits) is in a
// box; every box centre is near an analytic critical point, near a change of reachability or
// else (an interior barrier) where the Jacobian of the differentiated rows is nearly singular.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "planar_parallel_geometry.h"
#include "singular/regular_rows.h"
#include "singular/singular_problem.h"
#include "singular_support.h"

namespace cuik::singular {
namespace {

namespace pp = planar_parallel;

const std::string kWorld =
    std::string(CUIK_SOURCE_DIR) + "/examples/planar_parallel_ws/planar_parallel_ws.world";
constexpr double kSigma = 0.1;        // the example's SIGMA
const Interval kStrip(1.0, 1.2);  // end-effector x solved over (the whole set takes minutes)
constexpr double kGrid = 0.025;       // reachability grid spacing
constexpr int kSweep = 3600;          // platform directions per reachability test

// Distance from p to the nearest projected box (x, z), 0 inside one.
double DistanceToBoxes(const Eigen::Vector2d& p, const std::vector<Box>& boxes, int x, int z) {
  double best = 1e300;
  for (const Box& b : boxes) {
    const double dx = std::max({b[x].lo - p.x(), 0.0, p.x() - b[x].hi});
    const double dz = std::max({b[z].lo - p.y(), 0.0, p.y() - b[z].hi});
    best = std::min(best, std::hypot(dx, dz));
  }
  return best;
}

double DistanceToPoints(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& points) {
  double best = 1e300;
  for (const Eigen::Vector2d& q : points) best = std::min(best, (p - q).norm());
  return best;
}

class PlanarParallelWorkspaceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ProblemRequest request;
    request.problem = kWorld;
    std::string base;
    const ProblemTexts texts = WorldParamTexts(request, &base);
    const Params params = ParamsFromTexts(texts);
    auto world = LoadWorldProblem(kWorld, params, Representation::kFlinks);
    problem_ = new SingularProblem(
        WorkspaceProblem(*world->mechanism, params, "end_effector", Eigen::Vector3d::Zero()));
    full_ = new System(problem_->extension.system);
    const int rx = problem_->extension.system.FindVariable("end_effector_r_x");
    ASSERT_GE(rx, 0);
    problem_->extension.system.variables[rx].range = kStrip;
    SingularSolveOptions options;
    options.threads = 1;
    run_ = new SingularRun(
        SolveSingular(*problem_, texts, "planar_parallel_ws_test.cuik", "workspace", options));
    const auto names = run_->coordinates;
    x_ = static_cast<int>(std::find(names.begin(), names.end(), "end_effector_r_x") - names.begin());
    z_ = static_cast<int>(std::find(names.begin(), names.end(), "end_effector_r_z") - names.begin());
    ASSERT_LT(z_, static_cast<int>(names.size()));
    // Reachability changes along grid edges inside the strip, by their midpoints.
    changes_ = new std::vector<Eigen::Vector2d>;
    const int nx = static_cast<int>(std::round(kStrip.Width() / kGrid)), nz = static_cast<int>(6.0 / kGrid);
    std::vector<std::vector<char>> reach(nx + 1, std::vector<char>(nz + 1));
    auto at = [&](int i, int k) { return Eigen::Vector2d(kStrip.lo + i * kGrid, -3.0 + k * kGrid); };
    for (int i = 0; i <= nx; ++i)
      for (int k = 0; k <= nz; ++k) reach[i][k] = pp::Reachable(at(i, k), kSweep);
    for (int i = 0; i <= nx; ++i)
      for (int k = 0; k <= nz; ++k) {
        if (i < nx && reach[i][k] != reach[i + 1][k]) changes_->push_back((at(i, k) + at(i + 1, k)) / 2);
        if (k < nz && reach[i][k] != reach[i][k + 1]) changes_->push_back((at(i, k) + at(i, k + 1)) / 2);
      }
    critical_ = new std::vector<Eigen::Vector2d>(pp::CriticalSamples(4000, 1e-12));
  }
  static void TearDownTestSuite() {
    delete critical_;
    delete changes_;
    delete run_;
    delete full_;
    delete problem_;
  }

  // A box centre over the extension system's variables.
  static std::vector<double> CentreOf(const SolutionBox& box) {
    const ReadyProblem& ready = run_->problem.ready;
    const std::vector<double> centre = ready.prepared.map.ToOriginal(Center(box.box));
    std::vector<double> point(problem_->extension.system.variables.size());
    for (size_t v = 0; v < point.size(); ++v)
      point[v] = centre[ready.original.FindVariable(problem_->extension.system.variables[v].name)];
    return point;
  }

  static SingularProblem* problem_;
  static System* full_;  // the extension over the whole range (for regular samples)
  static SingularRun* run_;
  static std::vector<Eigen::Vector2d>* changes_;
  static std::vector<Eigen::Vector2d>* critical_;
  static int x_, z_;
};
SingularProblem* PlanarParallelWorkspaceTest::problem_ = nullptr;
System* PlanarParallelWorkspaceTest::full_ = nullptr;
SingularRun* PlanarParallelWorkspaceTest::run_ = nullptr;
std::vector<Eigen::Vector2d>* PlanarParallelWorkspaceTest::changes_ = nullptr;
std::vector<Eigen::Vector2d>* PlanarParallelWorkspaceTest::critical_ = nullptr;
int PlanarParallelWorkspaceTest::x_ = 0;
int PlanarParallelWorkspaceTest::z_ = 0;

TEST_F(PlanarParallelWorkspaceTest, EveryChangeOfReachabilityIsNearABox) {
  ASSERT_GT(changes_->size(), 20u) << "the strip should cross the boundary";
  ASSERT_GT(run_->projected.size(), 20u);
  int far = 0;
  for (const Eigen::Vector2d& m : *changes_) {
    const double d = DistanceToBoxes(m, run_->projected, x_, z_);
    if (d > kGrid + kSigma) {
      ++far;
      ADD_FAILURE() << "reachability changes at (" << m.x() << ", " << m.y() << "), " << d << " from any box";
    }
  }
  std::cerr << changes_->size() << " grid edges change reachability, " << run_->projected.size() << " boxes\n";
  EXPECT_EQ(far, 0);
}

TEST_F(PlanarParallelWorkspaceTest, EveryCriticalPointIsInABox) {
  int checked = 0, missed = 0;
  for (const Eigen::Vector2d& p : *critical_) {
    if (!(p.x() > kStrip.lo + 1e-6 && p.x() < kStrip.hi - 1e-6)) continue;
    ++checked;
    const double d = DistanceToBoxes(p, run_->projected, x_, z_);
    if (d > 1e-6 && ++missed <= 10)
      ADD_FAILURE() << "critical point (" << p.x() << ", " << p.y() << ") is " << d << " from any box";
  }
  std::cerr << checked << " critical points in the strip\n";
  EXPECT_GT(checked, 200);
  EXPECT_EQ(missed, 0);
}

TEST_F(PlanarParallelWorkspaceTest, EveryBoxIsOnTheBoundaryOrABarrier) {
  const JacobianExtension& ext = problem_->extension;
  // Scale of the rank test: the median smallest singular value at random configurations.
  System kinematic = *full_;
  kinematic.equations.resize(ext.base_equations);
  std::vector<double> regular;
  for (const auto& p : SampleSolutions(kinematic, 15, 5)) regular.push_back(SmallestSingularValue(ext, p));
  ASSERT_GE(regular.size(), 8u);
  std::nth_element(regular.begin(), regular.begin() + regular.size() / 2, regular.end());
  const double bound = kSigma / 5;
  EXPECT_GT(regular[regular.size() / 2], bound) << "the rank test does not separate singular configurations";
  const int vx = ext.system.FindVariable("end_effector_r_x");
  const int vz = ext.system.FindVariable("end_effector_r_z");
  int boundary = 0, barrier = 0;
  for (const SolutionBox& box : run_->result.solutions) {
    const std::vector<double> centre = CentreOf(box);
    const Eigen::Vector2d p(centre[vx], centre[vz]);
    EXPECT_LT(DistanceToPoints(p, *critical_), kSigma) << "box centre (" << p.x() << ", " << p.y() << ")";
    if (DistanceToPoints(p, *changes_) <= kSigma + kGrid) {
      ++boundary;
      continue;
    }
    ++barrier;
    EXPECT_LT(SmallestSingularValue(ext, centre), bound)
        << "barrier box centre (" << p.x() << ", " << p.y() << ")";
  }
  std::cerr << boundary << " boxes at the boundary, " << barrier << " on interior barriers\n";
  EXPECT_GT(boundary, 0);
}

}  // namespace
}  // namespace cuik::singular
