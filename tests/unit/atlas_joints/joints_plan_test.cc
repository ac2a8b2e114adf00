// Planning on a JOINTS-formulated world: the welding_plan query (the beam obstacle checked) with
// every planner, each path on the loop equations, collision-free and accepted by the path check;
// and `cuik plan` + `cuik check` from the command line.
#include <gtest/gtest.h>

#include <filesystem>

#include "../cli/cli_support.h"
#include "client/atlas_problem.h"
#include "client/path_check.h"
#include "client/plan_query.h"
#include "io/file_text.h"
#include "numeric/matrix_equation.h"
#include "plan/path_format.h"
#include "plan/planner_registry.h"

namespace cuik::plan {
namespace {

const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

ProblemRequest WeldingRequest(const std::string& representation) {
  ProblemRequest r;
  r.problem = kExamples + "welding_plan/welding_plan.world";
  r.overrides = {"REPRESENTATION=" + representation};
  return r;
}

class JointsPlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(JointsPlanTest, WeldingQueryGivesAValidPath) {
  const ProblemRequest request = WeldingRequest("JOINTS");
  const auto p = LoadAtlasProblem(request, /*with_collisions=*/true);
  ASSERT_TRUE(p->joints_world());
  ASSERT_TRUE(p->collisions);
  const ConstrainedSpace space = PlanningSpace(*p, 2);
  const PlanQuery query = ReadPlanQuery(*p, space, kExamples + "welding_plan/welding_plan.joints");
  PlannerLimits limits = PlanningLimits(p->loaded.ready.params, 1);
  limits.max_seconds = 10;
  const PlannerOptions options = PlanningOptions(*p);
  ASSERT_TRUE(options.cost) << "the avoid-limits cost of the JOINTS formulation";
  const auto planner = MakePlanner(GetParam());
  ASSERT_TRUE(planner);
  const PlanResult r = planner->Plan(space, query, limits, options);
  ASSERT_TRUE(r.solved) << GetParam() << " after " << r.stats.seconds << " s";
  // Every point on the loop equations (in the original variables too) and collision-free.
  const auto scalar = LoadAtlasProblem(WeldingRequest("FLINKS"), /*with_collisions=*/true);
  Eigen::VectorXd f(space.equations->rows());
  int bad = 0, scalar_collides = 0;
  for (const Eigen::VectorXd& x : r.path.points) {
    space.equations->Residuals(x, f);
    const std::vector<double> original = p->prepared.map.ToOriginal(std::vector<double>(x.data(), x.data() + x.size()));
    bad += !(f.norm() <= space.chart.epsilon) ||
           !(MaxResidualWithMatrices(p->loaded.ready.original, original) <= space.chart.epsilon) ||
           !space.IsValid(x);
    // The same configuration in the scalar formulation is collision-free too.
    const std::vector<double> y = scalar->prepared.map.ToSimplified(scalar->PointOfJoints(original));
    scalar_collides += !scalar->options.valid(Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())));
  }
  EXPECT_EQ(bad, 0) << "of " << r.path.points.size() << " points";
  EXPECT_EQ(scalar_collides, 0);
  // The path file, read back by the checker of `cuik check`.
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("cuik_joints_" + std::to_string(getpid()) + "_" + GetParam() + "_path.sol"))
                               .string();
  WriteTextFileAtomically(file, PathFileText(PathRows(*p, r.path)));
  EXPECT_EQ(CheckPathFile(request, file, 0, 3), 0);
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, JointsPlanTest, ::testing::ValuesIn(PlannerNames()),
                         [](const auto& info) { return info.param; });

TEST(JointsPlanCliTest, PlanAndCheckFromTheCommandLine) {
  if (!std::filesystem::exists(kCuik)) GTEST_SKIP() << "cuik binary not built: " << kCuik;
  const auto dir = std::filesystem::temp_directory_path() / ("cuik_joints_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const char* ext : {".world", ".param", ".joints"})
    std::filesystem::copy_file(kExamples + "welding_plan/welding_plan" + ext, dir / (std::string("welding_plan") + ext),
                               std::filesystem::copy_options::overwrite_existing);
  const std::string world = (dir / "welding_plan.world").string();
  const CommandRun plan = Cuik("plan " + world + " --set REPRESENTATION=JOINTS --planner atlasrrt");
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const std::string path = (dir / "welding_plan_path.sol").string();
  ASSERT_TRUE(std::filesystem::exists(path)) << plan.output;
  const CommandRun check = Cuik("check " + world + " " + path + " --set REPRESENTATION=JOINTS");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("0 failing"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("collisions checked"), std::string::npos) << check.output;
  // The same file is not a path of the scalar formulation (rows of joint values).
  EXPECT_NE(Cuik("check " + world + " " + path).exit_code, 0);
  // And the atlas of the JOINTS system from the command line.
  const CommandRun atlas = Cuik("atlas " + world + " --set REPRESENTATION=JOINTS --no-collisions");
  EXPECT_EQ(atlas.exit_code, 0) << atlas.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "welding_plan.atlas")) << atlas.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cuik::plan
