// [JOINTS]: every joint type parsed into the documented point layouts, ranges, references,
// couplings and options; vertex references; automatic free joints.
#include <gtest/gtest.h>

#include <numbers>

#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::Parse;
using V = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

const std::string kLinks =
    "[LINKS]\n"
    " ground : box (0,0,0) (2,2,2)\n"
    " a : sphere 0.1 (0,0,0)\n"
    " b : sphere 0.1 (0,0,0) cylinder 0.1 (0,0,0) (0,0,3)\n"
    " c\n"
    "[JOINTS]\n";

TEST(WorldJoints, RevoluteWithRangeReferenceAndOptions) {
  const World w =
      Parse(kLinks +
            " revolute: ground (1,1,2) +(0,0,1) a (0,0,0) (0,0,1)\n"
            "   range [-pi/2, pi/2] +(1,0,0) (0,2,0) avoid limits 2\n"
            "   velocity -3 torque 2 cost 5 friction 0.1 damping -0.2 acceleration 4\n");
  ASSERT_EQ(w.joints.size(), 3u);  // + free joints for b and c
  const Joint& j = w.joints[0];
  EXPECT_EQ(j.kind, JointKind::kRevolute);
  EXPECT_EQ(j.link_a, 0);
  EXPECT_EQ(j.link_b, 1);
  ASSERT_EQ(j.points.size(), 4u);
  EXPECT_EQ(j.points[0], V(1, 1, 2));
  EXPECT_EQ(j.points[1], V(1, 1, 3));
  EXPECT_EQ(j.points[3], V(0, 0, 1));
  EXPECT_TRUE(j.has_range);
  EXPECT_DOUBLE_EQ(j.range.lo, -kPi / 2);
  EXPECT_DOUBLE_EQ(j.range.hi, kPi / 2);
  EXPECT_TRUE(j.has_reference);
  EXPECT_EQ(j.reference[0], V(1, 0, 0));  // +(1,0,0) from P1, stored relative to P1
  EXPECT_EQ(j.reference[1], V(0, 2, 0));  // (0,2,0) - P2, not normalised
  EXPECT_TRUE(j.avoid_limits);
  EXPECT_DOUBLE_EQ(j.avoid_weight, 2);
  EXPECT_EQ(j.dynamics.velocity, 3.0);
  EXPECT_EQ(j.dynamics.effort, 2.0);
  EXPECT_EQ(j.dynamics.cost, 5.0);
  EXPECT_EQ(j.dynamics.acceleration, 4.0);
  EXPECT_DOUBLE_EQ(j.dynamics.friction, 0.1);
  EXPECT_DOUBLE_EQ(j.dynamics.damping, 0.2);
  EXPECT_EQ(j.Dof(), 1);
  EXPECT_EQ(j.where.line, 7);
}

TEST(WorldJoints, ReferenceOnlyAndUnlimited) {
  const World w = Parse(kLinks +
                        " revolute: ground (0,0,0) (0,0,1) a (0,0,0) (0,0,1) reference (3,0,0) "
                        "(0,1,0)\n"
                        " revolute: a (0,0,0) (1,0,0) b (0,0,0) (1,0,0)\n");
  EXPECT_FALSE(w.joints[0].has_range);
  EXPECT_TRUE(w.joints[0].has_reference);
  EXPECT_EQ(w.joints[0].reference[0], V(3, 0, 0));
  EXPECT_FALSE(w.joints[1].has_reference);
  EXPECT_FALSE(w.joints[1].avoid_limits);
  EXPECT_FALSE(w.joints[1].dynamics.velocity.has_value());
}

TEST(WorldJoints, VertexReferencesIndexTheLinkBodies) {
  const World w = Parse(kLinks + " revolute: ground 6 3 b 1:1 1:0\n");
  const Joint& j = w.joints[0];
  EXPECT_EQ(j.points[0], V(2, 2, 2));  // box corner 6 = (xu,yu,zu) in the original's order
  EXPECT_EQ(j.points[1], V(2, 0, 0));  // corner 3 = (xu,yl,zl)
  EXPECT_EQ(j.points[2], V(0, 0, 3));  // body 1 (the cylinder), end point 1
  EXPECT_EQ(j.points[3], V(0, 0, 0));
}

TEST(WorldJoints, CoupledRevolutesPointAtTheirLimitedMaster) {
  const World w = Parse(kLinks +
                        " revolute: ground (0,0,0) (0,0,1) a (0,0,0) (0,0,1) range [0,1] "
                        "(1,0,0) (1,0,0)\n"
                        " crevolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n"
                        " crevolute: b (0,0,0) (0,0,1) c (0,0,0) (0,0,1)\n");
  EXPECT_EQ(w.joints[1].kind, JointKind::kCRevolute);
  EXPECT_EQ(w.joints[1].coupled_to, 0);
  EXPECT_EQ(w.joints[2].coupled_to, 0);  // a chain couples to the first, uncoupled joint
  EXPECT_EQ(w.joints[1].Dof(), 0);
  EXPECT_EQ(w.joints[0].coupled_to, -1);
}

TEST(WorldJoints, PrismaticSphericalUniversalInPatch) {
  const World w = Parse(kLinks +
                        " prismatic: ground (0,0,0) +(1,0,0) a (0,0,0) (2,0,0) range [0,1] "
                        "avoid limits\n"
                        " spherical: a (0,0,1) b (0,0,0) range [pi/4] +(0,0,1) (1,0,0)\n"
                        " universal: b (0,0,0) (1,0,0) c (0,0,0) (0,1,0) range [-1,1] (0,0,1) "
                        "[-0.5,0.5] +(0,0,-1)\n"
                        " in_patch: c (0,0,0) (0,0,1) ground (0,0,0) (1,0,0) (0,1,0) (1,1,0)\n");
  const Joint& p = w.joints[0];
  EXPECT_EQ(p.kind, JointKind::kPrismatic);
  EXPECT_EQ(p.points[1], V(1, 0, 0));
  EXPECT_DOUBLE_EQ(p.range.hi, 1);
  EXPECT_TRUE(p.avoid_limits);
  EXPECT_DOUBLE_EQ(p.avoid_weight, 1);

  const Joint& s = w.joints[1];
  EXPECT_EQ(s.kind, JointKind::kSpherical);
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.points[0], V(0, 0, 1));
  EXPECT_DOUBLE_EQ(s.range.lo, 0);
  EXPECT_DOUBLE_EQ(s.range.hi, kPi / 4);
  EXPECT_EQ(s.reference[0], V(0, 0, 1));  // +(0,0,1) from P
  EXPECT_EQ(s.reference[1], V(1, 0, 0));
  EXPECT_EQ(s.Dof(), 3);

  const Joint& u = w.joints[2];
  EXPECT_EQ(u.kind, JointKind::kUniversal);
  EXPECT_EQ(u.points[3], V(0, 1, 0));
  EXPECT_DOUBLE_EQ(u.range.lo, -1);
  EXPECT_DOUBLE_EQ(u.range2.hi, 0.5);
  EXPECT_EQ(u.reference[0], V(0, 0, 1));
  EXPECT_EQ(u.reference[1], V(0, 0, -1));  // +() from Q2
  EXPECT_EQ(u.Dof(), 2);

  const Joint& ip = w.joints[3];
  EXPECT_EQ(ip.kind, JointKind::kInPatch);
  ASSERT_EQ(ip.points.size(), 6u);
  EXPECT_EQ(ip.link_a, 3);
  EXPECT_EQ(ip.link_b, 0);
  EXPECT_EQ(ip.points[5], V(1, 1, 0));
  EXPECT_EQ(w.joints.size(), 4u);  // every link reached: no free joint
}

TEST(WorldJoints, FixTransformProducts) {
  const World w = Parse(kLinks +
                        " fix: ground a Txyz(1,2,3)*Rz(pi/2)\n"
                        " fix: a b Tr(0,-1,0,1; 1,0,0,2; 0,0,1,3)^-1\n"
                        " fix: b c Id*Tx(1)*Ty(2)*Tz(3)*Rx(pi)\n");
  const Eigen::Isometry3d& t = w.joints[0].transform;
  EXPECT_TRUE(t.translation().isApprox(V(1, 2, 3)));
  EXPECT_TRUE((t * V(1, 0, 0)).isApprox(V(1, 3, 3)));  // rotate then translate
  const Eigen::Isometry3d both = w.joints[0].transform * w.joints[1].transform;
  EXPECT_TRUE(both.matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12));
  EXPECT_TRUE((w.joints[2].transform * V(0, 1, 0)).isApprox(V(1, 1, 3)));
  EXPECT_EQ(w.joints[0].points.size(), 0u);
  EXPECT_EQ(w.joints[0].Dof(), 0);
}

TEST(WorldJoints, LegsCreateBarLinksAndEndJoints) {
  const World w = Parse(
      "[LINKS] base plat\n"
      "[JOINTS]\n"
      " sph_sph l1 : base (1,0,0) plat (0,1,0) length 2 radius 0.1 red velocity 3\n"
      " sph_prs_sph l2 : base (0,0,0) plat (0,0,0) range [1,2] radius 0.1\n"
      " spring s : base (0,0,0) plat (1,0,0) range [0.5,1.5] radius 0.05 rest 1 stiffness 10 "
      "hidden\n"
      " xyspring x : base (1,1,0) plat (2,0,0) range [0.5,1.5] radius 0.05\n"
      " c_cable c : base (0,0,0) plat (0,0,1) radius 0.01 granularity 4\n");
  ASSERT_EQ(w.links.size(), 7u);
  const Link& l1 = w.links[2];
  EXPECT_EQ(l1.name, "l1");
  EXPECT_EQ(l1.kind, LinkKind::kAxisX);
  EXPECT_DOUBLE_EQ(l1.length, 2);
  ASSERT_EQ(l1.shapes.size(), 3u);
  EXPECT_EQ(l1.shapes[1].points[1], V(2, 0, 0));
  EXPECT_DOUBLE_EQ(l1.shapes[0].radius, 0.15);
  EXPECT_DOUBLE_EQ(l1.shapes[1].color.r, 1);
  EXPECT_EQ(w.links[3].kind, LinkKind::kDeformX);
  EXPECT_DOUBLE_EQ(w.links[3].length_range.lo, 1);
  EXPECT_DOUBLE_EQ(w.links[3].length_range.hi, 2);
  EXPECT_DOUBLE_EQ(w.links[4].rest_length, 1);
  EXPECT_DOUBLE_EQ(w.links[4].stiffness, 10);
  EXPECT_EQ(w.links[4].shapes[0].status, ShapeStatus::kHidden);
  const Link& cable = w.links[6];
  EXPECT_EQ(cable.kind, LinkKind::kConnection);
  EXPECT_EQ(cable.connection, ConnectionKind::kCable);
  EXPECT_EQ(cable.connected[0], 0);
  EXPECT_EQ(cable.connected[1], 1);
  EXPECT_EQ(cable.connection_points[1], V(0, 0, 1));
  EXPECT_EQ(cable.shapes[0].granularity, 4);

  ASSERT_EQ(w.joints.size(), 8u);  // two per leg, none for the cable, no free joint
  const Joint& lower = w.joints[0];
  EXPECT_EQ(lower.kind, JointKind::kSpherical);
  EXPECT_EQ(lower.link_a, 0);
  EXPECT_EQ(lower.link_b, 2);
  EXPECT_EQ(lower.points[0], V(1, 0, 0));
  EXPECT_EQ(lower.points[1], V(0, 0, 0));
  EXPECT_EQ(lower.dynamics.velocity, 3.0);
  const Joint& upper = w.joints[1];
  EXPECT_EQ(upper.link_a, 2);
  EXPECT_EQ(upper.link_b, 1);
  EXPECT_EQ(upper.points[0], V(2, 0, 0));  // the bar's far end, at its length
  EXPECT_EQ(upper.points[1], V(0, 1, 0));
  EXPECT_EQ(w.joints[3].points[0], V(1, 0, 0));  // deformable bars end at x = 1
  const Joint& planar = w.joints[6];
  EXPECT_EQ(planar.kind, JointKind::kRevolute);
  EXPECT_EQ(planar.points[0], V(1, 1, 0));
  EXPECT_EQ(planar.points[1], V(1, 1, 1));
  EXPECT_EQ(planar.points[3], V(0, 0, 1));
  EXPECT_EQ(w.joints[7].points[2], V(2, 0, 0));
  EXPECT_EQ(w.joints[7].points[3], V(2, 0, 1));
}

TEST(WorldJoints, FreeJointsForEveryUnreachedLink) {
  const World w = Parse(
      "[LINKS] g a b c\n"
      "[JOINTS] revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n");
  ASSERT_EQ(w.joints.size(), 4u);
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(w.joints[i].kind, JointKind::kFree);
    EXPECT_EQ(w.joints[i].link_a, 0);
    EXPECT_EQ(w.joints[i].link_b, i);  // appended in link order, after the declared joints
    EXPECT_EQ(w.joints[i].Dof(), 6);
  }
}

}  // namespace
}  // namespace cuik::world
