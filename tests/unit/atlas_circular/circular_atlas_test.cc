// Atlases of JOINTS systems whose revolute joints turn fully: their angles are circular, so the
// atlas is closed on the torus of joint angles instead of stopping at +-pi. The five-bar's
// JOINTS atlas closes (no frontier) and describes the same surface as its FLINKS atlas (centres
// of each, by forward kinematics or measured joint angles, in a chart of the other); the
// four-bar's crank turns fully and its closed curve is covered on both sides of the cut.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/file_text.h"

#include "atlas/atlas_format.h"
#include "circular_support.h"
#include "numeric/matrix_equation.h"

namespace cuik::circular {
namespace {

using atlas::Atlas;
using atlas::Chart;

// Every coordinate of every chart centre in range, circular ones in (-pi, pi].
int CentresOutOfRange(const Atlas& a) {
  int bad = 0;
  for (const Chart& c : a.charts())
    for (int i : a.topology().indices()) bad += !(c.frame.centre(i) > -M_PI && c.frame.centre(i) <= M_PI);
  return bad;
}

TEST(CircularAtlasTest, FiveBarJointsAtlasClosesLikeTheScalarOne) {
  const std::vector<double> q0 = FiveBarJoints(-2.61799387799149, -2.51799387799149, 1);
  auto joints_problem = Load("fivebar/fivebar.world", "JOINTS");
  ASSERT_TRUE(joints_problem->joints_world());
  ASSERT_EQ(joints_problem->equations->topology().indices().size(), 5u) << "five unlimited revolute joints";
  auto scalar_problem = Load("fivebar/fivebar.world", "FLINKS");
  ASSERT_FALSE(scalar_problem->equations->topology().any());
  const auto t0 = std::chrono::steady_clock::now();
  const Built j = BuildFrom(std::move(joints_problem), q0);
  const auto t1 = std::chrono::steady_clock::now();
  const Built s = BuildFrom(std::move(scalar_problem), q0);
  const auto t2 = std::chrono::steady_clock::now();
  const Atlas& ja = j.build.atlas;
  const Atlas& sa = s.build.atlas;
  std::cout << fmt::format("fivebar: JOINTS {} charts ({} frontier) in {:.3f} s, FLINKS {} charts in {:.3f} s\n",
                           ja.size(), ja.CountFrontier(), std::chrono::duration<double>(t1 - t0).count(), sa.size(),
                           std::chrono::duration<double>(t2 - t1).count());
  ASSERT_EQ(j.k, 2);
  EXPECT_EQ(ja.CountOpen(), 0);
  EXPECT_EQ(ja.CountFrontier(), 0);
  EXPECT_EQ(sa.CountFrontier(), 0);
  EXPECT_EQ(CentresOutOfRange(ja), 0);
  const double eps = j.p->options.chart.epsilon;
  // JOINTS centres: on the loop equations, and by forward kinematics inside the FLINKS atlas.
  int joints_uncovered = 0;
  for (const Chart& c : ja.charts()) {
    EXPECT_LE(MaxResidualWithMatrices(j.p->loaded.ready.original, j.p->prepared.map.ToOriginal(Std(c.frame.centre))),
              eps);
    joints_uncovered += sa.FindChart(PointOf(*s.p, JointsOf(*j.p, c.frame.centre))) < 0;
  }
  EXPECT_EQ(joints_uncovered, 0) << "of " << ja.size();
  // FLINKS centres: their joint angles in a JOINTS chart, wherever they are (no cut any more).
  int scalar_uncovered = 0, near_the_cut = 0;
  for (const Chart& c : sa.charts()) {
    const std::vector<double> q = JointsOf(*s.p, c.frame.centre);
    for (double v : q) near_the_cut += M_PI - std::fabs(v) < 2 * j.p->options.chart.radius;
    scalar_uncovered += ja.FindChart(PointOf(*j.p, q)) < 0;
  }
  EXPECT_EQ(scalar_uncovered, 0) << "of " << sa.size();
  EXPECT_GT(near_the_cut, 0) << "the surface reaches the angle cut: the test must cross it";
  EXPECT_GT(ja.size(), sa.size() / 4);
  EXPECT_LT(ja.size(), sa.size() * 4);
}

TEST(CircularAtlasTest, FourBarCrankTurnsFullyAndIsCoveredAcrossTheCut) {
  const Built j = BuildFrom(Load("fourbar/fourbar.world", "JOINTS"), FourBarJoints(0.3, 1));
  const Atlas& a = j.build.atlas;
  ASSERT_EQ(j.k, 1);
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_EQ(a.CountFrontier(), 0);
  EXPECT_EQ(CentresOutOfRange(a), 0);
  // A closed curve: every chart has a neighbour on each side.
  for (const Chart& c : a.charts()) EXPECT_GE(c.neighbours.size(), 2u);
  // Configurations of the same assembly mode with the crank just either side of +-pi, and a
  // few elsewhere, all in a chart; the other mode in none.
  int uncovered = 0, other_mode_covered = 0;
  for (double theta : {M_PI - 0.05, -M_PI + 0.05, M_PI - 0.01, -M_PI + 0.01, 0.0, 1.5, -1.5, 3.0, -3.0}) {
    uncovered += a.FindChart(PointOf(*j.p, FourBarJoints(theta, 1))) < 0;
    other_mode_covered += a.FindChart(PointOf(*j.p, FourBarJoints(theta, -1))) >= 0;
  }
  EXPECT_EQ(uncovered, 0);
  EXPECT_EQ(other_mode_covered, 0);
  // Charts on both sides of the cut in the crank angle.
  int below = 0, above = 0;
  for (const Chart& c : a.charts()) {
    const double crank = JointsOf(*j.p, c.frame.centre)[0];
    below += crank < -M_PI + 0.5;
    above += crank > M_PI - 0.5;
  }
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
}

TEST(CircularAtlasTest, LimitedRevoluteJointKeepsItsRangeAndIsNotCircular) {
  // The four-bar with its crank limited to [-2, 2]: that angle is a real coordinate, the atlas
  // stops at the limits (frontier charts) and every centre respects them.
  const auto dir = std::filesystem::temp_directory_path() / ("cuik_limited_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string world = ReadTextFile(kExamples + "fourbar/fourbar.world", uint64_t{1} << 20);
  const std::string crank = "crank (0,0,0) (0,0,1) reference +(1,0,0) +(1,0,0)";
  ASSERT_NE(world.find(crank), std::string::npos);
  world.replace(world.find(crank), crank.size(), "crank (0,0,0) (0,0,1) range [-2,2] +(1,0,0) +(1,0,0)");
  WriteTextFileAtomically((dir / "fourbar.world").string(), world);
  std::filesystem::copy_file(kExamples + "fourbar/fourbar.param", dir / "fourbar.param");
  ProblemRequest r;
  r.problem = (dir / "fourbar.world").string();
  r.overrides = {"REPRESENTATION=JOINTS"};
  const Built j = BuildFrom(LoadAtlasProblem(r, /*with_collisions=*/false), FourBarJoints(0.3, 1));
  std::filesystem::remove_all(dir);
  const Atlas& a = j.build.atlas;
  EXPECT_EQ(a.topology().indices().size(), 3u) << "coupler, rocker and ground joints only";
  EXPECT_EQ(a.CountOpen(), 0);
  EXPECT_GT(a.CountFrontier(), 0);
  const double eps = j.p->options.chart.epsilon;
  double lowest = 0, highest = 0;
  for (const Chart& c : a.charts()) {
    const double q = JointsOf(*j.p, c.frame.centre)[0];
    lowest = std::min(lowest, q);
    highest = std::max(highest, q);
  }
  EXPECT_GE(lowest, -2 - eps);
  EXPECT_LE(highest, 2 + eps);
  EXPECT_LT(lowest, -1.5);  // it does reach both limits
  EXPECT_GT(highest, 1.5);
}

TEST(CircularAtlasTest, AtlasFileKeepsTheCircularCoordinates) {
  const Built j = BuildFrom(Load("fourbar/fourbar.world", "JOINTS"), FourBarJoints(0.3, 1));
  const Atlas& a = j.build.atlas;
  const std::string text = atlas::AtlasText(a, j.p->VariableNames());
  EXPECT_NE(text.find("\ncircular "), std::string::npos);
  const atlas::AtlasFile back = atlas::ParseAtlasText(text, "fourbar.atlas");
  EXPECT_EQ(back.atlas.topology().indices(), a.topology().indices());
  EXPECT_EQ(back.atlas.size(), a.size());
  EXPECT_EQ(atlas::AtlasText(back.atlas, back.variables), text);
  // The read atlas finds charts across the cut as the built one does.
  EXPECT_GE(back.atlas.FindChart(PointOf(*j.p, FourBarJoints(M_PI - 0.01, 1))), 0);
  EXPECT_GE(back.atlas.FindChart(PointOf(*j.p, FourBarJoints(-M_PI + 0.01, 1))), 0);
  // A scalar atlas has no such line (its files are as before).
  const Built s = BuildFrom(Load("fourbar/fourbar.world", "FLINKS"), FourBarJoints(0.3, 1));
  EXPECT_EQ(atlas::AtlasText(s.build.atlas, s.p->VariableNames()).find("circular"), std::string::npos);
}

}  // namespace
}  // namespace cuik::circular
