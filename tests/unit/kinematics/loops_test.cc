// Loop closures: the scalar and JOINTS systems of closed chains vanish on assembled
// configurations (built geometrically) and not on broken ones.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "kinematics/joints_formulation.h"
#include "kinematics/mechanism.h"
#include "kinematics/scalar_formulation.h"
#include "mechanism_builder.h"
#include "numeric/jacobian.h"
#include "numeric/matrix_equation.h"

namespace cuik::kinematics {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using testing::MechanismBuilder;
using world::JointKind;

using testing::Nullity;

// Scalar and matrix equations together.
double AllResiduals(const System& s, const std::vector<double>& x) {
  double worst = cuik::MaxResidual(s, x);
  for (const MatrixEquation& eq : s.matrix_equations) worst = std::max(worst, MatrixResidual(eq, x));
  return worst;
}

Isometry3d Pose(const Vector3d& t, double angle_z) {
  return Eigen::Translation3d(t) * AngleAxisd(angle_z, Vector3d::UnitZ());
}

// Parallelogram four-bar: ground pivots 2 apart, crank and rocker of length 1, coupler 2.
world::World FourBar() {
  MechanismBuilder b;
  const int crank = b.Link("crank"), coupler = b.Link("coupler"), rocker = b.Link("rocker");
  b.RevoluteZ(0, {0, 0, 0}, crank, {0, 0, 0});
  b.RevoluteZ(crank, {1, 0, 0}, coupler, {0, 0, 0});
  b.RevoluteZ(coupler, {2, 0, 0}, rocker, {1, 0, 0});
  b.RevoluteZ(rocker, {0, 0, 0}, 0, {2, 0, 0});
  return b.world();
}

Poses FourBarPoses(double theta) {
  const Vector3d tip(std::cos(theta), std::sin(theta), 0);
  return {Isometry3d::Identity(), Pose({0, 0, 0}, theta), Pose(tip, 0.0),
          Pose({2, 0, 0}, theta) * Eigen::Translation3d(-1, 0, 0) * Eigen::Translation3d(1, 0, 0)};
}

// An arm on a revolute joint and a variable-length leg from its tip to a ground point.
world::World ArmAndLeg() {
  MechanismBuilder b;
  const int arm = b.Link("arm");
  const int leg = b.Link("leg", world::LinkKind::kDeformX);
  b.world().links[leg].length_range = Interval(0.5, 4);
  b.RevoluteZ(0, {0, 0, 0}, arm, {0, 0, 0});
  b.Joint(JointKind::kSpherical, arm, leg, {{1, 0, 0}, {0, 0, 0}});
  b.Joint(JointKind::kSpherical, leg, 0, {{1, 0, 0}, {0, 2, 0}});
  return b.world();
}

Poses ArmAndLegPoses(double theta, double* length) {
  const Vector3d tip(std::cos(theta), std::sin(theta), 0);
  const Vector3d to_ground = Vector3d(0, 2, 0) - tip;
  *length = to_ground.norm();
  Isometry3d leg = Isometry3d::Identity();
  leg.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitX(), to_ground).toRotationMatrix();
  leg.translation() = tip;
  return {Isometry3d::Identity(), Pose({0, 0, 0}, theta), leg};
}

TEST(Loops, FourBarScalarEquationsVanishOnAssembledConfigurations) {
  const world::World w = FourBar();
  const Mechanism m(w);
  ASSERT_EQ(m.tree().loop_joints.size(), 1u);
  for (Representation rep : {Representation::kLinks, Representation::kFlinks}) {
    const ScalarFormulation f = FormulateScalar(m, rep);
    for (double theta : {0.3, 1.2, 2.5, -2.0}) {
      const Poses poses = FourBarPoses(theta);
      const std::vector<double> lengths(4, 0.0);
      const std::vector<double> q = m.JointsFromPoses(poses, lengths);
      const std::vector<double> x = ScalarPoint(f, m, poses, lengths, q);
      EXPECT_LT(AllResiduals(f.system, x), 1e-9) << theta;
      EXPECT_EQ(Nullity(f.system, x), 1) << theta;
      Poses broken = poses;
      broken[2] = Pose(broken[2].translation(), 0.05);  // the coupler turned: the loop opens
      EXPECT_GT(AllResiduals(f.system, ScalarPoint(f, m, broken, lengths, q)), 1e-3);
    }
  }
}

TEST(Loops, FourBarJointsEquationIsTheIdentityOnAssembledConfigurations) {
  const world::World w = FourBar();
  const Mechanism m(w);
  const System s = FormulateJoints(m);
  ASSERT_EQ(s.matrix_equations.size(), 1u);
  ASSERT_EQ(s.variables.size(), 4u);
  EXPECT_TRUE(s.variables[0].circular);
  for (double theta : {0.3, 1.2, 2.5, -2.0}) {
    std::vector<double> q = m.JointsFromPoses(FourBarPoses(theta), std::vector<double>(4, 0.0));
    EXPECT_LT(AllResiduals(s, q), 1e-9) << theta;
    q[1] += 0.05;
    EXPECT_GT(AllResiduals(s, q), 1e-3) << theta;
  }
}

TEST(Loops, TreeJointsRoundTripThroughPoses) {
  const world::World w = FourBar();
  const Mechanism m(w);
  const std::vector<double> q = {0.4, -1.1, 2.0, 0.7};
  const std::vector<double> lengths(4, 0.0);
  const std::vector<double> back = m.JointsFromPoses(m.PosesFromJoints(q), lengths);
  for (size_t l = 1; l < w.links.size(); ++l) {  // tree joints only: the loop joint is measured
    const int j = m.tree().parent[l].joint;
    EXPECT_NEAR(back[j], q[j], 1e-12) << j;
  }
}

TEST(Loops, VariableLengthLegClosesInBothRepresentations) {
  const world::World w = ArmAndLeg();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, Representation::kLinks);
  const System joints = FormulateJoints(m);
  ASSERT_GE(f.system.FindVariable("l_leg"), 0);
  ASSERT_EQ(joints.variables[0].name, "l_leg");
  for (double theta : {0.2, 1.0, 2.8}) {
    double length = 0;
    const Poses poses = ArmAndLegPoses(theta, &length);
    const std::vector<double> lengths = {0.0, 0.0, length};
    const std::vector<double> q = m.JointsFromPoses(poses, lengths);
    EXPECT_DOUBLE_EQ(q[0], length);
    const std::vector<double> x = ScalarPoint(f, m, poses, lengths, q);
    EXPECT_LT(AllResiduals(f.system, x), 1e-9) << theta;
    EXPECT_EQ(Nullity(f.system, x), 1) << theta;  // the arm angle; the leg's spin is not modelled
    EXPECT_LT(AllResiduals(joints, q), 1e-9) << theta;
    std::vector<double> longer = x;
    longer[f.links[2].length] += 0.1;
    EXPECT_GT(AllResiduals(f.system, longer), 1e-3);
  }
}

}  // namespace
}  // namespace cuik::kinematics

namespace cuik::kinematics {
namespace {

TEST(ConnectionLinks, FollowTheLinksTheyJoinAndAddNoVariables) {
  testing::MechanismBuilder b;
  const int arm = b.Link("arm");
  const int cable = b.Link("cable", world::LinkKind::kConnection);
  b.world().links[cable].connected = {0, arm};
  b.world().links[cable].connection_points = {Eigen::Vector3d(0, 2, 0), Eigen::Vector3d(1, 0, 0)};
  b.RevoluteZ(0, {0, 0, 0}, arm, {0, 0, 0});
  const world::World& w = b.world();
  const Mechanism m(w);
  const ScalarFormulation f = FormulateScalar(m, Representation::kLinks);
  for (const Variable& v : f.system.variables) EXPECT_EQ(v.name.find("cable"), std::string::npos);
  const Poses poses = m.PosesFromJoints({M_PI / 2});  // the arm's tip at (0, 1, 0)
  EXPECT_LT((poses[cable].translation() - Eigen::Vector3d(0, 2, 0)).norm(), 1e-12);
  EXPECT_LT((poses[cable].linear().col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace cuik::kinematics
