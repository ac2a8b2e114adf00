// The four-bar example of FORMATS.md §2.4, read from tests/unit/world/data.
#include <gtest/gtest.h>

#include <numbers>

#include "world/world_reader.h"

namespace cuik::world {
namespace {

TEST(WorldExample, FourBarOfTheFormatDocument) {
  const std::string path = std::string(CUIK_SOURCE_DIR) + "/tests/unit/world/data/fourbar.world";
  const World w = ReadWorldFile(path, Params{});
  ASSERT_EQ(w.links.size(), 4u);
  EXPECT_EQ(w.links[0].name, "base");
  EXPECT_EQ(w.links[0].shapes[0].kind, ShapeKind::kMesh);
  EXPECT_EQ(w.links[0].shapes[0].mesh->vertices.size(), 8u);
  EXPECT_DOUBLE_EQ(w.links[0].shapes[0].color.r, 0.7);
  EXPECT_DOUBLE_EQ(w.links[1].shapes[0].color.r, 0.8);  // the crank colour
  EXPECT_EQ(w.links[3].shapes[1].status, ShapeStatus::kDecoration);
  EXPECT_DOUBLE_EQ(w.links[3].shapes[1].radius, 0.1);
  ASSERT_EQ(w.joints.size(), 4u);
  const Joint& crank = w.joints[0];
  EXPECT_TRUE(crank.has_range);
  EXPECT_DOUBLE_EQ(crank.range.hi, std::numbers::pi / 2);
  EXPECT_EQ(crank.reference[0], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(crank.reference[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(crank.avoid_limits);
  EXPECT_EQ(w.joints[3].points[2], Eigen::Vector3d(2.2, 0, 0));
  EXPECT_EQ(w.joints[3].points[3], Eigen::Vector3d(2.2, 0, 1));
  ASSERT_EQ(w.collisions.size(), 1u);
  EXPECT_EQ(w.collisions[0], (CollisionPair{2, 0, true}));
}

}  // namespace
}  // namespace cuik::world
