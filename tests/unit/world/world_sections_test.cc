// [CONSTANTS], [LINKS], [OBSTACLES], [EQUATIONS]: values, shapes, colours, inertia, and the
// lexical rules (comments, case-insensitive keywords, sections in any order and repeated).
#include <gtest/gtest.h>

#include <numbers>

#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::Parse;
using testing::TempDir;

void ExpectColor(const Color& c, double r, double g, double b) {
  EXPECT_DOUBLE_EQ(c.r, r);
  EXPECT_DOUBLE_EQ(c.g, g);
  EXPECT_DOUBLE_EQ(c.b, b);
}

const char* kShapes = R"(
% comment
# another comment
// and another
/* a block
   comment */
[constants]
  a := 2
  b := a*3 + PARAMETER(sigma)   % SIGMA is 0.1 by default
  PRINT b
[LINKS]
  ground
  arm : 0.5*red BOX (0,0,0) +(1,2,3) granularity 3 hidden
        Sphere b (1,1,1) blue decoration
        cylinder 0.1 (0,0,0) (0,0,a)
        prism (0,0,0) (1,0,0) (0,1,0) 0.5 color(0.2,0.4,0.6)
        line (0,0,0) (1,1,1)
        segments (0,0,0; 1,0,0; 1,1,a) red+green
        mass 2 inertia matrix box 1,2,3 inertial frame Tx(1)*Ry(pi/2)
  tip - sphere 0.1 (0,0,0)
[OBSTACLES]
  wall : box (0,0,0) (1,1,1) black
  glass : sphere 1 (5,5,5) decoration
[LINKS]
  late
)";

TEST(WorldSections, ConstantsShapesAndColours) {
  const World w = Parse(kShapes);
  ASSERT_EQ(w.constants.size(), 2u);
  EXPECT_EQ(w.constants[0].first, "a");
  EXPECT_DOUBLE_EQ(w.constants[1].second, 6.1);
  ASSERT_EQ(w.links.size(), 4u);
  EXPECT_EQ(w.links[0].name, "ground");
  EXPECT_TRUE(w.links[0].shapes.empty());
  EXPECT_EQ(w.links[3].name, "late");  // a repeated [LINKS] section appends

  const Link& arm = w.links[1];
  ExpectColor(arm.color, 0.5, 0, 0);
  ASSERT_EQ(arm.shapes.size(), 6u);
  const Shape& box = arm.shapes[0];
  EXPECT_EQ(box.kind, ShapeKind::kBox);
  EXPECT_EQ(box.points[1], Eigen::Vector3d(1, 2, 3));  // +() offset from the first corner
  EXPECT_EQ(box.granularity, 3);
  EXPECT_EQ(box.status, ShapeStatus::kHidden);
  EXPECT_TRUE(box.Collides());
  ExpectColor(box.color, 0.5, 0, 0);  // the link colour by default
  const Shape& sphere = arm.shapes[1];
  EXPECT_EQ(sphere.kind, ShapeKind::kSphere);
  EXPECT_DOUBLE_EQ(sphere.radius, 6.1);
  EXPECT_EQ(sphere.points[0], Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(sphere.status, ShapeStatus::kDecoration);
  EXPECT_FALSE(sphere.Collides());
  ExpectColor(sphere.color, 0, 0, 1);
  EXPECT_EQ(arm.shapes[2].kind, ShapeKind::kCylinder);
  EXPECT_EQ(arm.shapes[2].points[1], Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(arm.shapes[3].kind, ShapeKind::kPrism);
  EXPECT_DOUBLE_EQ(arm.shapes[3].height, 0.5);
  ExpectColor(arm.shapes[3].color, 0.2, 0.4, 0.6);
  EXPECT_EQ(arm.shapes[4].kind, ShapeKind::kLine);
  EXPECT_FALSE(arm.shapes[4].Collides());
  const Shape& segments = arm.shapes[5];
  EXPECT_EQ(segments.kind, ShapeKind::kSegments);
  ASSERT_EQ(segments.points.size(), 3u);
  EXPECT_EQ(segments.points[2], Eigen::Vector3d(1, 1, 2));
  ExpectColor(segments.color, 1, 1, 0);

  EXPECT_DOUBLE_EQ(arm.mass, 2);
  EXPECT_NEAR(arm.inertia(0, 0), 2.0 / 12 * (4 + 9), 1e-12);
  EXPECT_NEAR(arm.inertia(1, 1), 2.0 / 12 * (1 + 9), 1e-12);
  EXPECT_NEAR(arm.inertia(2, 2), 2.0 / 12 * (1 + 4), 1e-12);
  EXPECT_EQ(arm.inertia(0, 1), 0.0);
  EXPECT_TRUE(arm.inertial_frame.translation().isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(arm.inertial_frame.linear().isApprox(
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix()));

  EXPECT_FALSE(arm.end_effector);
  EXPECT_TRUE(w.links[2].end_effector);
  ExpectColor(w.links[2].shapes[0].color, 0.5, 0.5, 0);  // default link colour

  ASSERT_EQ(w.obstacles.size(), 2u);
  EXPECT_EQ(w.obstacles[0].name, "wall");
  ExpectColor(w.obstacles[0].shape.color, 0, 0, 0);
  EXPECT_EQ(w.obstacles[1].shape.status, ShapeStatus::kDecoration);
  EXPECT_TRUE(w.collisions.empty());  // nothing is checked by default
  EXPECT_EQ(w.links[1].where.line, 13);
  EXPECT_EQ(w.links[1].where.column, 3);
}

TEST(WorldSections, ColourArithmetic) {
  const World w = Parse(
      "[LINKS] g\n"
      " l : sphere 1 (0,0,0) 0.5*red+blue sphere 1 (0,0,0) red+0.5*blue\n"
      "     sphere 1 (0,0,0) 2*white sphere 1 (0,0,0) grey sphere 1 (0,0,0) purple+cyan\n");
  const auto& s = w.links[1].shapes;
  ExpectColor(s[0].color, 0.5, 0, 0.5);  // k* scales the whole sum on its right
  ExpectColor(s[1].color, 1, 0, 0.5);
  ExpectColor(s[2].color, 1, 1, 1);  // clamped to [0, 1]
  ExpectColor(s[3].color, 0.7, 0.7, 0.7);
  ExpectColor(s[4].color, 1, 1, 1);
}

TEST(WorldSections, InertiaShortcutsUseTheDeclaredMass) {
  const World w = Parse(
      "[LINKS] g\n"
      " a : mass 3 inertia matrix rod_x 2\n"
      " b : mass 2 inertia matrix solid sphere 0.5\n"
      " c : mass 1 inertia matrix cylinder_z 1,2,3\n"
      " d : mass 4 inertia matrix solid cylinder_y 1,2\n"
      " e : inertia matrix 1,2,3,4,5,6\n"
      " f : mass 5 inertia matrix sphere 1\n"
      " h : mass 5 inertia matrix ellipsoid 1,2,3\n");
  EXPECT_NEAR(w.links[1].inertia(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(w.links[1].inertia(1, 1), 3.0 * 4 / 12, 1e-12);
  EXPECT_NEAR(w.links[2].inertia(2, 2), 0.4 * 2 * 0.25, 1e-12);
  EXPECT_NEAR(w.links[3].inertia(2, 2), 0.5 * (1 + 4), 1e-12);
  EXPECT_NEAR(w.links[3].inertia(0, 0), (3 * (1 + 4) + 9) / 12.0, 1e-12);
  EXPECT_NEAR(w.links[4].inertia(1, 1), 4 * 0.5, 1e-12);
  EXPECT_NEAR(w.links[4].inertia(0, 0), 4 * (3 + 4) / 12.0, 1e-12);
  Eigen::Matrix3d expected;
  expected << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  EXPECT_EQ(w.links[5].inertia, expected);
  EXPECT_NEAR(w.links[6].inertia(0, 0), 2.0 / 3 * 5, 1e-12);
  EXPECT_NEAR(w.links[7].inertia(0, 0), 5.0 / 5 * (4 + 9), 1e-12);
}

TEST(WorldSections, SectionsInAnyOrderAndRepeated) {
  const World w = Parse(
      "[OBSTACLES] o : sphere 1 (0,0,0)\n"
      "[CONSTANTS] r := 0.5\n"
      "[LINKS] g : sphere r (0,0,0)\n"
      "[CONSTANTS] s := r*2\n"
      "[OBSTACLES] p : sphere s (0,0,0)\n");
  ASSERT_EQ(w.obstacles.size(), 2u);
  EXPECT_EQ(w.obstacles[1].name, "p");
  EXPECT_DOUBLE_EQ(w.obstacles[1].shape.radius, 1.0);
  EXPECT_DOUBLE_EQ(w.links[0].shapes[0].radius, 0.5);
  ASSERT_EQ(w.constants.size(), 2u);
}

TEST(WorldSections, EquationsFileResolvedNextToTheWorld) {
  TempDir dir;
  dir.Write("eqs/extra.cuik", "% nothing\n");
  const std::string world =
      dir.Write("w.world", "[LINKS] g\n[EQUATIONS]\n eqfile : \"eqs/extra.cuik\"\n");
  const World w = ReadWorldFile(world, Params{});
  EXPECT_EQ(w.equations_file, dir.Path("eqs/extra.cuik"));
  EXPECT_EQ(w.equations_where.line, 3);
  EXPECT_EQ(w.source_file, world);
  EXPECT_NE(w.source_text.find("eqfile"), std::string::npos);
}

}  // namespace
}  // namespace cuik::world
