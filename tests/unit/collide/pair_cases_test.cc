// Two links, one shape each, at chosen poses: collision answers and distances against values
// computed by hand, for every kind of shape the model converts.
//
// Touching: two bodies whose surfaces meet (distance 0) collide. The tests pin this down for gaps
// of +-1e-9 on the pairs FCL solves in closed form (spheres, boxes, triangles) and +-1e-5 on the
// pairs that go through GJK (cylinders with boxes, prisms), whose tolerance is 1e-6.
#include <gtest/gtest.h>

#include <cmath>

#include "collide/collision_model.h"
#include "world_fixtures.h"

namespace cuik::collide {
namespace {

using namespace testing;  // NOLINT: fixtures only
using Eigen::Vector3d;

// Link 1 holds a at the origin, link 2 holds b at pose_b; only the pair (1, 2) is checked.
class TwoLinks {
 public:
  TwoLinks(world::Shape a, world::Shape b) : model_(MakeWorld(std::move(a), std::move(b))) {}

  QueryResult Check(const Eigen::Isometry3d& pose_b) const { return model_.Check(Poses(pose_b)); }
  bool Collides(const Eigen::Isometry3d& pose_b) const { return !Check(pose_b).collision_free; }
  double Distance(const Eigen::Isometry3d& pose_b) const {
    return model_.Distance(Poses(pose_b)).min_distance;
  }

 private:
  static world::World MakeWorld(world::Shape a, world::Shape b) {
    world::World w;
    w.links = {MakeLink("ground", {}), MakeLink("a", {std::move(a)}), MakeLink("b", {std::move(b)})};
    w.collisions = {LinkPair(1, 2)};
    return w;
  }
  static std::vector<Eigen::Isometry3d> Poses(const Eigen::Isometry3d& pose_b) {
    return {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), pose_b};
  }
  CollisionModel model_;
};

TEST(PairCasesTest, SpheresTouchingOverlappingAndApart) {
  const TwoLinks pair(Sphere(1.0, Vector3d::Zero()), Sphere(1.0, Vector3d::Zero()));
  EXPECT_TRUE(pair.Collides(Translation(2.0, 0, 0)));  // exactly touching
  EXPECT_TRUE(pair.Collides(Translation(2.0 - 1e-9, 0, 0)));
  EXPECT_FALSE(pair.Collides(Translation(2.0 + 1e-9, 0, 0)));
  EXPECT_TRUE(pair.Collides(Translation(0.3, 0.2, 0.1)));
  EXPECT_NEAR(pair.Distance(Translation(2.0 + 1e-9, 0, 0)), 1e-9, 1e-12);
}

TEST(PairCasesTest, SphereDistancesMatchCentreDistanceMinusRadii) {
  const TwoLinks pair(Sphere(0.5, Vector3d(1, 0, 0)), Sphere(0.25, Vector3d(0, 0, 1)));
  for (const Vector3d& t : {Vector3d(3, 1, 2), Vector3d(-2, -2, 0.5), Vector3d(0, 4, -1)}) {
    const double expected = (t + Vector3d(0, 0, 1) - Vector3d(1, 0, 0)).norm() - 0.75;
    EXPECT_NEAR(pair.Distance(Translation(t.x(), t.y(), t.z())), expected, 1e-9) << t.transpose();
  }
}

TEST(PairCasesTest, BoxSphereDistanceToFaceEdgeAndCorner) {
  // Corners given high-first: the box is [-1,1]x[-2,2]x[-3,3] all the same.
  const TwoLinks pair(Box(Vector3d(1, 2, 3), Vector3d(-1, -2, -3)), Sphere(0.5, Vector3d::Zero()));
  EXPECT_NEAR(pair.Distance(Translation(3, 0, 0)), 1.5, 1e-9);
  EXPECT_NEAR(pair.Distance(Translation(3, 4, 0)), std::sqrt(8.0) - 0.5, 1e-9);
  EXPECT_NEAR(pair.Distance(Translation(2, 3, 4)), std::sqrt(3.0) - 0.5, 1e-9);
  EXPECT_TRUE(pair.Collides(Translation(1.5, 0, 0)));  // exactly touching the +x face
  EXPECT_FALSE(pair.Collides(Translation(1.5 + 1e-9, 0, 0)));
  EXPECT_TRUE(pair.Collides(Translation(0.9, 1.9, -2.9)));  // sphere centre inside the box
}

TEST(PairCasesTest, BoxesFaceContactAndSeparation) {
  const TwoLinks pair(Box(Vector3d(0, 0, 0), Vector3d(1, 1, 1)),
                      Box(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  EXPECT_TRUE(pair.Collides(Translation(1.0 - 1e-9, 0.5, 0.5)));
  EXPECT_FALSE(pair.Collides(Translation(1.0 + 1e-9, 0.5, 0.5)));
  EXPECT_NEAR(pair.Distance(Translation(1.25, 0, 0)), 0.25, 1e-6);
  // Rotated by 45 degrees about z, the second box's corner reaches sqrt(2)/2 past its origin.
  const Eigen::Isometry3d turned = Translation(1.0 + M_SQRT1_2 + 0.01, 0.5, 0) *
                                   Rotation(M_PI / 4, Vector3d::UnitZ()) *
                                   Translation(-0.5, -0.5, 0);
  EXPECT_FALSE(pair.Collides(turned));
  EXPECT_NEAR(pair.Distance(turned), 0.01, 1e-6);
  EXPECT_TRUE(pair.Collides(Translation(-0.02, 0, 0) * turned));
}

TEST(PairCasesTest, CylinderRunsBetweenItsTwoPoints) {
  // Radius 0.2 along +y from (0,0,0) to (0,3,0).
  const TwoLinks pair(Cylinder(0.2, Vector3d(0, 0, 0), Vector3d(0, 3, 0)),
                      Sphere(0.1, Vector3d::Zero()));
  EXPECT_TRUE(pair.Collides(Translation(0, 2.9, 0.25)));
  EXPECT_FALSE(pair.Collides(Translation(0, 3.1 + 1e-5, 0)));
  EXPECT_TRUE(pair.Collides(Translation(0, 3.1 - 1e-5, 0)));
  EXPECT_NEAR(pair.Distance(Translation(0, 3.3, 0)), 0.2, 1e-6);    // beyond the end cap
  EXPECT_NEAR(pair.Distance(Translation(0.5, 1.5, 0)), 0.2, 1e-6);  // beside the side
  EXPECT_NEAR(pair.Distance(Translation(0, -0.6, 0)), 0.5, 1e-6);   // before the start cap
  EXPECT_FALSE(pair.Collides(Translation(0.35, 1.5, 0)));  // within the axis' length, off radius
}

TEST(PairCasesTest, SlantedCylinderFollowsItsAxis) {
  // Axis (0,0,0) -> (1,2,2), length 3, unit direction d; p is perpendicular to d.
  const Vector3d d = Vector3d(1, 2, 2) / 3, p = Vector3d(2, -1, 0).normalized();
  const TwoLinks pair(Cylinder(0.1, Vector3d::Zero(), Vector3d(1, 2, 2)),
                      Sphere(0.05, Vector3d::Zero()));
  auto at = [](const Vector3d& x) { return Translation(x.x(), x.y(), x.z()); };
  for (double t : {0.3, 1.5, 2.7}) EXPECT_TRUE(pair.Collides(at(t * d))) << t;
  EXPECT_NEAR(pair.Distance(at(3.2 * d)), 0.15, 1e-6);
  EXPECT_NEAR(pair.Distance(at(1.5 * d + 0.3 * p)), 0.15, 1e-6);
  EXPECT_NEAR(pair.Distance(at(1.5 * d + 0.3 * d.cross(p))), 0.15, 1e-6);
}

TEST(PairCasesTest, CylinderAlongMinusZ) {
  // FCL's own axis reversed: the rotation onto it is a half turn about some perpendicular axis.
  const TwoLinks pair(Cylinder(0.1, Vector3d(0, 0, 1), Vector3d(0, 0, -2)),
                      Sphere(0.05, Vector3d::Zero()));
  EXPECT_TRUE(pair.Collides(Translation(0, 0, -1.9)));
  EXPECT_NEAR(pair.Distance(Translation(0, 0, -2.5)), 0.45, 1e-6);
  EXPECT_NEAR(pair.Distance(Translation(0, 0, 1.5)), 0.45, 1e-6);
  EXPECT_NEAR(pair.Distance(Translation(0.5, 0, 0)), 0.35, 1e-6);
}

TEST(PairCasesTest, CylinderAgainstBoxThroughGjk) {
  const TwoLinks pair(Cylinder(0.5, Vector3d(0, 0, -1), Vector3d(0, 0, 1)),
                      Box(Vector3d(0, -1, -1), Vector3d(1, 1, 1)));
  EXPECT_FALSE(pair.Collides(Translation(0.5 + 1e-5, 0, 0)));
  EXPECT_TRUE(pair.Collides(Translation(0.5 - 1e-5, 0, 0)));
  EXPECT_NEAR(pair.Distance(Translation(0.8, 0, 0)), 0.3, 1e-5);
}

TEST(PairCasesTest, PrismExtrudesAlongItsBaseNormal) {
  // Base (0,0,0) (1,0,0) (0,1,0): normal +z; height 1 fills z in [0,1], height -1 z in [-1,0].
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const TwoLinks up(Prism(a, b, c, 1.0), Sphere(0.1, Vector3d::Zero()));
  EXPECT_TRUE(up.Collides(Translation(0.2, 0.2, 0.5)));
  EXPECT_NEAR(up.Distance(Translation(0.2, 0.2, 1.5)), 0.4, 1e-5);
  EXPECT_NEAR(up.Distance(Translation(0.2, 0.2, -0.5)), 0.4, 1e-5);
  EXPECT_FALSE(up.Collides(Translation(0.7, 0.7, 0.5)));  // beyond the hypotenuse
  const TwoLinks down(Prism(a, b, c, -1.0), Sphere(0.1, Vector3d::Zero()));
  EXPECT_TRUE(down.Collides(Translation(0.2, 0.2, -0.5)));
  EXPECT_NEAR(down.Distance(Translation(0.2, 0.2, 0.5)), 0.4, 1e-5);
}

TEST(PairCasesTest, TessellatedSpheresPoleToPole) {
  // The poles (0,0,+-1) are vertices and the unique extreme points along z, so pole-to-pole
  // the mesh distance is exactly the gap.
  const auto mesh = SphereMesh(1.0, 32, 16);
  const TwoLinks pair(MeshShape(mesh), MeshShape(mesh));
  EXPECT_NEAR(pair.Distance(Translation(0, 0, 2.5)), 0.5, 1e-9);
  EXPECT_FALSE(pair.Collides(Translation(0, 0, 2.0 + 1e-9)));
  EXPECT_TRUE(pair.Collides(Translation(0, 0, 1.9)));
  EXPECT_TRUE(pair.Collides(Translation(0.5, 0.3, 1.2)));
}

TEST(PairCasesTest, MeshAgainstPrimitives) {
  const auto box_mesh = BoxMesh({-1, -1, -1}, {1, 1, 1});
  const TwoLinks with_sphere(MeshShape(box_mesh), Sphere(0.5, Vector3d::Zero()));
  EXPECT_NEAR(with_sphere.Distance(Translation(0, 0, 2)), 0.5, 1e-9);
  EXPECT_TRUE(with_sphere.Collides(Translation(0, 0, 1.4)));
  EXPECT_NEAR(with_sphere.Distance(Translation(2, 2, 0)), std::sqrt(2.0) - 0.5, 1e-9);
  const TwoLinks with_cylinder(MeshShape(box_mesh), Cylinder(0.25, Vector3d(0, 0, 0),
                                                             Vector3d(1, 0, 0)));
  EXPECT_NEAR(with_cylinder.Distance(Translation(1.5, 0, 0)), 0.5, 1e-5);
  EXPECT_TRUE(with_cylinder.Collides(Translation(0.5, 0, 0)));
  EXPECT_FALSE(with_cylinder.Collides(Translation(0, 0, 1.3)));
}

}  // namespace
}  // namespace cuik::collide
