#include <gtest/gtest.h>
#include "world/world_reader.h"
TEST(WorldSmoke, Parses) {
  auto w = cuik::world::ParseWorld("[LINKS] a b : box (0,0,0) (1,1,1)\n[JOINTS] revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)", "t.world", {});
  EXPECT_EQ(w.links.size(), 2u);
}
