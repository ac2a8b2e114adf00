// The `.world` examples (examples/expected.json entries with a .world file): they read, their
// reference configurations (computed by examples/tools/world_*.py from the geometry) satisfy the
// generated LINKS, FLINKS and JOINTS equations and nothing nearby does, the `cuik equations`
// text parses back into the same system, and the welding robot collides with its beam exactly
// when a housing reaches it.
#include <gtest/gtest.h>

#include "collide/collision_model.h"
#include "expr/cuik_parser.h"
#include "kinematics/joints_formulation.h"
#include "kinematics/scalar_formulation.h"
#include "kinematics/world_system.h"
#include "world_example_util.h"

namespace cuik {
namespace {

using kinematics::Poses;
using testing::LoadWorldExample;
using testing::AllResiduals;
using testing::WorldEntryNames;

// A deterministic perturbation of every value of q (steps of +-0.03 .. +-0.07).
std::vector<double> Perturbed(std::vector<double> q) {
  for (size_t i = 0; i < q.size(); ++i) q[i] += (i % 2 ? -1.0 : 1.0) * (0.03 + 0.01 * (i % 5));
  return q;
}

TEST(WorldExamples, EveryWorldEntryIsListed) {
  const std::vector<std::string> names = WorldEntryNames();
  for (const char* name : {"welding0D_world", "welding1D_world", "welding2D_world", "fourbar_world",
                           "fivebar", "rrr3", "stewart", "cyclooctane_world", "sixr_world"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
}

TEST(WorldExamples, ReadAsConnectedMechanismsWithLoops) {
  for (const std::string& name : WorldEntryNames()) {
    const auto w = LoadWorldExample(name);
    const std::vector<std::vector<double>> refs = w->References();
    ASSERT_FALSE(refs.empty()) << name;
    EXPECT_EQ(w->mechanism->dofs().size, static_cast<int>(refs[0].size())) << name;
    EXPECT_GE(w->mechanism->tree().loop_joints.size(), 1u) << name;
    for (const world::Link& link : w->world.links)
      EXPECT_FALSE(link.shapes.empty()) << name << ": link " << link.name << " is not drawn";
  }
}

// Poses from the tree joints, then the scalar point of every variable: all equations vanish,
// every variable is in its range; a perturbed configuration violates some equation.
TEST(WorldExamples, ReferencesSatisfyLinksAndFlinksEquations) {
  for (const std::string& name : WorldEntryNames()) {
    const auto w = LoadWorldExample(name);
    const kinematics::Mechanism& m = *w->mechanism;
    for (Representation rep : {Representation::kLinks, Representation::kFlinks}) {
      const kinematics::ScalarFormulation f = kinematics::FormulateScalar(m, rep);
      const std::vector<std::vector<double>> refs = w->References();
      for (size_t k = 0; k < refs.size(); ++k) {
        const Poses poses = m.PosesFromJoints(refs[k]);
        const std::vector<double> lengths = m.LinkLengths(refs[k]);
        const std::vector<double> x = kinematics::ScalarPoint(f, m, poses, lengths, refs[k]);
        EXPECT_LT(AllResiduals(f.system, x), 1e-9) << name << " configuration " << k;
        EXPECT_LT(testing::RangeExcess(f.system, x), 1e-9) << name << " configuration " << k;
        const std::vector<double> bad = Perturbed(refs[k]);
        const std::vector<double> y =
            kinematics::ScalarPoint(f, m, m.PosesFromJoints(bad), m.LinkLengths(bad), bad);
        EXPECT_GT(AllResiduals(f.system, y), 1e-4) << name << " perturbed configuration " << k;
      }
    }
  }
}

// The JOINTS system takes the `.joints` values as they are (loop-closing joints included).
TEST(WorldExamples, ReferencesSatisfyJointsMatrixEquations) {
  for (const std::string& name : WorldEntryNames()) {
    const auto w = LoadWorldExample(name);
    const System s = kinematics::FormulateJoints(*w->mechanism);
    ASSERT_EQ(s.matrix_equations.size(), w->mechanism->tree().loop_joints.size()) << name;
    ASSERT_EQ(s.variables.size(), static_cast<size_t>(w->mechanism->dofs().size)) << name;
    const std::vector<std::vector<double>> refs = w->References();
    for (size_t k = 0; k < refs.size(); ++k) {
      EXPECT_LT(AllResiduals(s, refs[k]), 1e-9) << name << " configuration " << k;
      EXPECT_GT(AllResiduals(s, Perturbed(refs[k])), 1e-4) << name << " configuration " << k;
    }
  }
}

// Forward kinematics and back give the same values, loop-closing joints included (measured).
TEST(WorldExamples, JointValuesRoundTripThroughPoses) {
  for (const std::string& name : WorldEntryNames()) {
    const auto w = LoadWorldExample(name);
    const kinematics::Mechanism& m = *w->mechanism;
    const std::vector<bool> angular = testing::AngularDofs(m);
    for (const std::vector<double>& q : w->References()) {
      const std::vector<double> back = m.JointsFromPoses(m.PosesFromJoints(q), m.LinkLengths(q));
      EXPECT_LT(testing::JointsDistance(angular, back, q), 1e-9) << name;
    }
  }
}

// The `cuik equations` text of each world parses back into the generated system: same
// variables (names, kinds, ranges) and equations that vanish on the same configurations.
TEST(WorldExamples, GeneratedTextParsesBackToTheSameSystem) {
  for (const std::string& name : WorldEntryNames()) {
    const auto w = LoadWorldExample(name);
    const kinematics::GeneratedSystem g = kinematics::GenerateSystem(
        *w->mechanism, kinematics::SolvableRepresentation(w->params.representation), w->params);
    const System parsed = ParseCuik(kinematics::GeneratedCuikText(g), name + ".cuik", w->params);
    ASSERT_EQ(parsed.variables.size(), g.system.variables.size()) << name;
    for (size_t i = 0; i < parsed.variables.size(); ++i) {
      EXPECT_EQ(parsed.variables[i].name, g.system.variables[i].name) << name;
      EXPECT_EQ(parsed.variables[i].kind, g.system.variables[i].kind) << name;
      EXPECT_NEAR(parsed.variables[i].range.lo, g.system.variables[i].range.lo, 1e-12) << name;
      EXPECT_NEAR(parsed.variables[i].range.hi, g.system.variables[i].range.hi, 1e-12) << name;
    }
    EXPECT_EQ(parsed.equations.size(), g.system.equations.size()) << name;
    for (const std::vector<double>& q : w->References()) {
      const kinematics::Mechanism& m = *w->mechanism;
      const std::vector<double> x =
          kinematics::ScalarPoint(*g.scalar, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
      EXPECT_LT(AllResiduals(parsed, x), 1e-9) << name;
      const std::vector<double> bad = Perturbed(q);
      const std::vector<double> y =
          kinematics::ScalarPoint(*g.scalar, m, m.PosesFromJoints(bad), m.LinkLengths(bad), bad);
      EXPECT_NEAR(AllResiduals(parsed, y), AllResiduals(g.system, y), 1e-9) << name;
    }
  }
}

// The welding robot's beam: configurations of the welding2D surface whose wrist housing stays
// below the beam are free, at the distance the housing's top is from it (down to 0.01); those
// whose housing enters it (by 0.001 or 0.02) collide, with link2; the two welding0D solutions
// are free.
TEST(WorldExamples, WeldingRobotCollidesWithTheBeamOnlyWhenItReachesIt) {
  const auto w = LoadWorldExample("welding2D_world");
  const collide::CollisionModel model(w->world);
  EXPECT_EQ(model.active_pair_count(), 2);
  const kinematics::ScalarFormulation f =
      kinematics::FormulateScalar(*w->mechanism, Representation::kFlinks);
  const auto& samples = w->entry["collision_samples"];
  for (const char* kind : {"clear", "colliding"}) {
    ASSERT_FALSE(samples[kind].empty());
    for (size_t i = 0; i < samples[kind].size(); ++i) {
      const std::vector<double> q = samples[kind][i].get<std::vector<double>>();
      const Poses poses = w->mechanism->PosesFromJoints(q);
      const std::vector<double> x =
          kinematics::ScalarPoint(f, *w->mechanism, poses, w->mechanism->LinkLengths(q), q);
      EXPECT_LT(AllResiduals(f.system, x), 1e-9) << "samples lie on the solution set";
      const collide::QueryResult r = model.Check(poses);
      EXPECT_EQ(r.collision_free, std::string(kind) == "clear") << kind;
      if (!r.collision_free) {
        EXPECT_EQ(w->world.links[r.first_collision->pair.link].name, "link2");
        EXPECT_TRUE(r.first_collision->pair.with_obstacle);
      } else {  // the gap between the highest housing and the beam's lower side
        const collide::QueryResult d = model.Distance(poses);
        EXPECT_NEAR(d.min_distance, samples["clear_distances"][i].get<double>(), 1e-6);
      }
    }
  }
  const auto w0 = LoadWorldExample("welding0D_world");
  const collide::CollisionModel model0(w0->world);
  for (const std::vector<double>& q : w0->References())
    EXPECT_TRUE(model0.Check(w0->mechanism->PosesFromJoints(q)).collision_free);
}

}  // namespace
}  // namespace cuik
