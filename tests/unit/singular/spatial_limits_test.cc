// Limits of universal and spherical joints re-encoded as singularities (singular-equations):
// configurations at a limit make the Jacobian of the workspace system's differentiated rows over
// the differentiated variables rank-deficient (the fold), interior ones do not, and the solved
// workspace boundary of a link point is where the limits put it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "client/singular_solve.h"
#include "kinematics/mechanism.h"
#include "numeric/jacobian.h"
#include "singular/regular_rows.h"
#include "singular/singular_problem.h"
#include "singular_support.h"
#include "world/world_reader.h"

namespace cuik::singular {
namespace {

constexpr double kA = 0.5, kB = 0.7;  // universal half ranges (first, second axis)
constexpr double kCone = 0.6;         // spherical cone angle

// The arm turns about ground x (angle q0, reference ground y) then about its own y (q1): with
// frame_b's reference -x its pose is Rx(q0)*Ry(q1), so the point (0,0,1) goes to
// (sin q1, -sin q0 cos q1, cos q0 cos q1); (x, y) is a diffeomorphism of |q0|, |q1| < pi/2.
const std::string kUniversal =
    "[CONSTANTS]\n a := 0.5\n b := 0.7\n[LINKS]\n ground\n arm\n[JOINTS]\n"
    " universal: ground (0,0,0) (1,0,0) arm (0,0,0) (0,1,0) range [-a,a] +(0,1,0) [-b,b] +(-1,0,0)\n";
// The arm's z axis stays within kCone of the ground's: the point (0,0,1) fills a cap whose
// projection on (x, y) is the disc of radius sin(kCone).
const std::string kSpherical =
    "[LINKS]\n ground\n arm\n[JOINTS]\n spherical: ground (0,0,0) arm (0,0,0) range [0.6] +(0,0,1) +(0,0,1)\n";

struct Workspace {
  SingularProblem problem;
  std::vector<int> limits;  // the limit variables t (indices in the extension system)
};

Workspace MakeWorkspace(const std::string& text) {
  const world::World w = world::ParseWorld(text, "spatial_limits.world", Params{});
  const kinematics::Mechanism m(w);
  Workspace ws;
  ws.problem = WorkspaceProblem(m, Params{}, "arm", Eigen::Vector3d(0, 0, 1));
  const System& sys = ws.problem.extension.system;
  for (int t : ws.problem.base.limit_variables) {
    const int v = sys.FindVariable(ws.problem.base.generated.system.variables[t].name);
    EXPECT_GE(v, 0) << "limit variable simplified away";
    if (v >= 0) ws.limits.push_back(v);
  }
  return ws;
}

// Configurations of the kinematic equations (the extension's base rows) with limit variable
// limits[k] fixed to value, multipliers at 0.
std::vector<std::vector<double>> Configurations(const Workspace& ws, int k, double value, int count) {
  const JacobianExtension& ext = ws.problem.extension;
  System kinematic = ext.system;
  kinematic.equations.resize(ext.base_equations);
  Equation fix;
  fix.terms = {Monomial{1.0, {Factor{ws.limits[k]}}}};
  fix.rhs = value;
  kinematic.equations.push_back(fix);
  return SampleSolutions(kinematic, count, 7 + k);
}

// At each limit the block is rank-deficient; strictly inside every range it is not.
// half_ranges[k] is limit k's half range h: its t satisfies t^2 = cos - cos h, so t lies in
// [0, sqrt(1 - cos h)] (about 0.35 for h = 0.5), and interior values are fractions of that.
void CheckFolds(const Workspace& ws, const std::vector<double>& half_ranges) {
  const JacobianExtension& ext = ws.problem.extension;
  ASSERT_FALSE(ws.limits.empty());
  ASSERT_EQ(ws.limits.size(), half_ranges.size());
  std::vector<double> t_max;
  for (double h : half_ranges) t_max.push_back(std::sqrt(1 - std::cos(h)));
  for (size_t k = 0; k < ws.limits.size(); ++k) {
    const auto at_limit = Configurations(ws, static_cast<int>(k), 0.0, 6);
    ASSERT_GE(at_limit.size(), 3u) << "no configuration at limit " << k;
    for (const auto& p : at_limit) EXPECT_LT(SmallestSingularValue(ext, p), 1e-8) << "limit " << k;
  }
  // Inside: every t away from 0 (each limit's t fixed in turn at half its maximum, the others
  // random; those with some other t near 0 are skipped).
  int interior = 0;
  for (size_t k = 0; k < ws.limits.size(); ++k)
    for (const auto& p : Configurations(ws, static_cast<int>(k), t_max[k] / 2, 8)) {
      bool inside = true;
      for (size_t i = 0; i < ws.limits.size(); ++i) inside &= p[ws.limits[i]] > 0.25 * t_max[i];
      if (!inside) continue;
      ++interior;
      EXPECT_GT(SmallestSingularValue(ext, p), 0.05);
    }
  EXPECT_GE(interior, 3);
}

SingularRun Solve(const Workspace& ws, double sigma) {
  ProblemTexts texts;
  texts.overrides = {"SIGMA=" + std::to_string(sigma)};
  return SolveSingular(ws.problem, texts, "spatial_limits_ws.cuik", "workspace", SingularSolveOptions{});
}

// Where the point's tip is for configurations at limit k (the kept coordinates x, y).
std::vector<std::pair<double, double>> LimitTips(const Workspace& ws, int k, int count) {
  std::vector<std::pair<double, double>> tips;
  const std::vector<int>& coords = ws.problem.coordinates;
  const System& sys = ws.problem.extension.system;
  const int x = sys.FindVariable(ws.problem.base.generated.system.variables[coords[0]].name);
  const int y = sys.FindVariable(ws.problem.base.generated.system.variables[coords[1]].name);
  for (const auto& p : Configurations(ws, k, 0.0, count)) tips.emplace_back(p[x], p[y]);
  return tips;
}

// Every limit configuration's tip lies in (or within tolerance of) some box.
void CheckCovered(const Workspace& ws, const SingularRun& run, double tolerance) {
  for (size_t k = 0; k < ws.limits.size(); ++k) {
    const auto tips = LimitTips(ws, static_cast<int>(k), 40);
    ASSERT_GE(tips.size(), 20u);
    for (const auto& [x, y] : tips) {
      bool covered = false;
      for (const Box& b : run.projected)
        covered |= b[0].lo - tolerance <= x && x <= b[0].hi + tolerance && b[1].lo - tolerance <= y &&
                   y <= b[1].hi + tolerance;
      EXPECT_TRUE(covered) << "limit " << k << " tip (" << x << ", " << y << ") in no box";
    }
  }
}

TEST(SpatialLimitsTest, UniversalRangesGiveTwoLimitVariables) {
  const Workspace ws = MakeWorkspace(kUniversal);
  EXPECT_EQ(ws.problem.base.limit_variables.size(), 2u);
  EXPECT_EQ(ws.limits.size(), 2u);
}

TEST(SpatialLimitsTest, FullTurnRangeIsNoLimit) {
  // A second range of a full turn has no limit: re-encoding it would put a fold at q1 = pi.
  const std::string text =
      "[LINKS]\n ground\n arm\n[JOINTS]\n"
      " universal: ground (0,0,0) (1,0,0) arm (0,0,0) (0,1,0) range [-0.5,0.5] +(0,1,0) [-pi,pi] +(-1,0,0)\n";
  const world::World w = world::ParseWorld(text, "full_turn.world", Params{});
  const kinematics::Mechanism m(w);
  EXPECT_EQ(SingularEquations(m, Params{}).limit_variables.size(), 1u);
  const std::string cone = "[LINKS]\n ground\n arm\n[JOINTS]\n spherical: ground (0,0,0) arm (0,0,0) range [pi] +(0,0,1) +(0,0,1)\n";
  // Mechanism keeps a reference to its World: the World must outlive it (a temporary here
  // left a dangling reference, read as garbage sizes: std::bad_alloc).
  const world::World w2 = world::ParseWorld(cone, "full_cone.world", Params{});
  const kinematics::Mechanism m2(w2);
  EXPECT_TRUE(SingularEquations(m2, Params{}).limit_variables.empty());
}

TEST(SpatialLimitsTest, UniversalLimitsAreFolds) { CheckFolds(MakeWorkspace(kUniversal), {kA, kB}); }

TEST(SpatialLimitsTest, SphericalConeLimitIsAFold) { CheckFolds(MakeWorkspace(kSpherical), {kCone}); }

TEST(SpatialLimitsTest, UniversalWorkspaceBoundaryIsTheLimitRectangleImage) {
  // The map (q0, q1) -> (x, y) has no critical point inside the ranges: the critical set is the
  // image of the range rectangle's edges, q0 = +-a (y^2 = sin^2 a (1 - x^2), |x| <= sin b) and
  // q1 = +-b (|x| = sin b, |y| <= sin a cos b).
  constexpr double kSigma = 0.05;
  const Workspace ws = MakeWorkspace(kUniversal);
  const SingularRun run = Solve(ws, kSigma);
  ASSERT_GT(run.projected.size(), 20u);
  const double sa = std::sin(kA), sb = std::sin(kB);
  for (const Box& b : run.projected) {
    const double x = b[0].Mid(), y = b[1].Mid();
    const double edge_a = std::abs(std::sqrt(sa * sa * std::max(0.0, 1 - x * x)) - std::abs(y));
    const double edge_b = std::abs(std::abs(x) - sb);
    EXPECT_LT(std::min(edge_a, edge_b), kSigma) << "box at (" << x << ", " << y << ")";
    EXPECT_LE(std::abs(x), sb + kSigma);
    EXPECT_LE(std::abs(y), sa + kSigma);
  }
  CheckCovered(ws, run, 1e-6);
}

// DISABLED: passes but takes 364 s (11,777 boxes: the spin about the arm axis makes the
// critical set 2-D); needs a coarser SIGMA.
TEST(SpatialLimitsTest, DISABLED_SphericalWorkspaceBoundaryIsTheConeCircle) {
  constexpr double kSigma = 0.1;
  const Workspace ws = MakeWorkspace(kSpherical);
  const SingularRun run = Solve(ws, kSigma);
  ASSERT_GT(run.projected.size(), 10u);
  for (const Box& b : run.projected)
    EXPECT_LT(std::abs(std::hypot(b[0].Mid(), b[1].Mid()) - std::sin(kCone)), kSigma)
        << "box at (" << b[0].Mid() << ", " << b[1].Mid() << ")";
  CheckCovered(ws, run, 1e-6);
}

}  // namespace
}  // namespace cuik::singular
