// Planning across the angle cut: on the five-bar (JOINTS), from the example's configuration to
// one whose first hip angle is 0.77 rad away the short way across +-pi (5.5 rad the long way).
// The atlas planner and an ambient one (CBiRRT) find a path that crosses the cut with short
// steps only, accepted by the path check of `cuik check`, with angles in (-pi, pi] in the file;
// `cuik plan`, `cuik check` and `cuik path-length` agree from the command line.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <unistd.h>

#include "../cli/cli_support.h"
#include "circular_support.h"
#include "client/path_check.h"
#include "client/plan_query.h"
#include "io/file_text.h"
#include "plan/path_format.h"
#include "plan/planner_registry.h"

namespace cuik::circular {
namespace {

constexpr double kStartHip1 = -2.61799387799149, kHip2 = -2.51799387799149, kGoalHip1 = 2.9;

class CircularPlanTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CircularPlanTest, FiveBarPathCrossesTheCutInShortSteps) {
  const ProblemRequest request = Request("fivebar/fivebar.world", "JOINTS");
  const auto p = LoadAtlasProblem(request, /*with_collisions=*/false);
  const plan::ConstrainedSpace space = PlanningSpace(*p, 2);
  plan::PlanQuery query;
  query.start = PointOf(*p, FiveBarJoints(kStartHip1, kHip2, 1));
  query.goal = PointOf(*p, FiveBarJoints(kGoalHip1, kHip2, 1));
  plan::PlannerLimits limits = PlanningLimits(p->loaded.ready.params, 1);
  limits.max_seconds = 10;
  const auto planner = plan::MakePlanner(GetParam());
  ASSERT_TRUE(planner);
  const plan::PlanResult r = planner->Plan(space, query, limits, PlanningOptions(*p));
  ASSERT_TRUE(r.solved) << GetParam() << " after " << r.stats.seconds << " s";
  // Short steps, measured the short way round; the plain difference jumps by about 2 pi once.
  double longest = 0, longest_plain = 0;
  for (size_t i = 1; i < r.path.points.size(); ++i) {
    longest = std::max(longest, space.Distance(r.path.points[i], r.path.points[i - 1]));
    longest_plain = std::max(longest_plain, (r.path.points[i] - r.path.points[i - 1]).norm());
  }
  EXPECT_LE(longest, 3 * space.delta);
  EXPECT_GT(longest_plain, M_PI) << "the path does not cross the cut";
  EXPECT_LT(plan::PathLength(r.path, space.topology()), 5.5) << "the long way round";
  // The file: joint values in (-pi, pi], accepted by the checker (steps of at most 3 DELTA).
  const auto rows = PathRows(*p, r.path);
  int out_of_range = 0;
  for (const auto& row : rows)
    for (double v : row) out_of_range += !(v > -M_PI && v <= M_PI);
  EXPECT_EQ(out_of_range, 0);
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("cuik_circular_" + std::to_string(getpid()) + "_" + GetParam() + "_path.sol"))
                               .string();
  WriteTextFileAtomically(file, plan::PathFileText(rows));
  EXPECT_EQ(CheckPathFile(request, file, 0, 3), 0);
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(AtlasAndAmbient, CircularPlanTest, ::testing::Values("atlasrrt", "cbirrt"),
                         [](const auto& info) { return info.param; });

TEST(CircularPlanCliTest, PlanCheckAndLengthFromTheCommandLine) {
  if (!std::filesystem::exists(kCuik)) GTEST_SKIP() << "cuik binary not built: " << kCuik;
  const auto dir = std::filesystem::temp_directory_path() / ("cuik_circular_cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const char* ext : {".world", ".param"})
    std::filesystem::copy_file(kExamples + "fivebar/fivebar" + ext, dir / (std::string("fivebar") + ext),
                               std::filesystem::copy_options::overwrite_existing);
  // Start and goal as two samples of a .joints file.
  std::string joints;
  for (double hip1 : {kStartHip1, kGoalHip1}) {
    for (double v : FiveBarJoints(hip1, kHip2, 1)) joints += fmt::format("{:.15g} ", v);
    joints += "\n";
  }
  WriteTextFileAtomically((dir / "fivebar.joints").string(), joints);
  const std::string world = (dir / "fivebar.world").string();
  const CommandRun plan = Cuik("plan " + world + " --set REPRESENTATION=JOINTS --planner atlasrrt");
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const std::string path = (dir / "fivebar_path.sol").string();
  const CommandRun check = Cuik("check " + world + " " + path + " --set REPRESENTATION=JOINTS");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("0 failing"), std::string::npos) << check.output;
  // path-length: the short way round when told which columns are angles (all five here).
  const CommandRun plain = Cuik("path-length " + path);
  const CommandRun wrapped = Cuik("path-length " + path + " --circular 0,1,2,3,4");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  ASSERT_EQ(wrapped.exit_code, 0) << wrapped.output;
  EXPECT_LT(std::stod(wrapped.output), std::stod(plain.output) - M_PI);
  EXPECT_NE(Cuik("path-length " + path + " --circular 5").exit_code, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cuik::circular
