// The generated LINKS/FLINKS equations hold at configurations built by forward kinematics, and
// the nullity of their Jacobian there is the mechanism's number of degrees of freedom.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "kinematics/mechanism.h"
#include "kinematics/scalar_formulation.h"
#include "numeric/jacobian.h"
#include "mechanism_builder.h"

namespace cuik::kinematics {
namespace {

using Eigen::Vector3d;
using testing::MechanismBuilder;
using world::JointKind;

using testing::Nullity;

// Random `.joints` values within the ranges of the world's degrees of freedom.
std::vector<double> RandomJoints(const Mechanism& m, std::mt19937& rng) {
  std::vector<double> q(m.dofs().size);
  const world::World& w = m.world();
  for (size_t l = 0; l < w.links.size(); ++l)
    if (m.dofs().link_offset[l] >= 0)
      q[m.dofs().link_offset[l]] = std::uniform_real_distribution<double>(
          w.links[l].length_range.lo, w.links[l].length_range.hi)(rng);
  for (size_t j = 0; j < w.joints.size(); ++j) {
    const world::Joint& joint = w.joints[j];
    const int at = m.dofs().joint_offset[j];
    for (int i = 0; i < joint.Dof(); ++i) {
      Interval r(-M_PI, M_PI);
      if (joint.has_range) r = (joint.kind == JointKind::kUniversal && i == 1) ? joint.range2
                                                                               : joint.range;
      if (joint.kind == JointKind::kSpherical) r = Interval(-1.0, 1.0);  // inside a cone < 1 rad
      if (joint.kind == JointKind::kFree && i < 3) r = Interval(-0.9, 0.9);  // within MaxCoordinate
      if (joint.kind == JointKind::kInPatch && i < 2) r = Interval(0, 1);    // patch coordinates
      q[at + i] = std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
    }
  }
  return q;
}

struct Case {
  const char* name;
  int dof;
  world::World (*build)();
};

world::World Revolute() {
  MechanismBuilder b;
  const int l = b.Link("arm");
  b.RevoluteZ(0, {1, 2, 0}, l, {0.5, 0, 0});
  return b.world();
}

world::World LimitedRevolute() {
  MechanismBuilder b;
  const int l = b.Link("arm");
  world::Joint& j = b.Joint(JointKind::kRevolute, 0, l, {{0, 0, 0}, {1, 1, 0}, {0, 0, 0}, {0, 0, 2}});
  j.has_range = true;
  j.range = Interval(-0.3, 1.2);
  j.has_reference = true;
  j.reference = {Vector3d(1, -1, 0.5), Vector3d(1, 0, 0)};
  j.avoid_limits = true;
  return b.world();
}

world::World Prismatic() {
  MechanismBuilder b;
  const int l = b.Link("slider");
  world::Joint& j = b.Joint(JointKind::kPrismatic, 0, l, {{0, 1, 0}, {1, 1, 1}, {0, 0, 0}, {0, 0, 1}});
  j.has_range = true;
  j.range = Interval(-1, 2);
  return b.world();
}

world::World Spherical() {
  MechanismBuilder b;
  const int l = b.Link("ball");
  world::Joint& j = b.Joint(JointKind::kSpherical, 0, l, {{0, 0, 1}, {0.3, 0.2, 0}});
  j.has_range = true;
  j.range = Interval(0, 2.0);
  j.has_reference = true;
  j.reference = {Vector3d(0, 0, 1), Vector3d(1, 0, 0)};
  return b.world();
}

world::World Universal() {
  MechanismBuilder b;
  const int l = b.Link("cross");
  world::Joint& j = b.Joint(JointKind::kUniversal, 0, l, {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 1, 0}});
  j.has_range = true;
  j.range = Interval(-1, 1);
  j.range2 = Interval(-0.5, 1.5);
  j.has_reference = true;
  j.reference = {Vector3d(1, 0, 0), Vector3d(0, 0, 1)};
  return b.world();
}

world::World Fixed() {
  MechanismBuilder b;
  const int l = b.Link("plate");
  world::Joint& j = b.Joint(JointKind::kFix, 0, l, {});
  j.transform = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized());
  return b.world();
}

world::World Free() {
  MechanismBuilder b;
  const int l = b.Link("floating");
  b.Joint(JointKind::kFree, 0, l, {});
  return b.world();
}

world::World InPatch() {  // a point of the ground slides on a curved (bilinear) patch of B
  MechanismBuilder b;
  const int l = b.Link("shell");
  b.Joint(JointKind::kInPatch, 0, l,
          {{0, 0, 1}, {0.2, 0.1, 2}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.4}});
  return b.world();
}

world::World Bar() {  // a fixed-length bar on a spherical joint: 2 DOF (its spin is not modelled)
  MechanismBuilder b;
  const int l = b.Link("leg", world::LinkKind::kAxisX);
  b.world().links[l].length = 2;
  b.Joint(JointKind::kSpherical, 0, l, {{0, 0, 1}, {0, 0, 0}});
  return b.world();
}

world::World Chain() {  // revolute, universal and prismatic in series: 4 DOF
  MechanismBuilder b;
  const int a = b.Link("a"), c = b.Link("c"), d = b.Link("d");
  b.RevoluteZ(0, {0, 0, 0}, a, {0, 0, 0});
  b.Joint(JointKind::kUniversal, a, c, {{1, 0, 0}, {2, 0, 0}, {0, 0, 0}, {0, 1, 0}});
  world::Joint& p = b.Joint(JointKind::kPrismatic, c, d, {{0, 0, 1}, {0, 0, 2}, {0, 0, 0}, {0, 0, 1}});
  p.has_range = true;
  p.range = Interval(0, 1);
  return b.world();
}

const Case kCases[] = {
    {"revolute", 1, Revolute},   {"limited_revolute", 1, LimitedRevolute},
    {"prismatic", 1, Prismatic}, {"spherical", 3, Spherical},
    {"universal", 2, Universal}, {"fix", 0, Fixed},
    {"free", 6, Free},           {"bar", 2, Bar},
    {"in_patch", 3, InPatch},
    {"chain", 4, Chain},
};

class JointCase : public ::testing::TestWithParam<std::tuple<Case, Representation>> {};

TEST_P(JointCase, EquationsHoldAndNullityIsTheDof) {
  const auto& [c, rep] = GetParam();
  const world::World w = c.build();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, rep);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> q = RandomJoints(m, rng);
    const Poses poses = m.PosesFromJoints(q);
    const std::vector<double> x = ScalarPoint(f, m, poses, m.LinkLengths(q), q);
    ASSERT_LT(MaxResidual(f.system, x), 1e-9) << c.name << " trial " << trial;
    for (size_t v = 0; v < x.size(); ++v)
      ASSERT_TRUE(f.system.variables[v].range.lo - 1e-9 <= x[v] && x[v] <= f.system.variables[v].range.hi + 1e-9)
          << c.name << ": " << f.system.variables[v].name << " = " << x[v];
    EXPECT_EQ(Nullity(f.system, x), c.dof) << c.name;
  }
}

TEST_P(JointCase, PointsMapBackToTheSamePoses) {
  const auto& [c, rep] = GetParam();
  const world::World w = c.build();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, rep);
  std::mt19937 rng(11);
  const std::vector<double> q = RandomJoints(m, rng);
  const Poses poses = m.PosesFromJoints(q);
  const std::vector<double> x = ScalarPoint(f, m, poses, m.LinkLengths(q), q);
  std::vector<double> lengths;
  const Poses back = PosesFromScalarPoint(f, m, x, &lengths);
  for (size_t l = 0; l < poses.size(); ++l) {
    EXPECT_LT((back[l].translation() - poses[l].translation()).norm(), 1e-9) << c.name;
    if (w.links[l].kind == world::LinkKind::kRigid) {
      EXPECT_LT((back[l].linear() - poses[l].linear()).norm(), 1e-9) << c.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllJoints, JointCase,
    ::testing::Combine(::testing::ValuesIn(kCases),
                       ::testing::Values(Representation::kLinks, Representation::kFlinks)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param).name) +
             (std::get<1>(info.param) == Representation::kLinks ? "_LINKS" : "_FLINKS");
    });

TEST(ScalarFormulation, LimitedRevoluteRejectsAnglesOutsideItsRange) {
  const world::World w = LimitedRevolute();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, Representation::kLinks);
  const int cos_var = f.joints[0].cosine[0];
  ASSERT_GE(cos_var, 0);
  for (double angle : {-0.29, 0.0, 0.45, 1.19, 1.3, -0.5, 3.0}) {
    const std::vector<double> q = {angle};
    const std::vector<double> x = ScalarPoint(f, m, m.PosesFromJoints(q), m.LinkLengths(q), q);
    const bool inside = angle >= -0.3 && angle <= 1.2;
    EXPECT_EQ((x[cos_var] >= f.system.variables[cos_var].range.lo - 1e-12), inside)
        << "angle " << angle;
  }
  EXPECT_EQ(f.system.search, SearchOrder::kMinimize);  // avoid limits
}

TEST(ScalarFormulation, VariableNamesFollowTheOriginal) {
  const world::World w = Chain();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, Representation::kFlinks);
  for (const char* name : {"a_u_x", "a_v_z", "a_w_y", "uni_u_a_c_x_1", "uni_v_a_c_z_1", "d_c_d_2",
                           "d_r_x"})
    EXPECT_GE(f.system.FindVariable(name), 0) << name;
  const ScalarFormulation links = FormulateScalar(m, Representation::kLinks);
  EXPECT_EQ(links.system.variables[links.system.FindVariable("a_wp_x")].kind, VariableKind::kDummy);
}

}  // namespace
}  // namespace cuik::kinematics
