// A world in both formulations: the welding robot of welding2D as the scalar FLINKS system
// (unit-vector link frames) and as the JOINTS system (joint angles, one loop equation). The two
// atlases must describe the same manifold: same dimension, every chart centre of one maps (by
// forward kinematics or by measuring joint angles) onto the other's equations and into one of
// its charts, and the chart counts are of the same order. The JOINTS coordinates are circular
// angles (the atlas wraps them at +-pi), so every chart of either atlas must be covered, those
// whose angles lie near +-pi included.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "atlas/atlas_builder.h"
#include "client/atlas_problem.h"
#include "numeric/matrix_equation.h"

namespace cuik::atlas {
namespace {

const std::string kExamples = std::string(CUIK_SOURCE_DIR) + "/examples/";

std::unique_ptr<AtlasProblem> Load(const std::string& world, const std::string& representation) {
  ProblemRequest r;
  r.problem = kExamples + world;
  r.overrides = {"REPRESENTATION=" + representation};
  return LoadAtlasProblem(r, /*with_collisions=*/false);
}

std::vector<double> Std(const Eigen::VectorXd& x) { return {x.data(), x.data() + x.size()}; }
Eigen::VectorXd Eig(const std::vector<double>& x) {
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

struct Built {
  std::unique_ptr<AtlasProblem> p;
  int k = 0;
  AtlasBuild build;
};

Built BuildFrom(std::unique_ptr<AtlasProblem> p, const std::vector<double>& original_start) {
  const Eigen::VectorXd start = p->SimplifiedStart(original_start, "start");
  AtlasOptions o = p->options;
  o.chart.k = ManifoldDimensionAt(*p->equations, start, o.chart.epsilon);
  AtlasBuild build = BuildAtlas(*p->equations, start, o);
  return Built{std::move(p), o.chart.k, std::move(build)};
}

// The `.joints` values of a simplified point of either problem.
std::vector<double> JointsOf(const AtlasProblem& p, const Eigen::VectorXd& x) {
  std::vector<double> original = p.prepared.map.ToOriginal(Std(x));
  if (!p.joints_world()) return p.loaded.world->JointsOfPoint(original);
  original.resize(static_cast<size_t>(p.loaded.world->mechanism->dofs().size));
  return original;
}

// The simplified point of p for joint values q, and the norm of p's F there.
Eigen::VectorXd PointOf(const AtlasProblem& p, const std::vector<double>& q, double* residual) {
  const Eigen::VectorXd x = Eig(p.prepared.map.ToSimplified(p.PointOfJoints(q)));
  Eigen::VectorXd f(p.equations->rows());
  p.equations->Residuals(x, f);
  *residual = f.norm();
  return x;
}

// Angles within margin of +-pi in some circular variable of the JOINTS system.
bool NearTheCut(const AtlasProblem& joints, const std::vector<double>& q, double margin) {
  const System& s = joints.loaded.ready.original;
  for (size_t v = 0; v < q.size(); ++v)
    if (s.variables[v].circular && M_PI - std::fabs(q[v]) < margin) return true;
  return false;
}

TEST(JointsWorldTest, WeldingAtlasesOfBothFormulationsCoverTheSameManifold) {
  auto scalar_problem = Load("welding2D/welding2D.world", "FLINKS");
  auto joints_problem = Load("welding2D/welding2D.world", "JOINTS");
  ASSERT_FALSE(scalar_problem->joints_world());
  ASSERT_TRUE(joints_problem->joints_world());
  ASSERT_TRUE(joints_problem->prepared.system.HasMatrixEquations());
  // One start: the first reference configuration of examples/expected.json, in both systems.
  std::ifstream in(kExamples + "expected.json");
  const auto q0 = nlohmann::json::parse(in).at("welding2D_world").at("reference_joints").at(0).get<std::vector<double>>();
  const std::vector<double> scalar_start = scalar_problem->PointOfJoints(q0);
  const std::vector<double> joints_start = joints_problem->PointOfJoints(q0);
  const auto t0 = std::chrono::steady_clock::now();
  const Built s = BuildFrom(std::move(scalar_problem), scalar_start);
  const auto t1 = std::chrono::steady_clock::now();
  const Built j = BuildFrom(std::move(joints_problem), joints_start);
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_EQ(s.k, 2);
  ASSERT_EQ(j.k, 2);
  const Atlas& sa = s.build.atlas;
  const Atlas& ja = j.build.atlas;
  EXPECT_EQ(sa.CountOpen(), 0);
  EXPECT_EQ(ja.CountOpen(), 0);
  EXPECT_EQ(ja.CountFrontier(), 0) << "the JOINTS atlas stops at the angle cut";
  const double eps = j.p->options.chart.epsilon;
  std::cout << fmt::format("welding2D: FLINKS {} charts in {:.3f} s (m = {}), JOINTS {} charts in {:.3f} s (m = {}, "
                           "{} frontier)\n",
                           sa.size(), std::chrono::duration<double>(t1 - t0).count(), s.p->equations->ambient_dim(),
                           ja.size(), std::chrono::duration<double>(t2 - t1).count(), j.p->equations->ambient_dim(),
                           ja.CountFrontier());

  // JOINTS chart centres: on the loop equations, and by forward kinematics on the scalar
  // manifold, inside one of the scalar atlas's charts.
  int joints_uncovered = 0;
  for (const Chart& c : ja.charts()) {
    const std::vector<double> original = j.p->prepared.map.ToOriginal(Std(c.frame.centre));
    EXPECT_LE(MaxResidualWithMatrices(j.p->loaded.ready.original, original), eps);
    double residual = 0;
    const Eigen::VectorXd x = PointOf(*s.p, JointsOf(*j.p, c.frame.centre), &residual);
    EXPECT_LE(residual, 10 * eps);
    joints_uncovered += sa.FindChart(x) < 0;
  }
  EXPECT_EQ(joints_uncovered, 0) << "JOINTS centres outside the FLINKS atlas, of " << ja.size();

  // Scalar chart centres: their measured joint angles satisfy the loop equations and lie in a
  // chart of the JOINTS atlas, near the angle cut too.
  int scalar_checked = 0, scalar_uncovered = 0, near_cut = 0;
  const double margin = 2 * j.p->options.chart.radius;
  for (const Chart& c : sa.charts()) {
    const std::vector<double> q = JointsOf(*s.p, c.frame.centre);
    double residual = 0;
    const Eigen::VectorXd x = PointOf(*j.p, q, &residual);
    EXPECT_LE(residual, 10 * eps);
    near_cut += NearTheCut(*j.p, q, margin);
    ++scalar_checked;
    scalar_uncovered += ja.FindChart(x) < 0;
  }
  EXPECT_EQ(scalar_checked, sa.size());
  EXPECT_GT(near_cut, 0) << "no FLINKS chart near the cut: the test would not cross it";
  EXPECT_EQ(scalar_uncovered, 0) << "FLINKS centres outside the JOINTS atlas, of " << scalar_checked;
  // Same surface, different coordinates (angles vs. unit-vector components): counts of one order.
  EXPECT_GT(ja.size(), sa.size() / 4);
  EXPECT_LT(ja.size(), sa.size() * 4);
}

TEST(JointsWorldTest, JointsStartFilesAreJointValuesOnly) {
  auto p = Load("welding2D/welding2D.world", "JOINTS");
  EXPECT_THROW(p->StartFromFile(kExamples + "welding2D/welding2D.links"), InputError);
  const auto q = p->StartFromFile(kExamples + "welding_plan/welding_plan.joints");
  EXPECT_EQ(q.size(), p->loaded.ready.original.variables.size());
}

}  // namespace
}  // namespace cuik::atlas
