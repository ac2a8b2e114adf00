// Solving the `.world` examples that solve in a few seconds, as `cuik solve robot.world` does
// (LoadWorldProblem, Prepare, SolveLocally): isolated solutions are counted and matched to the
// reference configurations, positive-dimensional sets cover every reference configuration and
// have the expected number of components, and the `.joints` values of every solution box centre
// give, through forward kinematics, a configuration that satisfies the equations.
// The heavy examples (sixr_world, stewart, cyclooctane_world) are checked on their reference
// configurations only (world_examples_test.cc); examples/README.md gives their solve times.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <numeric>

#include "client/world_problem.h"
#include "expr/cuik_parser.h"
#include "io/sol_format.h"
#include "kinematics/scalar_formulation.h"
#include "kinematics/world_system.h"
#include "prepare/prepare.h"
#include "solve/local_driver.h"
#include "world_example_util.h"

namespace cuik {
namespace {

using testing::LoadWorldExample;
using testing::LoadedWorld;
using testing::AllResiduals;

struct Solved {
  std::shared_ptr<const WorldProblem> problem;
  PreparedSystem prepared;
  SolveResult result;
  std::vector<ReportedBox> boxes;  // over ReportedVariables(problem->generated.system)
};

Solved SolveSystem(const System& system, const Params& params) {
  Solved s;
  s.prepared = Prepare(system, params);
  LocalDriverOptions options;
  options.threads = 2;
  options.seed = 1;
  s.result = SolveLocally(s.prepared.system, params, options);
  for (const SolutionBox& b : s.result.solutions)
    s.boxes.push_back(ReportBox(system, s.prepared, b));
  return s;
}

Solved SolveWorld(const LoadedWorld& w) {
  auto problem = LoadWorldProblem(
      w.path, w.params, kinematics::SolvableRepresentation(w.params.representation));
  Solved s = SolveSystem(problem->generated.system, w.params);
  s.problem = std::move(problem);
  return s;
}

// Connected components of the union of the boxes (touching within tol).
int Components(const std::vector<ReportedBox>& boxes, double tol) {
  std::vector<int> parent(boxes.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  const auto touch = [tol](const Box& a, const Box& b) {
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].hi + tol < b[i].lo || b[i].hi + tol < a[i].lo) return false;
    return true;
  };
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j)
      if (touch(boxes[i].box, boxes[j].box)) parent[find(i)] = find(j);
  int n = 0;
  for (size_t i = 0; i < boxes.size(); ++i) n += find(i) == static_cast<int>(i);
  return n;
}

// The point of the generated system describing configuration q.
std::vector<double> PointOf(const WorldProblem& p, const std::vector<double>& q) {
  const kinematics::Mechanism& m = *p.mechanism;
  return kinematics::ScalarPoint(*p.generated.scalar, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
}

// Index of a box containing the point (reported variables, inflated by tol), or -1.
int CoveringBox(const Solved& s, const std::vector<double>& point, double tol) {
  const std::vector<int> vars = ReportedVariables(s.problem->generated.system);
  for (size_t b = 0; b < s.boxes.size(); ++b) {
    bool inside = true;
    for (size_t k = 0; k < vars.size() && inside; ++k)
      inside = s.boxes[b].box[k].lo - tol <= point[vars[k]] && point[vars[k]] <= s.boxes[b].box[k].hi + tol;
    if (inside) return static_cast<int>(b);
  }
  return -1;
}

// `.joints` of every solution box centre (what `cuik solve` writes).
std::vector<std::vector<double>> SolutionJoints(const Solved& s) {
  std::vector<std::vector<double>> out;
  for (const SolutionBox& b : s.result.solutions)
    out.push_back(s.problem->JointsOfPoint(s.prepared.map.ToOriginal(Center(b.box))));
  return out;
}

// Solves the example and checks it against its entry; returns the solution.
Solved CheckSolvedWorld(const std::string& name) {
  const auto w = LoadWorldExample(name);
  Solved s = SolveWorld(*w);
  EXPECT_FALSE(s.boxes.empty()) << name;
  const int dim = w->entry["dimension"];
  const std::vector<std::vector<double>> refs = w->References();
  for (size_t k = 0; k < refs.size(); ++k)
    EXPECT_GE(CoveringBox(s, PointOf(*s.problem, refs[k]), 1e-7), 0) << name << " misses " << k;
  // The joint values of every box centre (what `cuik solve` writes), through forward
  // kinematics, are a configuration about as close to the set as the centre itself.
  const std::vector<std::vector<double>> joints = SolutionJoints(s);
  for (size_t b = 0; b < joints.size(); ++b) {
    const double residual = AllResiduals(s.problem->generated.system, PointOf(*s.problem, joints[b]));
    EXPECT_LE(residual, 2 * s.boxes[b].error + 1e-9) << name << " solution " << b;
    if (dim == 0) {
      EXPECT_LT(residual, 1e-9) << name << " solution " << b;
    }
  }
  const double tol = 10 * w->params.epsilon;
  if (dim == 0) {
    EXPECT_EQ(Components(s.boxes, tol), w->entry["solutions"].get<int>()) << name;
    // Every solution is near one reference configuration and every reference is found.
    const std::vector<bool> angular = testing::AngularDofs(*w->mechanism);
    std::vector<int> found(refs.size(), 0);
    for (const std::vector<double>& q : joints) {
      int nearest = -1;
      for (size_t k = 0; k < refs.size(); ++k)
        if (testing::JointsDistance(angular, q, refs[k]) < 1e-3) nearest = static_cast<int>(k);
      EXPECT_GE(nearest, 0) << name << ": a solution matches no reference configuration";
      if (nearest >= 0) ++found[nearest];
    }
    for (size_t k = 0; k < refs.size(); ++k) EXPECT_GE(found[k], 1) << name << " reference " << k;
  }
  if (w->entry.contains("components")) {
    EXPECT_EQ(Components(s.boxes, tol), w->entry["components"].get<int>()) << name;
  }
  return s;
}

TEST(WorldSolve, Welding0DHasTwoSolutions) {
  const Solved s = CheckSolvedWorld("welding0D_world");
  for (const ReportedBox& b : s.boxes) EXPECT_TRUE(b.verified);
}
TEST(WorldSolve, Welding1DIsOneCurve) { CheckSolvedWorld("welding1D_world"); }
TEST(WorldSolve, Welding2DIsOneSurface) { CheckSolvedWorld("welding2D_world"); }
TEST(WorldSolve, FourBarIsTwoClosedCurves) { CheckSolvedWorld("fourbar_world"); }
TEST(WorldSolve, FiveBarLegSurfaceCoversItsReferences) { CheckSolvedWorld("fivebar"); }
TEST(WorldSolve, ThreeRrrHasTheSixSolutionsOfRpr3) {
  const Solved s = CheckSolvedWorld("rrr3");
  for (const ReportedBox& b : s.boxes) EXPECT_TRUE(b.verified);
}

// The `cuik equations` text, parsed back, solves to the same boxes as the generated system
// (in LINKS, which `cuik solve` uses when no representation is set, and FLINKS). The text
// groups the equations by section ([SYSTEM EQS] before [DUMMY EQS]), so it matches the
// generated system exactly once that is ordered the same way, and overlapping boxes otherwise.
TEST(WorldSolve, GeneratedTextSolvesLikeTheGeneratedSystem) {
  auto w = LoadWorldExample("welding0D_world");
  for (Representation rep : {Representation::kLinks, Representation::kFlinks}) {
    w->params.representation = rep;
    const auto problem = LoadWorldProblem(w->path, w->params, rep);
    const System parsed =
        ParseCuik(kinematics::GeneratedCuikText(problem->generated), "welding0D.cuik", w->params);
    System by_section = problem->generated.system;
    std::stable_sort(by_section.equations.begin(), by_section.equations.end(),
                     [](const Equation& a, const Equation& b) { return a.role < b.role; });
    const Solved direct = SolveSystem(problem->generated.system, w->params);
    const Solved sorted = SolveSystem(by_section, w->params);
    const Solved text = SolveSystem(parsed, w->params);
    ASSERT_EQ(direct.boxes.size(), 2u);
    ASSERT_EQ(text.boxes.size(), direct.boxes.size());
    ASSERT_EQ(sorted.boxes.size(), direct.boxes.size());
    for (size_t i = 0; i < text.boxes.size(); ++i) {
      EXPECT_EQ(text.boxes[i].box, sorted.boxes[i].box) << i;
      EXPECT_EQ(text.boxes[i].verified, direct.boxes[i].verified) << i;
      // Rounding differs with the equation order, and so does the LP path (each box starts from
      // its parent's basis): both boxes enclose the same solution, so they overlap.
      for (size_t k = 0; k < text.boxes[i].box.size(); ++k) {
        const Interval& a = text.boxes[i].box[k];
        const Interval& b = direct.boxes[i].box[k];
        EXPECT_TRUE(a.lo <= b.hi + 1e-12 && b.lo <= a.hi + 1e-12) << i << " " << k << ": " << a << " " << b;
        EXPECT_LT(a.Width(), w->params.sigma) << i << " " << k;
      }
    }
  }
}

}  // namespace
}  // namespace cuik
