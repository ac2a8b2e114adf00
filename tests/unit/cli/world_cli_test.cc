// The `.world` commands as users run them: equations, solve, fk, check, convert.
#include <gtest/gtest.h>

#include <sstream>

#include "cli_support.h"
#include "expr/cuik_parser.h"
#include "io/file_text.h"

namespace cuik {
namespace {

// A planar two-link arm whose tip is pinned to the ground: 2 assembly modes, one of which
// (elbow up) sweeps arm1 through the post.
constexpr char kPinnedArm[] = R"(
[CONSTANTS]
 px := 1.2
 py := 0.5
[LINKS]
 ground : box (-0.1,-0.1,-0.1) (0.1,0.1,0.1)
 arm1 : cylinder 0.02 (0,0,0) (1,0,0)
 arm2 : cylinder 0.02 (0,0,0) (1,0,0)
[JOINTS]
 revolute: ground (0,0,0) (0,0,1) arm1 (0,0,0) (0,0,1)
 revolute: arm1 (1,0,0) (1,0,1) arm2 (0,0,0) (0,0,1)
 revolute: arm2 (1,0,0) (1,0,1) ground (px,py,0) (px,py,1)
[OBSTACLES]
 post : sphere 0.1 (0.2,0.9,0)
[COLLISIONS]
 check: all
 do not check: connected
)";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  return lines;
}

class WorldCliTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    world_ = Write("arm.world", kPinnedArm);
    Write("arm.param", "SIGMA = 0.001\n");
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string world_;
};

TEST_F(WorldCliTest, EquationsWritesACuikFileThatReadsBack) {
  const CommandRun r = Cuik("equations " + world_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 loops"), std::string::npos) << r.output;
  const System s = ReadCuikFile(Path("arm.cuik"), Params{});
  EXPECT_GE(s.FindVariable("arm1_u_x"), 0);
  EXPECT_GE(s.FindVariable("arm2_v_y"), 0);
  EXPECT_FALSE(s.equations.empty());
  ASSERT_EQ(Cuik("equations " + world_ + " --representation joints -o " + Path("j.cuik")).exit_code, 0);
  ASSERT_EQ(Cuik("equations " + world_).exit_code, 0);  // regenerating its own output is fine
  Write("arm.cuik", "% written by hand\n[SYSTEM VARS]\n x : [0, 1]\n");
  EXPECT_EQ(Cuik("equations " + world_).exit_code, 2);  // a hand-written file is kept
  EXPECT_EQ(ReadTextFile(Path("arm.cuik"), 1 << 20).rfind("% written by hand", 0), 0u);
  EXPECT_EQ(Cuik("equations --force " + world_).exit_code, 0);
  EXPECT_EQ(ReadCuikFile(Path("j.cuik"), Params{}).matrix_equations.size(), 1u);
}

TEST_F(WorldCliTest, SolveFindsBothAssemblyModesAndWritesTheirJointValues) {
  const CommandRun r = Cuik("solve -q " + world_);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> joints = Lines(ReadTextFile(Path("arm.joints"), 1 << 20));
  ASSERT_EQ(joints.size(), 2u);
  // The elbow angles of the two modes are opposite (the arm mirrored about the base-tip line).
  double a[3], b[3];
  std::istringstream(joints[0]) >> a[0] >> a[1] >> a[2];
  std::istringstream(joints[1]) >> b[0] >> b[1] >> b[2];
  EXPECT_NEAR(a[1], -b[1], 1e-3);
  // Both satisfy the equations; exactly one collides with the post, so check fails (exit 1).
  const CommandRun check = Cuik("check " + world_ + " " + Path("arm.joints") + " --tolerance 1e-3");
  EXPECT_EQ(check.exit_code, 1) << check.output;
  EXPECT_EQ(Lines(check.output).size(), 3u) << check.output;
  EXPECT_NE(check.output.find("collides (arm1,post)"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("collision-free"), std::string::npos) << check.output;
  EXPECT_EQ(check.output.find("VIOLATES"), std::string::npos) << check.output;
}

TEST_F(WorldCliTest, CheckRejectsASampleOffTheManifold) {
  const std::string samples = Write("off.joints", "0 0 0\n");  // straight arm: tip at (2, 0)
  const CommandRun r = Cuik("check " + world_ + " " + samples);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("VIOLATES THE EQUATIONS"), std::string::npos) << r.output;
}

TEST_F(WorldCliTest, FkPrintsEveryLinkOfEverySample) {
  const std::string samples = Write("s.joints", "0 0 0\n1.5707963267948966 0 0\n");
  const CommandRun r = Cuik("fk " + world_ + " " + samples);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> lines = Lines(r.output);
  ASSERT_EQ(lines.size(), 1u + 2 * 3) << r.output;  // header + 2 samples x 3 links
  // Sample 1: arm1 turned by pi/2 about the base. The spanning tree reaches arm2 through the
  // pinned joint (breadth-first from the ground), whose angle 0 puts arm2's tip on the pin and
  // arm2 along +X: its origin is at (1.2 - 1, 0.5, 0).
  ASSERT_EQ(lines[5].rfind("1 arm1 ", 0), 0u) << lines[5];
  std::istringstream arm1(lines[5].substr(7));
  double x, y, z, r11, r12, r13, r21;
  arm1 >> x >> y >> z >> r11 >> r12 >> r13 >> r21;
  EXPECT_NEAR(r11, 0, 1e-12);
  EXPECT_NEAR(r21, 1, 1e-12);
  ASSERT_EQ(lines[6].rfind("1 arm2 ", 0), 0u) << lines[6];
  std::istringstream arm2(lines[6].substr(7));
  arm2 >> x >> y >> z;
  EXPECT_NEAR(x, 0.2, 1e-12);
  EXPECT_NEAR(y, 0.5, 1e-12);
}

TEST_F(WorldCliTest, ConvertGoesToLinksAndBack) {
  const std::string samples = Write("s.joints", "0.3 -0.4 0\n");
  ASSERT_EQ(Cuik("convert " + world_ + " " + samples + " " + Path("s.links")).exit_code, 0);
  const std::vector<std::string> links = Lines(ReadTextFile(Path("s.links"), 1 << 20));
  ASSERT_EQ(links.size(), 1u);
  std::istringstream values(links[0]);
  double v, first = 0;
  int count = 0;
  for (; values >> v; ++count)
    if (count == 0) first = v;
  EXPECT_EQ(count, 18);  // u, v and w of two links (FLINKS)
  EXPECT_NEAR(first, std::cos(0.3), 1e-12);  // arm1_u_x
  ASSERT_EQ(Cuik("convert " + world_ + " " + Path("s.links") + " " + Path("b.joints")).exit_code, 0);
  // The spanning-tree joints (base and pin) come back; the elbow, which closes the loop, is
  // measured from the poses.
  double q0, q1, q2;
  std::istringstream(ReadTextFile(Path("b.joints"), 1 << 20)) >> q0 >> q1 >> q2;
  EXPECT_NEAR(q0, 0.3, 1e-12);
  EXPECT_NEAR(q2, 0.0, 1e-12);
}

TEST_F(WorldCliTest, EquationsFileAddsConstraintsOnGeneratedVariables) {
  // The user's file refers to generated variables and world constants by their printed names.
  Write("extra.cuik", "[SYSTEM EQS]\n arm1_u_y >= py - 0.5;\n");
  const std::string world = Write("elbow.world", std::string(kPinnedArm) + "[EQUATIONS]\n eqfile : \"extra.cuik\"\n");
  Write("elbow.param", "SIGMA = 0.001\n");
  ASSERT_EQ(Cuik("solve -q " + world).exit_code, 0);
  EXPECT_EQ(Lines(ReadTextFile(Path("elbow.joints"), 1 << 20)).size(), 1u);  // elbow up only
  const std::string bad = Write("bad.world", std::string(kPinnedArm) + "[EQUATIONS]\n eqfile : \"wrong.cuik\"\n");
  Write("wrong.cuik", "[SYSTEM EQS]\n arm9_u_y >= 0;\n");
  const CommandRun r = Cuik("solve " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("wrong.cuik:2:"), std::string::npos) << r.output;
}

TEST_F(WorldCliTest, BadWorldGivesALocatedError) {
  const std::string bad = Write("bad.world", "[LINKS]\n ground\n arm\n[JOINTS]\n revolute: ground (0,0,0) (0,0,1) arms (0,0,0) (0,0,1)\n");
  const CommandRun r = Cuik("solve " + bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.world:5:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cuik
