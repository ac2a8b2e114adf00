// One body wholly inside another. FCL finds it for primitives (solid against solid) and for a
// mesh inside a primitive (its triangles are solid), not for anything inside a closed mesh: the
// model adds that (narrow_phase.h). Open meshes and inward-facing closed meshes have no inside:
// a body within them is free.
#include <gtest/gtest.h>

#include <algorithm>

#include "collide/collision_model.h"
#include "world_fixtures.h"

namespace cuik::collide {
namespace {

using namespace testing;  // NOLINT: fixtures only
using Eigen::Vector3d;

// An obstacle holding outer; link 1 holding inner at pose; returns the Check and Distance answers.
struct Answers {
  bool free_by_check;
  bool free_by_distance;
  double distance;
};

Answers Nest(world::Shape outer, world::Shape inner, const Eigen::Isometry3d& pose) {
  world::World w;
  w.links = {MakeLink("ground", {}), MakeLink("inner", {std::move(inner)})};
  w.obstacles = {MakeObstacle("outer", std::move(outer))};
  w.collisions = {ObstaclePair(1, 0)};
  const CollisionModel model(w);
  const std::vector<Eigen::Isometry3d> poses = {Eigen::Isometry3d::Identity(), pose};
  const QueryResult check = model.Check(poses);
  const QueryResult distance = model.Distance(poses);
  return {check.collision_free, distance.collision_free, distance.min_distance};
}

const Eigen::Isometry3d kAt = Translation(0.3, -0.2, 0.1) * Rotation(0.7, Vector3d(1, 2, 3));

TEST(NestedTest, SphereInsideBoxPrimitive) {
  const Answers a = Nest(Box({-2, -2, -2}, {2, 2, 2}), Sphere(0.2, Vector3d::Zero()), kAt);
  EXPECT_FALSE(a.free_by_check);
  EXPECT_FALSE(a.free_by_distance);
  EXPECT_EQ(a.distance, 0.0);
}

TEST(NestedTest, BoxInsideSpherePrimitiveAndCylinderInsideBox) {
  EXPECT_FALSE(Nest(Sphere(3.0, Vector3d::Zero()), Box({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}), kAt)
                   .free_by_check);
  EXPECT_FALSE(Nest(Box({-2, -2, -2}, {2, 2, 2}), Cylinder(0.1, {0, 0, 0}, {0.5, 0, 0}), kAt)
                   .free_by_check);
}

TEST(NestedTest, SphereInsideClosedBoxMesh) {
  const Answers a = Nest(MeshShape(BoxMesh({-2, -2, -2}, {2, 2, 2})),
                         Sphere(0.2, Vector3d::Zero()), kAt);
  EXPECT_FALSE(a.free_by_check);
  EXPECT_FALSE(a.free_by_distance);
  EXPECT_EQ(a.distance, 0.0);
}

TEST(NestedTest, PrimitivesInsideClosedSphereMesh) {
  const auto big = SphereMesh(2.0, 24, 12);
  EXPECT_FALSE(Nest(MeshShape(big), Box({-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}), kAt).free_by_check);
  EXPECT_FALSE(Nest(MeshShape(big), Cylinder(0.2, {0, 0, -0.5}, {0, 0, 0.5}), kAt).free_by_check);
  EXPECT_FALSE(Nest(MeshShape(big), Prism({0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, 0.2), kAt)
                   .free_by_check);
}

TEST(NestedTest, MeshInsideClosedMesh) {
  const Answers a = Nest(MeshShape(SphereMesh(2.0, 24, 12)), MeshShape(SphereMesh(0.5, 12, 6)),
                         kAt);
  EXPECT_FALSE(a.free_by_check);
  EXPECT_EQ(a.distance, 0.0);
}

TEST(NestedTest, MeshInsidePrimitive) {
  EXPECT_FALSE(Nest(Sphere(2.0, Vector3d::Zero()), MeshShape(SphereMesh(0.5, 12, 6)), kAt)
                   .free_by_check);
  EXPECT_FALSE(Nest(Box({-2, -2, -2}, {2, 2, 2}), MeshShape(BoxMesh({-.5, -.5, -.5}, {.5, .5, .5})),
                    kAt)
                   .free_by_check);
}

TEST(NestedTest, SphereInTorusHoleIsFreeAndInTubeCollides) {
  const auto torus = TorusMesh(2.0, 0.5, 32, 16);
  const Answers hole = Nest(MeshShape(torus), Sphere(0.5, Vector3d::Zero()), Translation(0, 0, 0));
  EXPECT_TRUE(hole.free_by_check);
  EXPECT_TRUE(hole.free_by_distance);
  EXPECT_NEAR(hole.distance, 1.0, 0.02);  // 2 - 0.5 - 0.5, less the tessellation's sag
  EXPECT_FALSE(Nest(MeshShape(torus), Sphere(0.1, Vector3d::Zero()), Translation(0, 2, 0))
                   .free_by_check);
}

TEST(NestedTest, OnePieceOfATwoPieceMeshInsideAClosedMesh) {
  world::Mesh two = *BoxMesh({-0.2, -0.2, -0.2}, {0.2, 0.2, 0.2});
  const auto far = BoxMesh({10, 0, 0}, {11, 1, 1});
  for (const auto& v : far->vertices) two.vertices.push_back(v);
  for (auto face : far->faces) {
    for (int& i : face) i += 8;
    two.faces.push_back(face);
  }
  const auto mesh = std::make_shared<world::Mesh>(two);
  EXPECT_FALSE(Nest(MeshShape(BoxMesh({-1, -1, -1}, {1, 1, 1})), MeshShape(mesh),
                    Eigen::Isometry3d::Identity())
                   .free_by_check);
}

// The documented choice: an open mesh is a surface with no inside.
TEST(NestedTest, InsideAnOpenMeshIsFree) {
  auto open = BoxMesh({-2, -2, -2}, {2, 2, 2});
  open->faces.pop_back();
  const Answers a = Nest(MeshShape(open), Sphere(0.2, Vector3d::Zero()), kAt);
  EXPECT_TRUE(a.free_by_check);
  EXPECT_GT(a.distance, 1.0);
}

// An inward-facing closed mesh is a hollow enclosure: what is inside is free until it reaches
// the walls.
TEST(NestedTest, InsideAnInwardFacingMeshIsFree) {
  auto room = BoxMesh({-2, -2, -2}, {2, 2, 2});
  for (auto& face : room->faces) std::reverse(face.begin(), face.end());
  const Answers a = Nest(MeshShape(room), Sphere(0.2, Vector3d::Zero()), Translation(1, 0, 0));
  EXPECT_TRUE(a.free_by_check);
  EXPECT_NEAR(a.distance, 0.8, 1e-9);
  EXPECT_FALSE(Nest(MeshShape(room), Sphere(0.2, Vector3d::Zero()), Translation(1.9, 0, 0))
                   .free_by_check);
}

TEST(NestedTest, OutsideAClosedMeshButInsideItsBoxIsFree) {
  // An L-shaped closed mesh would do; a torus is simpler: a point near the axis, above the hole.
  const Answers a = Nest(MeshShape(TorusMesh(2.0, 0.5, 32, 16)), Sphere(0.05, Vector3d::Zero()),
                         Translation(1.0, 0, 0.4));
  EXPECT_TRUE(a.free_by_check);
}

}  // namespace
}  // namespace cuik::collide
