// `cuik plan`, `cuik smooth`, `cuik path-length` and `cuik check` on a path, on a copy of the
// welding_plan example.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "../cli/cli_support.h"
#include "plan/planner_registry.h"

namespace cuik {
namespace {

class PlanCliTest : public CliTest {
 protected:
  std::string CopyWelding() {
    for (const char* ext : {".world", ".param", ".joints"})
      fs::copy_file(std::string(CUIK_SOURCE_DIR) + "/examples/welding_plan/welding_plan" + ext,
                    dir_ / (std::string("welding_plan") + ext));
    return (dir_ / "welding_plan").string();
  }
};

TEST_F(PlanCliTest, PlansWritesTheFilesAndTheCheckAcceptsThePath) {
  const std::string base = CopyWelding();
  const CommandRun plan = Cuik("plan " + base + " --planner atlasrrt --seed 3");
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find("solved"), std::string::npos) << plan.output;
  for (const char* f : {"_path.sol", ".rrt", ".atlas"}) EXPECT_TRUE(fs::exists(base + f)) << f;
  const CommandRun check = Cuik("check " + base + " " + base + "_path.sol");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("0 failing"), std::string::npos) << check.output;

  const CommandRun smooth = Cuik("smooth " + base);
  ASSERT_EQ(smooth.exit_code, 0) << smooth.output;
  ASSERT_TRUE(fs::exists(base + "_path_s.sol"));
  EXPECT_EQ(Cuik("check " + base + " " + base + "_path_s.sol").exit_code, 0);
  const CommandRun before = Cuik("path-length " + base + "_path.sol");
  const CommandRun after = Cuik("path-length " + base + "_path_s.sol");
  ASSERT_EQ(before.exit_code, 0) << before.output;
  EXPECT_GT(std::stod(before.output), 0);
  EXPECT_LE(std::stod(after.output), std::stod(before.output));
}

TEST_F(PlanCliTest, CheckRejectsAPathWithAJump) {
  const std::string base = CopyWelding();
  ASSERT_EQ(Cuik("plan " + base + " --seed 1").exit_code, 0);
  // Keep every fourth step only: still on the manifold, but the steps are too long.
  std::ifstream in(base + "_path.sol");
  int ns = 0, nvs = 0, da = 0, t = 0;
  in >> ns >> nvs >> da >> t;
  std::vector<std::vector<double>> rows(ns, std::vector<double>(nvs));
  for (auto& r : rows)
    for (double& v : r) in >> v;
  std::string text;
  int kept = 0;
  for (int i = 0; i < ns; i += 4, ++kept)
    for (int j = 0; j < nvs; ++j) text += std::to_string(rows[i][j]) + (j + 1 < nvs ? " " : "\n");
  const std::string jumpy = Write("jumpy_path.sol", fmt::format("{} {} 0 0\n", kept, nvs) + text);
  const CommandRun check = Cuik("check " + base + " " + jumpy);
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_NE(check.output.find("STEP"), std::string::npos) << check.output;
}

TEST_F(PlanCliTest, BadQueriesAreLocated) {
  const std::string base = CopyWelding();
  const std::string bad = Write("bad.joints", "0.1 0.2 x 1 2\n");
  CommandRun r = Cuik("plan " + base + " --start " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.joints:1:9"), std::string::npos) << r.output;

  std::ifstream in(base + ".joints");
  std::string start;
  std::getline(in, start);
  r = Cuik("plan " + base + " --start " + Write("one.joints", start + "\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("one.joints:2:1"), std::string::npos) << r.output;

  // A goal off the manifold: the tool tip 0.3 below the beam.
  r = Cuik("plan " + base + " --start " + Write("off.joints", start + "\n0 0 0 1 0\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("off.joints:2:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not on the solution set"), std::string::npos) << r.output;

  // A start with the torch along the beam (phi = 5 degrees): in collision.
  const std::string hit = "1.820497586987 -0.504511094783 -1.228720029604 1.3 0.087266462600\n";
  r = Cuik("plan " + base + " --start " + Write("hit.joints", hit + start + "\n"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("hit.joints:1:1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("collision"), std::string::npos) << r.output;

  r = Cuik("plan " + base + " --planner nope");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& name : plan::PlannerNames()) EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

TEST_F(PlanCliTest, HelpListsThePlanners) {
  const CommandRun r = Cuik("plan --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const std::string& name : plan::PlannerNames()) EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

TEST_F(PlanCliTest, NoPathGivesExitCodeOne) {
  const std::string base = CopyWelding();
  const CommandRun r = Cuik("plan " + base + " --set MAX_NODES_RRT=3");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("NOT SOLVED"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(base + "_path.sol"));
}

}  // namespace
}  // namespace cuik
