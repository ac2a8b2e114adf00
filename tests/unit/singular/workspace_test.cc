// The welding arm's workspace boundary (examples/welding_ws): every box near the analytic
// circles r = |l1 - ll| and r = l1 + ll, and both circles covered by the boxes. Solved through
// the embedded service, as `cuik workspace` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "client/singular_solve.h"
#include "client/world_problem.h"
#include "expr/cuik_parser.h"
#include "singular/singular_problem.h"

namespace cuik::singular {
namespace {

constexpr double kSigma = 0.1;  // the example's SIGMA: boxes of side <= 0.1 along the circles

const std::string kWorld = std::string(CUIK_SOURCE_DIR) + "/examples/welding_ws/welding_ws.world";

// The radii of the points of box (x, y): [nearest, farthest] distance to the origin.
Interval Radii(const Interval& x, const Interval& y) {
  auto nearest = [](const Interval& i) { return i.lo > 0 ? i.lo : (i.hi < 0 ? -i.hi : 0.0); };
  auto farthest = [](const Interval& i) { return std::max(std::abs(i.lo), std::abs(i.hi)); };
  return Interval(std::hypot(nearest(x), nearest(y)), std::hypot(farthest(x), farthest(y)));
}

class WeldingWorkspaceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ProblemRequest request;
    request.problem = kWorld;
    std::string base;
    texts_ = new ProblemTexts(WorldParamTexts(request, &base));
    const Params params = ParamsFromTexts(*texts_);
    world_ = new std::shared_ptr<const WorldProblem>(
        LoadWorldProblem(kWorld, params, Representation::kFlinks));
    problem_ = new SingularProblem(WorkspaceProblem(*(*world_)->mechanism, params, "link2",
                                                    Eigen::Vector3d(2.3, 0, 0)));
    SingularSolveOptions options;
    options.threads = 1;
    run_ = new SingularRun(SolveSingular(*problem_, *texts_, "welding_ws_ws.cuik", "workspace", options));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete problem_;
    delete world_;
    delete texts_;
  }
  static ProblemTexts* texts_;
  static std::shared_ptr<const WorldProblem>* world_;
  static SingularProblem* problem_;
  static SingularRun* run_;
};
ProblemTexts* WeldingWorkspaceTest::texts_ = nullptr;
std::shared_ptr<const WorldProblem>* WeldingWorkspaceTest::world_ = nullptr;
SingularProblem* WeldingWorkspaceTest::problem_ = nullptr;
SingularRun* WeldingWorkspaceTest::run_ = nullptr;

TEST_F(WeldingWorkspaceTest, KeepsThePlanarCoordinatesOnly) {
  ASSERT_EQ(run_->coordinates.size(), 3u);
  EXPECT_EQ(run_->coordinates[0], "link2_p_x");
  // z is constant for a planar arm: it is not an independent coordinate (a note says so). x
  // and y are kept; z (its row z = c) may then join them only as a function of the kept ones
  // (the kept closure, noted), whose rows need no multiplier.
  const JacobianExtension& ext = problem_->extension;
  std::string notes;
  for (const std::string& n : problem_->notes) notes += n + "\n";
  std::vector<std::string> kept;
  for (int v : ext.kept) kept.push_back(ext.system.variables[v].name);
  ASSERT_GE(kept.size(), 2u) << notes;
  EXPECT_EQ(kept[0], "link2_p_x") << notes;
  EXPECT_EQ(kept[1], "link2_p_y") << notes;
  for (size_t k = 2; k < kept.size(); ++k)
    EXPECT_NE(notes.find("kept as functions of the kept coordinates"), std::string::npos) << kept[k];
  const size_t dropped = notes.find("not independent on the solution set");
  ASSERT_NE(dropped, std::string::npos) << notes;
  EXPECT_NE(notes.find("link2_p_z", dropped), std::string::npos) << notes;
}

TEST_F(WeldingWorkspaceTest, EveryBoxLiesWithinSigmaOfACircle) {
  ASSERT_GT(run_->projected.size(), 40u);
  for (const Box& b : run_->projected) {
    const Interval r = Radii(b[0], b[1]);
    const bool inner = r.lo >= 1.3 - kSigma && r.hi <= 1.3 + kSigma;
    const bool outer = r.lo >= 3.3 - kSigma && r.hi <= 3.3 + kSigma;
    EXPECT_TRUE(inner || outer) << "box x" << b[0].lo << "," << b[0].hi << " y" << b[1].lo << ","
                                << b[1].hi << " radii [" << r.lo << ", " << r.hi << "]";
    EXPECT_NEAR(b[2].Mid(), 0.0, 1e-6);
  }
}

TEST_F(WeldingWorkspaceTest, BothCirclesAreCovered) {
  for (double radius : {1.3, 3.3}) {
    int missed = 0;
    for (int k = 0; k < 720; ++k) {
      const double a = 2 * M_PI * (k + 0.5) / 720, x = radius * std::cos(a), y = radius * std::sin(a);
      bool inside = false;
      for (const Box& b : run_->projected)
        inside |= b[0].lo - 1e-9 <= x && x <= b[0].hi + 1e-9 && b[1].lo - 1e-9 <= y && y <= b[1].hi + 1e-9;
      missed += !inside;
    }
    EXPECT_EQ(missed, 0) << "radius " << radius;
  }
}

TEST_F(WeldingWorkspaceTest, WrittenSystemParsesBack) {
  const System back = ParseCuik(run_->problem.texts.cuik_text, "welding_ws_ws.cuik", Params{});
  EXPECT_EQ(back.variables.size(), problem_->extension.system.variables.size());
  EXPECT_EQ(back.equations.size(), problem_->extension.system.equations.size());
  EXPECT_GE(back.FindVariable("lambda_0"), 0);
}

}  // namespace
}  // namespace cuik::singular
