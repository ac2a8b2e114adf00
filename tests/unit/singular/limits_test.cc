// Joint limits as singularities (singular-equations): the re-encoded systems, and the critical
// points they create when projected: a limited revolute's end positions and a prismatic range's
// ends are found as folds, besides the ordinary fold of the arc.
#include <gtest/gtest.h>

#include <cmath>

#include "client/singular_solve.h"
#include "expr/cuik_parser.h"
#include "kinematics/mechanism.h"
#include "singular/singular_problem.h"
#include "singular_support.h"
#include "world/world_reader.h"

namespace cuik::singular {
namespace {

const std::string kArm =
    "[LINKS]\n ground\n arm\n[JOINTS]\n"
    " revolute: ground (0,0,0) (0,0,1) arm (0,0,0) (0,0,1) range [-1,1] +(1,0,0) +(1,0,0)\n";
const std::string kSlider =
    "[LINKS]\n ground\n slider\n[JOINTS]\n"
    " prismatic: ground (0,0,0) +(1,0,0) slider (0,0,0) +(1,0,0) range [0.5,2]\n";

SingularRun SolveWorkspace(const std::string& world_text, const std::string& link,
                           const Eigen::Vector3d& point) {
  const world::World w = world::ParseWorld(world_text, "limits.world", Params{});
  const kinematics::Mechanism m(w);
  const SingularProblem p = WorkspaceProblem(m, Params{}, link, point);
  ProblemTexts texts;
  texts.overrides = {"SIGMA=1e-4"};
  return SolveSingular(p, texts, "limits_ws.cuik", "workspace", SingularSolveOptions{});
}

TEST(LimitsTest, RevoluteLimitBecomesAFoldVariable) {
  const world::World w = world::ParseWorld(kArm, "limits.world", Params{});
  const kinematics::Mechanism m(w);
  SingularSystem s = SingularEquations(m, Params{});
  const System& sys = s.system();
  ASSERT_EQ(s.limit_variables.size(), 1u);
  const Variable& t = sys.variables[s.limit_variables[0]];
  EXPECT_EQ(t.range.lo, 0.0);
  EXPECT_EQ(t.range.hi, 1.0);
  EXPECT_NE(t.name.find("_sing"), std::string::npos);
  // t^2 - cos = -cos(1): at the limit angle cos = cos(1) and t = 0.
  const Equation& eq = sys.equations.back();
  EXPECT_NEAR(eq.rhs, -std::cos(1.0), 1e-12);
  const System back = ParseCuik(CuikText(sys), "limits_sing.cuik", Params{});
  EXPECT_EQ(back.variables.size(), sys.variables.size());
  EXPECT_EQ(back.equations.size(), sys.equations.size());
}

TEST(LimitsTest, RevoluteArcFoldsAtItsLimitsAndItsMiddle) {
  // The tip (1,0,0) of an arm turning in [-1,1]: x = cos(q) is critical at q = 0 (x = 1) and at
  // both limits (x = cos 1, y = +-sin 1); y depends on x along the arc and is not kept.
  const SingularRun run = SolveWorkspace(kArm, "arm", Eigen::Vector3d(1, 0, 0));
  ASSERT_FALSE(run.projected.empty());
  bool middle = false, upper = false, lower = false;
  for (const Box& b : run.projected) {
    const double x = b[0].Mid(), y = b[1].Mid();
    if (std::abs(x - 1) < 1e-3 && std::abs(y) < 1e-2) middle = true;
    else if (std::abs(x - std::cos(1.0)) < 1e-3 && std::abs(y - std::sin(1.0)) < 1e-3) upper = true;
    else if (std::abs(x - std::cos(1.0)) < 1e-3 && std::abs(y + std::sin(1.0)) < 1e-3) lower = true;
    else ADD_FAILURE() << "box at (" << x << ", " << y << ") is no critical point";
  }
  EXPECT_TRUE(middle && upper && lower);
}

TEST(LimitsTest, PrismaticRangeEndsAreFolds) {
  const SingularRun run = SolveWorkspace(kSlider, "slider", Eigen::Vector3d::Zero());
  ASSERT_FALSE(run.projected.empty());
  bool low = false, high = false;
  for (const Box& b : run.projected) {
    const double x = b[0].Mid();
    if (std::abs(x - 0.5) < 1e-3) low = true;
    else if (std::abs(x - 2) < 1e-3) high = true;
    else ADD_FAILURE() << "box at x = " << x << " is no end of the range";
  }
  EXPECT_TRUE(low && high);
}

}  // namespace
}  // namespace cuik::singular
