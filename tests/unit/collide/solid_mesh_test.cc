// SolidMesh: closedness, inside test and pieces, on meshes whose answers are known.
#include "collide/solid_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "world_fixtures.h"

namespace cuik::collide {
namespace {

using testing::BoxMesh;
using testing::SphereMesh;
using testing::TorusMesh;

// Fan triangles of a world::Mesh, as the collision model makes them.
SolidMesh Solid(const world::Mesh& mesh) {
  std::vector<std::array<int, 3>> triangles;
  for (const auto& f : mesh.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) triangles.push_back({f[0], f[k], f[k + 1]});
  return SolidMesh(mesh.vertices, triangles);
}

TEST(SolidMeshTest, BoxSphereAndTorusAreClosed) {
  EXPECT_TRUE(Solid(*BoxMesh({0, 0, 0}, {1, 2, 3})).closed());
  EXPECT_TRUE(Solid(*SphereMesh(1.0, 16, 8)).closed());
  EXPECT_TRUE(Solid(*TorusMesh(2.0, 0.5, 12, 8)).closed());
}

TEST(SolidMeshTest, MeshWithAMissingFaceIsOpenAndHoldsNothing) {
  auto mesh = BoxMesh({0, 0, 0}, {1, 1, 1});
  mesh->faces.pop_back();
  const SolidMesh solid = Solid(*mesh);
  EXPECT_FALSE(solid.closed());
  EXPECT_FALSE(solid.Contains({0.5, 0.5, 0.5}));
}

TEST(SolidMeshTest, InconsistentOrientationIsNotClosed) {
  auto mesh = BoxMesh({0, 0, 0}, {1, 1, 1});
  std::reverse(mesh->faces[0].begin(), mesh->faces[0].end());
  EXPECT_FALSE(Solid(*mesh).closed());
}

TEST(SolidMeshTest, BoxContainsExactlyItsInterior) {
  const SolidMesh solid = Solid(*BoxMesh({0, 0, 0}, {1, 2, 3}));
  EXPECT_TRUE(solid.Contains({0.5, 1.0, 1.5}));
  EXPECT_TRUE(solid.Contains({0.01, 0.01, 2.99}));
  EXPECT_FALSE(solid.Contains({1.01, 1.0, 1.5}));
  EXPECT_FALSE(solid.Contains({-5, 1.0, 1.5}));
}

TEST(SolidMeshTest, InwardFacingMeshIsHollow) {
  auto mesh = BoxMesh({0, 0, 0}, {1, 1, 1});
  for (auto& face : mesh->faces) std::reverse(face.begin(), face.end());
  const SolidMesh solid = Solid(*mesh);
  EXPECT_TRUE(solid.closed());
  EXPECT_FALSE(solid.Contains({0.5, 0.5, 0.5}));
  EXPECT_FALSE(solid.Contains({1.5, 0.5, 0.5}));
}

TEST(SolidMeshTest, TorusHoleIsOutsideAndTubeIsInside) {
  const SolidMesh solid = Solid(*TorusMesh(2.0, 0.5, 24, 12));
  EXPECT_TRUE(solid.box().Contains({0, 0, 0}));  // so the answer comes from the winding number
  EXPECT_FALSE(solid.Contains({0, 0, 0}));
  EXPECT_TRUE(solid.Contains({2.0, 0, 0}));
  EXPECT_TRUE(solid.Contains({0, -2.2, 0.1}));
  EXPECT_FALSE(solid.Contains({0, 0, 0.45}));
  EXPECT_FALSE(solid.Contains({2.0, 0, 0.6}));
}

TEST(SolidMeshTest, TriangleSoupWithRepeatedVerticesIsClosed) {
  const auto mesh = BoxMesh({0, 0, 0}, {1, 1, 1});
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const auto& f : mesh->faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      const int base = static_cast<int>(vertices.size());
      for (int v : {f[0], f[k], f[k + 1]}) vertices.push_back(mesh->vertices[v]);
      triangles.push_back({base, base + 1, base + 2});
    }
  const SolidMesh solid(vertices, triangles);
  EXPECT_TRUE(solid.closed());
  EXPECT_TRUE(solid.Contains({0.5, 0.5, 0.5}));
  EXPECT_EQ(solid.piece_points().size(), 1u);
}

TEST(SolidMeshTest, OnePiecePointPerConnectedPiece) {
  world::Mesh two = *BoxMesh({0, 0, 0}, {1, 1, 1});
  const auto other = BoxMesh({5, 0, 0}, {6, 1, 1});
  for (const auto& v : other->vertices) two.vertices.push_back(v);
  for (auto face : other->faces) {
    for (int& i : face) i += 8;
    two.faces.push_back(face);
  }
  const SolidMesh solid = Solid(two);
  EXPECT_TRUE(solid.closed());
  ASSERT_EQ(solid.piece_points().size(), 2u);
  EXPECT_LT(solid.piece_points()[0].x(), 1.5);
  EXPECT_GT(solid.piece_points()[1].x(), 4.5);
  EXPECT_TRUE(solid.Contains({5.5, 0.5, 0.5}));
  EXPECT_FALSE(solid.Contains({3.0, 0.5, 0.5}));
}

}  // namespace
}  // namespace cuik::collide
