// Malformed `.world` inputs: each is an InputError at the position marked '@' (file:line:column)
// with a message naming the problem; size limits fail cleanly.
#include <gtest/gtest.h>

#include <string>

#include "world/world_reader.h"
#include "world_test_util.h"

namespace cuik::world {
namespace {

using testing::ExpectErrorAt;

const std::string kAB = "[LINKS] a : box (0,0,0) (1,1,1)\n b : cylinder 0.1 (0,0,0) (0,0,1)\n";
const std::string kJ = kAB + "[JOINTS]\n";

struct Bad {
  std::string text;
  std::string fragment;
};

TEST(WorldErrors, TableOfMalformedInputs) {
  const Bad table[] = {
      // lexical
      {"[LINKS] a : body @\"abc\n", "unterminated string"},
      {"[LINKS] a @{\n", "unexpected character '{'"},
      {"[LINKS] a : box (0,0,0) (1,1,1)\n@/* never closed", "unterminated comment"},
      // structure and names
      {"@a : box (0,0,0) (1,1,1)\n", "expected a section header"},
      {"@[LINKZ] a\n", "unknown section"},
      {"@[CONSTANTS] x := 1\n", "no link"},
      {"[LINKS] a @a\n", "already the name of a link"},
      {"[CONSTANTS] k := 1\n[LINKS] @k\n", "already defined as a constant"},
      {"[CONSTANTS] k := 1 @k := 2\n", "already defined"},
      {"[LINKS] a [OBSTACLES] @a : sphere 1 (0,0,0)\n", "already the name of a link"},
      {"[LINKS] @box (0,0,0) (1,1,1)\n", "keyword 'box'"},
      {"[CONSTANTS] @pi := 3\n", "reserved keyword"},
      {"[LINKS] a@::b\n", "cannot contain '::'"},
      {"[LINKS] a : sphere @q (0,0,0)\n", "unknown constant 'q'"},
      {"[LINKS] a : sphere PARAMETER(@FOO) (0,0,0)\n", "unknown parameter"},
      {"[LINKS] a : sphere 1 (0,0@)\n", "expected ','"},
      // shapes
      {"[LINKS] a : @box (1,0,0) (0,1,1)\n", "corners must be ordered"},
      {"[LINKS] a : box @3 (1,1,1)\n", "only be used in joints"},
      {"[LINKS] a : box (0,0,0) (1,1,1) red @blue\n", "repeated"},
      {"[LINKS] a : sphere 1 (0,0,0) granularity @1.5\n", "granularity"},
      {"[LINKS] a : @sphere -1 (0,0,0)\n", "must not be negative"},
      {"[LINKS] a : @cylinder 1 (0,0,0) (0,0,0)\n", "zero length"},
      {"[LINKS] a : segments (0,0,0 @1,0,0)\n", "expected ')'"},
      {"[LINKS] a : mass 1 @mass 2\n", "given twice"},
      {"[LINKS] a : mass 1 @sphere 1 (0,0,0)\n", "must come before its mass"},
      {"[LINKS] a : inertia matrix @cylinder_x 2,1,1\n", "inner radius"},
      // joints
      {kJ + "revolute: a (0,0,0) (0,0,1) @zz (0,0,0) (0,0,1)\n", "unknown link 'zz'"},
      {kJ + "@hinge: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n", "expected a joint"},
      {kJ + "revolute: a (0,0,0) @b (0,0,0) (0,0,1)\n", "expected a point"},
      {kJ + "spherical: a (0,0,0) @(1,0,0) b (0,0,0)\n", "expected a link name"},
      {kJ + "revolute: a @+(0,0,1) (0,0,0) b (0,0,0) (0,0,1)\n", "needs a previous point"},
      {kJ + "revolute: a (0,0,0) @(0,0,0) b (0,0,0) (0,0,1)\n", "zero length"},
      {kJ + "@revolute: a (0,0,0) (0,0,1) a (0,0,0) (0,0,1)\n", "two different links"},
      {kJ + "revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1) reference @(1,0,1) (1,0,0)\n",
       "not perpendicular"},
      {kJ + "revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1) reference (1,0,0) @+(0,0,0)\n",
       "null reference"},
      {kJ + "revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1) range @[1,0] (1,0,0) (1,0,0)\n",
       "empty range"},
      {kJ + "prismatic: a (0,0,0) (1,0,0) b (0,0,0) (1,0,0) @velocity 1\n", "needs 'range"},
      {kJ + "prismatic: a (0,0,0) (1,0,0) b (0,0,0) (1,0,0) range [0,1]\n"
            "@crevolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n",
       "must follow a revolute"},
      {kJ + "revolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n"
            "@crevolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n",
       "with limits"},
      {kJ + "@crevolute: a (0,0,0) (0,0,1) b (0,0,0) (0,0,1)\n", "must follow a revolute"},
      {kJ + "revolute: a @9 (0,0,1) b (0,0,0) (0,0,1)\n", "no vertex 9"},
      {kJ + "revolute: a 0 (0,0,1) b 0:@5 (0,0,1)\n", "no vertex 5"},
      {kJ + "revolute: a 0 (0,0,1) b @2:0 (0,0,1)\n", "no body 2"},
      {kJ + "spherical: a (0,0,0) b (0,0,0) range @[-1] (1,0,0) (1,0,0)\n", "negative"},
      {kJ + "fix: a b @Tr(2,0,0,0; 0,1,0,0; 0,0,1,0)\n", "rigid transform"},
      {kJ + "fix: a b Tx(1)*@Foo(1)\n", "expected a transform"},
      {kJ + "in_patch: a (0,0,0) (0,0,1) b (0,0,0) (1,0,0) (0,1,0) @[COLLISIONS]\n",
       "expected a point"},
      // legs
      {kJ + "sph_sph l : a (0,0,0) b (0,0,0) radius 0.1 @[OBSTACLES]\n", "needs 'length L'"},
      {kJ + "sph_sph l : a (0,0,0) b (0,0,0) length 1 @range [1,2]\n", "not an option"},
      {kJ + "sph_prs_sph l : a (0,0,0) b (0,0,0) range [1,2]\n@", "needs 'radius r'"},
      {kJ + "spring l : a (0,0,0) b (0,0,0) range [1,2] radius 1 rest 1 @rest 2\n", "repeated"},
      {kJ + "xyspring l : a (0,0,0) b @(0,0,1) range [1,2] radius 1\n", "XY plane"},
      {kJ + "sph_sph @a : a (0,0,0) b (0,0,0) length 1 radius 1\n", "already the name"},
      {kJ + "c_cable c : a (0,0,0) b (0,0,0) radius 1 @velocity 2\n", "not an option"},
      // collisions
      {kAB + "[COLLISIONS] check: @zz, a\n", "unknown link 'zz'"},
      {kAB + "[COLLISIONS] check: a, @zz\n", "unknown link or obstacle"},
      {kAB + "[COLLISIONS] check: @zz\n", "unknown obstacle"},
      {kAB + "[COLLISIONS] check: a, @a\n", "against itself"},
      {kAB + "[COLLISIONS] check: @connected\n", "only 'do not check: connected'"},
      {kAB + "[COLLISIONS] do @check: all\n", "expected 'NOT'"},
      {kAB + "[COLLISIONS] @verify: all\n", "expected 'check:'"},
      // includes and equations
      {kAB + "[INCLUDE] p : @\"missing.world\"\n", "not found"},
      {kAB + "[INCLUDE] @box : \"x.world\"\n", "reserved keyword"},
      {kAB + "[EQUATIONS] eqfile : @\"none.cuik\"\n", "not found"},
      {kAB + "[EQUATIONS] @file : \"none.cuik\"\n", "expected 'eqfile"},
  };
  for (const Bad& b : table) ExpectErrorAt(b.text, b.fragment);
}

TEST(WorldErrors, OnlyOneEquationsFile) {
  testing::TempDir dir;
  const std::string eq = dir.Write("e.cuik", "% x\n");
  ExpectErrorAt("[LINKS] a\n[EQUATIONS] eqfile : \"" + eq + "\"\n@eqfile : \"" + eq + "\"\n",
                "only one equations file");
}

TEST(WorldErrors, SizeLimits) {
  std::string many = "[LINKS]\n";
  for (int i = 0; i < kMaxLinks; ++i) many += " l" + std::to_string(i) + "\n";
  EXPECT_EQ(testing::Parse(many).links.size(), static_cast<size_t>(kMaxLinks));
  ExpectErrorAt(many + " @one_more\n", "too many links");
  const std::string huge(kMaxWorldFileBytes + 1, ' ');
  EXPECT_THROW(testing::Parse(huge), InputError);
  std::string nested = "[LINKS] a : sphere ";
  for (int i = 0; i < 300; ++i) nested += "(";
  EXPECT_THROW(testing::Parse(nested + "1"), InputError);
}

}  // namespace
}  // namespace cuik::world
