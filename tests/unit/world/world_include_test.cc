// [INCLUDE]: prefixes, `::` references, nested includes, path resolution, cycles and limits.
#include <gtest/gtest.h>

#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::TempDir;

TEST(WorldInclude, PrefixesAndReferencesAcrossLevels) {
  TempDir dir;
  dir.Write("sub/deeper/deep.world", "[CONSTANTS] k := 3\n[LINKS] d : sphere k (0,0,0)\n");
  dir.Write("sub/mesh.off", testing::CubeOff());
  dir.Write("sub/inc.world",
            "[CONSTANTS] r := 0.5\n"
            "[INCLUDE] q : \"deeper/deep.world\"\n"  // relative to sub/
            "[LINKS] x : body \"mesh.off\" sphere q::k*r (0,0,0)\n"
            "[JOINTS] revolute: x (0,0,0) (0,0,1) q::d (0,0,0) (0,0,1)\n");
  const std::string main =
      dir.Write("main.world",
                "[LINKS] g\n"
                "[INCLUDE] p : \"sub/inc.world\"\n"
                "[CONSTANTS] r := 7\n"  // no clash with p__r
                "[JOINTS] fix: g p::x Tx(p::r)\n spherical: g (0,0,0) p::q::d (0,0,0)\n");
  const World w = ReadWorldFile(main, Params{});
  ASSERT_EQ(w.links.size(), 3u);
  EXPECT_EQ(w.links[1].name, "p__q__d");
  EXPECT_EQ(w.links[2].name, "p__x");
  EXPECT_DOUBLE_EQ(w.links[1].shapes[0].radius, 3);
  EXPECT_DOUBLE_EQ(w.links[2].shapes[1].radius, 1.5);
  EXPECT_EQ(w.links[2].shapes[0].mesh_file, dir.Path("sub/mesh.off"));
  ASSERT_EQ(w.joints.size(), 3u);
  EXPECT_EQ(w.joints[0].link_a, 2);  // x - q::d inside the include
  EXPECT_EQ(w.joints[0].link_b, 1);
  EXPECT_DOUBLE_EQ(w.joints[1].transform.translation().x(), 0.5);
  EXPECT_EQ(w.joints[2].link_b, 1);
  std::vector<std::string> constants;
  for (const auto& [name, value] : w.constants) constants.push_back(name);
  EXPECT_EQ(constants, (std::vector<std::string>{"p__r", "p__q__k", "r"}));
  EXPECT_EQ(w.links[1].where.file, dir.Path("sub/deeper/deep.world"));
}

TEST(WorldInclude, FilesFallBackToTheTopLevelFolder) {
  TempDir dir;
  dir.Write("top.off", testing::CubeOff());  // only next to the top-level world, as the original
  dir.Write("lib/part.world", "[LINKS] x : body \"top.off\"\n");
  const std::string main = dir.Write("main.world", "[LINKS] g\n[INCLUDE] p : \"lib/part.world\"\n");
  const World w = ReadWorldFile(main, Params{});
  EXPECT_EQ(w.links[1].shapes[0].mesh_file, dir.Path("top.off"));
}

void ExpectFileError(const std::string& path, const std::string& file, int line, int column,
                     const std::string& fragment) {
  try {
    ReadWorldFile(path, Params{});
    ADD_FAILURE() << "no error reading " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, column) << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(WorldInclude, CyclesMissingFilesAndRepeatedPrefixes) {
  TempDir dir;
  const std::string a = dir.Write("a.world", "[LINKS] g\n[INCLUDE] b : \"b.world\"\n");
  const std::string b = dir.Write("b.world", "[LINKS] y\n[INCLUDE]\n  a : \"a.world\"\n");
  ExpectFileError(a, b, 3, 7, "include cycle");
  const std::string missing = dir.Write("m.world", "[LINKS] g\n[INCLUDE] p : \"nope.world\"\n");
  ExpectFileError(missing, missing, 2, 15, "not found");
  const std::string twice =
      dir.Write("t.world", "[LINKS] g\n[INCLUDE] p : \"b2.world\"\n p : \"b2.world\"\n");
  dir.Write("b2.world", "[LINKS] z\n");
  ExpectFileError(twice, twice, 3, 2, "already used");
  // An error inside an included file is located there and says where it was included.
  dir.Write("bad.world", "[LINKS] z : box (1,0,0) (0,1,1)\n");
  const std::string outer = dir.Write("o.world", "[LINKS] g\n[INCLUDE] p : \"bad.world\"\n");
  try {
    ReadWorldFile(outer, Params{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir.Path("bad.world"));
    EXPECT_NE(e.message().find("included at " + outer + ":2:15"), std::string::npos) << e.what();
  }
}

TEST(WorldInclude, DepthLimit) {
  TempDir dir;
  for (int i = 0; i <= kMaxIncludeDepth + 1; ++i)
    dir.Write("w" + std::to_string(i) + ".world",
              "[LINKS] l\n[INCLUDE] p : \"w" + std::to_string(i + 1) + ".world\"\n");
  try {
    ReadWorldFile(dir.Path("w0.world"), Params{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("nested too deeply"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cuik::world
