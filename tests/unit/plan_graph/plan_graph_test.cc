// The chart-graph planners (astar, gbf) and the ambient baselines (ccrrt, cbirrt): each solves
// the welding2D query (no obstacle) and the planar_loop5 query (self-collisions) with a valid
// path, is reproducible for a seed, A*'s path is close to the geodesic on a sphere and a circle,
// and the planning examples' starts and goals are on their manifolds and collision-free.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "atlas/bifurcation.h"
#include "expr/cuik_parser.h"
#include "plan/planner_registry.h"
#include "plan_graph_support.h"

namespace cuik::plan {
namespace {

using testing::GraphProblem;
using testing::LoadGraphProblem;
using testing::PathProblem;

const char* const kPlanners[] = {"astar", "gbf", "ccrrt", "cbirrt"};

std::string Example(const std::string& name) {
  return std::string(CUIK_SOURCE_DIR) + "/examples/" + name + "/" + name;
}

// The welding arm touching the beam at x with tool angle phi (elbow +1 or -1), in the .cuik's
// variables (u1, u2, u3, x), mapped to the simplified system and projected.
Eigen::VectorXd WeldingPoint(const GraphProblem& g, double x, double phi, int elbow) {
  const double wx = x - 1.3 * std::cos(phi), wy = 2.05 - 1.3 * std::sin(phi);
  const double d = std::hypot(wx, wy);
  const double h = std::sqrt(1 - d * d / 4);
  const double ex = wx / 2 - elbow * h * wy / d, ey = wy / 2 + elbow * h * wx / d;
  const std::vector<double> original = {ex, ey, wx - ex, wy - ey, std::cos(phi), std::sin(phi), x};
  return g.problem->SimplifiedStart(original, "welding test point");
}

PlannerLimits Limits(uint64_t seed) {
  PlannerLimits l;
  l.max_seconds = 20;
  l.seed = seed;
  return l;
}

void ExpectSolves(const std::string& planner, const GraphProblem& g, const PlanQuery& q,
                  uint64_t seed) {
  const std::unique_ptr<Planner> p = MakePlanner(planner);
  ASSERT_NE(p, nullptr) << planner;
  const PlanResult r = p->Plan(g.space, q, Limits(seed), PlannerOptions{});
  ASSERT_TRUE(r.solved) << planner << " seed " << seed << " after " << r.stats.seconds << " s";
  EXPECT_EQ(PathProblem(g.space, r.path, q.start, q.goal, 3 * g.space.delta), "") << planner;
  EXPECT_FALSE(r.tree.nodes.empty());
  // Same seed, same path.
  const PlanResult again = p->Plan(g.space, q, Limits(seed), PlannerOptions{});
  ASSERT_EQ(again.path.points.size(), r.path.points.size()) << planner;
  for (size_t i = 0; i < r.path.points.size(); ++i)
    ASSERT_EQ(again.path.points[i], r.path.points[i]) << planner << " point " << i;
}

TEST(PlanGraphTest, RegistryKnowsTheFourPlanners) {
  for (const char* name : kPlanners) EXPECT_NE(MakePlanner(name), nullptr) << name;
}

TEST(PlanGraphTest, EveryPlannerSolvesWelding2D) {
  const auto g = LoadGraphProblem(Example("welding2D") + ".cuik");
  ASSERT_EQ(g->space.chart.k, 0);  // welding2D.param leaves N_DOF unset
  const PlanQuery q{WeldingPoint(*g, -1.0, M_PI / 2, 1), WeldingPoint(*g, 1.2, 1.1, 1)};
  g->space.chart.k =
      atlas::ManifoldDimensionAt(*g->space.equations, q.start, g->space.chart.epsilon);
  ASSERT_EQ(g->space.chart.k, 2);
  ASSERT_GT((q.start - q.goal).norm(), 1.0);
  for (const char* name : kPlanners) ExpectSolves(name, *g, q, 7);
}

TEST(PlanGraphTest, EveryPlannerSolvesPlanarLoop5) {
  const auto g = LoadGraphProblem(Example("planar_loop5") + ".world");
  ASSERT_EQ(g->samples.size(), 2u);
  ASSERT_NE(g->problem->collisions, nullptr);
  const PlanQuery q{g->samples[0], g->samples[1]};
  for (const char* name : kPlanners) ExpectSolves(name, *g, q, 3);
}

TEST(PlanGraphTest, PlannersRejectAQueryOffTheManifold) {
  const auto g = LoadGraphProblem(Example("planar_loop5") + ".world");
  PlanQuery q{g->samples[0], g->samples[1]};
  q.goal(0) += 0.1;
  for (const char* name : kPlanners)
    EXPECT_THROW(MakePlanner(name)->Plan(g->space, q, Limits(1), PlannerOptions{}),
                 std::invalid_argument)
        << name;
}

// A* on a .cuik manifold whose geodesics are known: the path length is within factor of the
// geodesic distance.
struct Manifold {
  std::unique_ptr<atlas::ManifoldEquations> equations;
  ConstrainedSpace space;
};

Manifold Parse(const std::string& text, int k) {
  Manifold m;
  m.equations = std::make_unique<atlas::ManifoldEquations>(ParseCuik(text, "test.cuik", Params{}));
  m.space.equations = m.equations.get();
  m.space.chart.k = k;
  m.space.chart.epsilon = 1e-9;
  m.space.delta = 0.04;
  return m;
}

TEST(PlanGraphTest, AStarIsNearTheGeodesicOnASphere) {
  const Manifold m = Parse(
      "[SYSTEM VARS]\n x : [-2,2]\n y : [-2,2]\n z : [-2,2]\n"
      "[SYSTEM EQS]\n x^2 + y^2 + z^2 = 1;\n",
      2);
  const double angle = 2.5;
  const PlanQuery q{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, std::sin(angle), std::cos(angle))};
  const PlanResult r = MakePlanner("astar")->Plan(m.space, q, Limits(1), PlannerOptions{});
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(PathProblem(m.space, r.path, q.start, q.goal, 3 * m.space.delta), "");
  const double length = PathLength(r.path);
  // Chords of at most 2 DELTA are shorter than their arcs by a relative (2 DELTA)^2 / 24 at most.
  EXPECT_GE(length, (1 - 1e-3) * angle);
  EXPECT_LE(length, 1.25 * angle) << "A* path " << length << " vs geodesic " << angle;
  std::printf("A* on the sphere: path %.4f, geodesic %.4f (ratio %.3f)\n", length, angle,
              length / angle);
}

TEST(PlanGraphTest, AStarIsNearTheGeodesicOnACircle) {
  const Manifold m =
      Parse("[SYSTEM VARS]\n x : [-2,2]\n y : [-2,2]\n[SYSTEM EQS]\n x^2 + y^2 = 1;\n", 1);
  const double angle = 2.0;
  const PlanQuery q{Eigen::Vector2d(1, 0), Eigen::Vector2d(std::cos(angle), std::sin(angle))};
  const PlanResult r = MakePlanner("astar")->Plan(m.space, q, Limits(1), PlannerOptions{});
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(PathProblem(m.space, r.path, q.start, q.goal, 3 * m.space.delta), "");
  EXPECT_GE(PathLength(r.path), (1 - 1e-3) * angle);
  EXPECT_LE(PathLength(r.path), 1.02 * angle);
}

// The planning examples: two samples (start, goal) that satisfy the equations to EPSILON as
// written and are collision-free.
TEST(PlanGraphTest, ExampleStartsAndGoalsAreValid) {
  for (const std::string name :
       {"planar_loop5", "planar_loop10", "planar_loop20", "arm_pair_bar"}) {
    SCOPED_TRACE(name);
    const auto g = LoadGraphProblem(Example(name) + ".world");
    const AtlasProblem& p = *g->problem;
    ASSERT_NE(p.collisions, nullptr);
    const auto rows =
        kinematics::ReadSamples(p.loaded.base + ".joints", p.loaded.world->mechanism->dofs().size);
    ASSERT_EQ(rows.size(), 2u);
    for (const auto& q : rows) {
      double residual = 0;
      const Eigen::VectorXd x = p.SimplifiedStart(p.PointOfJoints(q), name, &residual);
      EXPECT_LE(residual, p.loaded.ready.params.epsilon);
      EXPECT_TRUE(g->space.IsValid(x));
    }
    EXPECT_EQ(
        atlas::ManifoldDimensionAt(*p.equations, g->samples[0], p.loaded.ready.params.epsilon),
        g->space.chart.k);
  }
  // The atlas starts of the five-bar and cyclooctane worlds.
  for (const std::string name : {"fivebar", "cyclooctane"}) {
    SCOPED_TRACE(name);
    const auto g = LoadGraphProblem(Example(name) + ".world");
    const AtlasProblem& p = *g->problem;
    const auto rows =
        kinematics::ReadSamples(p.loaded.base + ".joints", p.loaded.world->mechanism->dofs().size);
    ASSERT_FALSE(rows.empty());
    for (const auto& q : rows) {
      double residual = 0;
      const Eigen::VectorXd x = p.SimplifiedStart(p.PointOfJoints(q), name, &residual);
      EXPECT_LE(residual, p.loaded.ready.params.epsilon);
      EXPECT_TRUE(g->space.IsValid(x));
    }
  }
}

// cyclooctane.cuik from its .links start with its .param (DETECT_BIFURCATIONS = 2): the atlas
// closes, locates singular points where the sphere and the Klein bottle meet, and covers every
// reference point of expected.json (random Newton projections, which land on both sheets).
TEST(PlanGraphTest, CyclooctaneAtlasCrossesTheBifurcations) {
  const auto g = LoadGraphProblem(Example("cyclooctane") + ".cuik");
  const AtlasProblem& p = *g->problem;
  ASSERT_EQ(p.options.detect_bifurcations, 2);
  const std::string links = p.DefaultStartFile();
  const Eigen::VectorXd start = p.SimplifiedStart(p.StartFromFile(links), links);
  atlas::AtlasOptions o = p.options;
  o.chart.k = atlas::ManifoldDimensionAt(*p.equations, start, o.chart.epsilon);
  ASSERT_EQ(o.chart.k, 2);
  const atlas::AtlasBuild b = atlas::BuildAtlas(*p.equations, start, o);
  EXPECT_EQ(b.atlas.CountOpen(), 0);
  EXPECT_GT(b.atlas.CountSingular(), 0);
  EXPECT_GT(b.stats.branch_charts, 0);
  std::ifstream in(std::string(CUIK_SOURCE_DIR) + "/examples/expected.json");
  const nlohmann::json refs = nlohmann::json::parse(in)["cyclooctane"]["reference_points"];
  const System& s = p.loaded.ready.original;
  int uncovered = 0;
  for (const auto& ref : refs) {
    std::vector<double> x(s.variables.size());
    for (size_t v = 0; v < x.size(); ++v) x[v] = ref.at(s.variables[v].name).get<double>();
    const std::vector<double> y = p.prepared.map.ToSimplified(x);
    uncovered += b.atlas.FindChart(Eigen::Map<const Eigen::VectorXd>(
                     y.data(), static_cast<Eigen::Index>(y.size()))) < 0;
  }
  EXPECT_EQ(uncovered, 0) << "of " << refs.size() << " reference points";
  std::printf("cyclooctane atlas: %d charts, %d singular, %d branch charts, %.2f s\n",
              b.atlas.size(), b.atlas.CountSingular(), b.stats.branch_charts, b.stats.seconds);
}

}  // namespace
}  // namespace cuik::plan
