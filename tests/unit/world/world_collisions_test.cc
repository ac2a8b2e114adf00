// [COLLISIONS]: directive semantics on hand-made worlds, in order, with include-level scoping.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "world/collision_table.h"
#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::Parse;
using testing::TempDir;

// Pairs as readable names: "a-b" for links, "a|o" for a link against an obstacle.
std::set<std::string> Names(const World& w) {
  std::set<std::string> out;
  for (const CollisionPair& p : w.collisions)
    out.insert(w.links[p.link].name +
               (p.with_obstacle ? "|" + w.obstacles[p.other].name : "-" + w.links[p.other].name));
  return out;
}

const std::string kWorld =
    "[LINKS] g : box (0,0,0) (1,1,1)\n a : box (0,0,0) (1,1,1)\n b : box (0,0,0) (1,1,1)\n"
    " c : sphere 1 (0,0,0) decoration\n"
    "[JOINTS] revolute: g (0,0,0) (0,0,1) a (0,0,0) (0,0,1)\n"
    " revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n"
    "[OBSTACLES] o : box (5,5,5) (6,6,6)\n deco : box (7,7,7) (8,8,8) decoration\n"
    "[COLLISIONS]\n";

TEST(WorldCollisions, CheckAllSkipsGroundAgainstObstaclesAndDecorationObstacles) {
  const World w = Parse(kWorld + "check: all\n");
  EXPECT_EQ(Names(w),
            (std::set<std::string>{"g-a", "g-b", "g-c", "a-b", "a-c", "b-c", "a|o", "b|o", "c|o"}));
  // Sorted: link-link pairs first, then by link and other; link < other.
  for (size_t i = 1; i < w.collisions.size(); ++i) {
    const auto key = [](const CollisionPair& p) {
      return std::make_tuple(p.with_obstacle, p.link, p.other);
    };
    EXPECT_LT(key(w.collisions[i - 1]), key(w.collisions[i]));
  }
  for (const CollisionPair& p : w.collisions)
    if (!p.with_obstacle) {
      EXPECT_LT(p.link, p.other);
    }
}

TEST(WorldCollisions, DoNotCheckConnectedRemovesJointPairs) {
  const World w = Parse(kWorld + "check: all\ndo not check: connected\n");
  EXPECT_EQ(Names(w), (std::set<std::string>{"g-b", "g-c", "a-c", "b-c", "a|o", "b|o", "c|o"}));
}

TEST(WorldCollisions, NamedPairsAndPerObstacle) {
  const World w = Parse(kWorld +
                        "check: g, o\n"     // the ground never collides with obstacles
                        "check: a, deco\n"  // named pairs may list a decoration
                        "check: b, c\n"
                        "Do Not Check: b, c\n"
                        "check: c, a\n"
                        "check: deco\n"  // every link but the ground
                        "do not check: b, deco\n");
  EXPECT_EQ(Names(w), (std::set<std::string>{"a-c", "a|deco", "c|deco"}));
}

TEST(WorldCollisions, DirectivesApplyInOrder) {
  EXPECT_EQ(Names(Parse(kWorld + "check: a,b\ndo not check: all\n")), std::set<std::string>{});
  EXPECT_EQ(Names(Parse(kWorld + "do not check: all\ncheck: a,b\n")), std::set<std::string>{"a-b"});
  EXPECT_EQ(Names(Parse(kWorld + "check: selfcollisions\n")),
            (std::set<std::string>{"g-a", "g-b", "g-c", "a-b", "a-c", "b-c"}));
  EXPECT_EQ(Names(Parse(kWorld + "check: all\ndo not check: selfcollisions\ndo not check: o\n")),
            std::set<std::string>{});
}

TEST(WorldCollisions, LinksDeclaredAfterADirectiveAreUntouched) {
  const World w = Parse(kWorld + "check: all\n[LINKS] late : sphere 1 (0,0,0)\n");
  EXPECT_EQ(Names(w).count("late-g"), 0u);
  EXPECT_EQ(Names(w).count("g-late"), 0u);
  EXPECT_EQ(Names(w).size(), 9u);
}

TEST(WorldCollisions, BulkDirectivesOfAnIncludeOnlyTouchItsOwnElements) {
  TempDir dir;
  dir.Write("inc.world",
            "[LINKS] x : box (0,0,0) (1,1,1)\n y : box (0,0,0) (1,1,1)\n"
            "[OBSTACLES] io : box (3,3,3) (4,4,4)\n"
            "[COLLISIONS] check: all\n");
  const std::string main = dir.Write("main.world",
                                     "[LINKS] g : box (0,0,0) (1,1,1)\n m : box (0,0,0) (1,1,1)\n"
                                     "[OBSTACLES] mo : box (5,5,5) (6,6,6)\n"
                                     "[INCLUDE] p : \"inc.world\"\n"
                                     "[COLLISIONS] check: m, p::x\n");
  const World w = ReadWorldFile(main, Params{});
  EXPECT_EQ(Names(w), (std::set<std::string>{"p__x-p__y", "p__x|p__io", "p__y|p__io", "m-p__x"}));
  // At the top level the same directive covers everything declared so far.
  const std::string top = dir.Write(
      "top.world",
      "[LINKS] g : box (0,0,0) (1,1,1)\n[INCLUDE] p : \"inc.world\"\n[COLLISIONS] check: all\n");
  EXPECT_EQ(Names(ReadWorldFile(top, Params{})),
            (std::set<std::string>{"g-p__x", "g-p__y", "p__x-p__y", "p__x|p__io", "p__y|p__io"}));
}

TEST(CollisionTable, GrowsAndKeepsPairsSymmetric) {
  CollisionTable t;
  t.AddLink();
  t.AddLink();
  t.AddObstacle(false);
  t.SetLinkLink(1, 0, true);
  EXPECT_TRUE(t.LinkLink(0, 1));
  t.AddLink();  // new rows and columns start unchecked
  EXPECT_FALSE(t.LinkLink(2, 0));
  EXPECT_FALSE(t.LinkObstacle(2, 0));
  t.SetLinkObstacle(0, 0, true);
  EXPECT_FALSE(t.LinkObstacle(0, 0));
  t.SetObstacle(1, 0, true);
  EXPECT_TRUE(t.LinkObstacle(1, 0));
  EXPECT_TRUE(t.LinkObstacle(2, 0));
  t.AddObstacle(true);
  t.SetAll(0, 0, true);
  EXPECT_FALSE(t.LinkObstacle(1, 1));  // decoration obstacle
  EXPECT_EQ(t.Pairs().size(), 3u + 2u);
}

}  // namespace
}  // namespace cuik::world
