// Mesh files: OFF, COFF, the extended OFF primitives, binary STL; sharing, paths and errors.
#include "world/mesh_reader.h"

#include <gtest/gtest.h>

#include <cstring>

#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::TempDir;
using V = Eigen::Vector3d;
const SourceLocation kAt{"w.world", 4, 9};

TEST(MeshReader, OffWithCommentsAndPolygonsOfAnySize) {
  const MeshFile m = ParseOffText(
      "# a comment line\nOFF\n5 3 0  # counts\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 2 0\n"
      "4 0 1 2 3\n5 0 1 4 2 3\n2 0 1\n",
      "m.off", kAt);
  ASSERT_EQ(m.kind, ShapeKind::kMesh);
  ASSERT_EQ(m.mesh->vertices.size(), 5u);
  EXPECT_EQ(m.mesh->vertices[4], V(0.5, 2, 0));
  ASSERT_EQ(m.mesh->faces.size(), 2u);  // the 2-vertex face bounds no area and is dropped
  EXPECT_EQ(m.mesh->faces[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.mesh->faces[1].size(), 5u);
}

TEST(MeshReader, CoffVertexAndFaceColoursAreIgnored) {
  const MeshFile m =
      ParseOffText("COFF\n3 1 3\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1\n3 0 1 2 0.5 0.5 0.5\n",
                   "c.off", kAt);
  ASSERT_EQ(m.mesh->vertices.size(), 3u);
  EXPECT_EQ(m.mesh->vertices[2], V(0, 1, 0));  // an RGB-only colour works too
  EXPECT_EQ(m.mesh->faces[0], (std::vector<int>{0, 1, 2}));
}

TEST(MeshReader, ExtendedOffPrimitives) {
  const MeshFile s = ParseOffText("SPHERE 0.5 1 2 3\n", "s", kAt);
  EXPECT_EQ(s.kind, ShapeKind::kSphere);
  EXPECT_DOUBLE_EQ(s.radius, 0.5);
  EXPECT_EQ(s.points[0], V(1, 2, 3));
  const MeshFile c = ParseOffText("cylinder 0.1\n0 0 0\n0 0 2\n", "c", kAt);
  EXPECT_EQ(c.kind, ShapeKind::kCylinder);
  EXPECT_EQ(c.points[1], V(0, 0, 2));
  const MeshFile l = ParseOffText("LINE 0 0 0 1 1 1", "l", kAt);
  EXPECT_EQ(l.kind, ShapeKind::kLine);
  const MeshFile g = ParseOffText("SEGMENTS 3\n0 0 0\n1 0 0\n1 1 0\n", "g", kAt);
  EXPECT_EQ(g.kind, ShapeKind::kSegments);
  EXPECT_EQ(g.points.size(), 3u);
}

std::string Stl(const std::vector<std::array<float, 9>>& triangles) {
  std::string bytes(80, ' ');
  const uint32_t n = static_cast<uint32_t>(triangles.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    const float normal[3] = {0, 0, 1};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    bytes.append(reinterpret_cast<const char*>(t.data()), 36);
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST(MeshReader, BinaryStlMergesDuplicateVertices) {
  // Two triangles sharing an edge; one shared vertex is repeated 1e-4 away.
  const std::string bytes = Stl({{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1.0001f, 0, 0, 1, 0}});
  const MeshFile m = ParseBinaryStl(bytes, "p.stl", kAt);
  ASSERT_EQ(m.mesh->vertices.size(), 4u);
  EXPECT_EQ(m.mesh->faces[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.mesh->faces[1], (std::vector<int>{0, 2, 3}));
  EXPECT_THROW(ParseBinaryStl(bytes.substr(0, bytes.size() - 1), "p.stl", kAt), InputError);
  try {
    ParseBinaryStl("solid x\nfacet normal 0 0 1\n" + std::string(100, ' '), "a.stl", kAt);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("ASCII STL"), std::string::npos);
  }
}

TEST(MeshReader, MalformedFilesAreLocatedAtTheBodyToken) {
  const auto expect = [](const std::string& text, const std::string& fragment) {
    try {
      ParseOffText(text, "bad.off", kAt);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, 4);
      EXPECT_EQ(e.where().column, 9);
      EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
    }
  };
  expect("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "line 6: vertex index 7 out of range");
  expect("OFF\n3 1 0\n0 0 0\n1 0 x\n", "line 4: expected a vertex coordinate, found 'x'");
  expect("OFF\n3 1 0\n0 0 0\n", "end of file");
  expect("PLY\n", "unknown shape type");
  expect("OFF\n0 0 0\n", "vertex count 0 out of range");
}

TEST(MeshReader, DefiningPointsOfPrimitives) {
  Shape box;
  box.kind = ShapeKind::kBox;
  box.points = {V(0, 0, 0), V(1, 2, 3)};
  const auto corners = DefiningPoints(box);
  ASSERT_EQ(corners.size(), 8u);
  EXPECT_EQ(corners[1], V(0, 2, 0));
  EXPECT_EQ(corners[7], V(1, 0, 3));
  Shape prism;
  prism.kind = ShapeKind::kPrism;
  prism.points = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)};
  prism.height = 2;
  EXPECT_EQ(DefiningPoints(prism)[5], V(0, 1, 2));
}

TEST(MeshReader, WorldBodiesShareOneMeshPerFile) {
  TempDir dir;
  dir.Write("m/cube.off", testing::CubeOff());
  dir.Write("m/tri.stl", Stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}));
  dir.Write("m/cyl", "CYLINDER 0.2 0 0 0 0 0 1\n");  // no extension: extended OFF
  dir.Write("m/tri.coff", "COFF\n3 1 0\n0 0 0 1 0 0 1\n2 0 0 1 0 0 1\n0 2 0 1 0 0 1\n3 0 1 2\n");
  const std::string world = dir.Write(
      "w.world",
      "[LINKS] g : body \"m/cube.off\"\n a : body \"m/cube.off\" decoration body \"m/tri.stl\"\n"
      "  body \"m/cyl\" body \"m/tri.coff\"\n"
      "[JOINTS] revolute: g 7 0 a 0:1 2:1\n");
  const World w = ReadWorldFile(world, Params{});
  const Shape& first = w.links[0].shapes[0];
  EXPECT_EQ(first.kind, ShapeKind::kMesh);
  EXPECT_EQ(first.mesh.get(), w.links[1].shapes[0].mesh.get());  // loaded once
  EXPECT_EQ(w.links[1].shapes[0].status, ShapeStatus::kDecoration);
  EXPECT_EQ(w.links[1].shapes[1].mesh->faces.size(), 1u);
  const Shape& cyl = w.links[1].shapes[2];
  EXPECT_EQ(cyl.kind, ShapeKind::kCylinder);
  EXPECT_DOUBLE_EQ(cyl.radius, 0.2);
  EXPECT_EQ(cyl.mesh_file, dir.Path("m/cyl"));
  EXPECT_EQ(w.links[1].shapes[3].mesh->vertices[2], V(0, 2, 0));
  EXPECT_EQ(w.joints[0].points[0], V(1, 1, 1));  // cube vertex 7
  EXPECT_EQ(w.joints[0].points[2], V(1, 0, 0));  // body 0 vertex 1
  EXPECT_EQ(w.joints[0].points[3], V(0, 0, 1));  // body 2 (the cylinder) end 1
}

TEST(MeshReader, MissingAndUnsupportedFilesInAWorld) {
  testing::ExpectErrorAt("[LINKS] g\n a : sphere 1 (0,0,0)\n  @body \"nowhere.off\"\n",
                         "not found");
  testing::ExpectErrorAt("[LINKS] g : @body \"model.obj\"\n", "unsupported format");
  TempDir dir;
  dir.Write("broken.off", "OFF\n1 1 0\n0 0 0\n3 0 0 0\n");  // faces may repeat a vertex
  dir.Write("bad.off", "OFF\n1 1 0\n0 0\n");
  EXPECT_NO_THROW(ReadWorldFile(dir.Write("ok.world", "[LINKS] g : body \"broken.off\"\n"), {}));
  try {
    ReadWorldFile(dir.Write("b.world", "[LINKS] g : sphere 1 (0,0,0) body \"bad.off\"\n"), {});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 30);
    EXPECT_NE(e.message().find("line 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cuik::world
