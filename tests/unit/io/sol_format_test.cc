#include "io/sol_format.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "diag/diagnostic.h"

namespace cuik {
namespace {

TEST(SolFormatTest, BoundsAreRoundedOutwards) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int i = 0; i < 10000; ++i) {
    const double x = u(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10);
    EXPECT_LE(std::strtod(FormatBound(x, true).c_str(), nullptr), x);
    EXPECT_GE(std::strtod(FormatBound(x, false).c_str(), nullptr), x);
  }
  EXPECT_EQ(FormatBound(0.5, true), "0.5");
  EXPECT_EQ(FormatBound(INFINITY, false), "inf");
}

TEST(SolFormatTest, ParsesGroupsAndSkipsEverythingElse) {
  const std::string text =
      "header text\n1 (err:0 tm:0):<S> { 2 x[0.5,0.6] y[-1,1] }\n"
      "E 2 (err:1e-3 tm:0.1):{ 2 [1,2] [3,inf] }\nEND\n";
  const auto boxes = ParseSolBoxes(text, "t.sol");
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_TRUE(boxes[0].verified);
  EXPECT_FALSE(boxes[1].verified);
  EXPECT_EQ(boxes[0].names[0], "x");
  EXPECT_EQ(boxes[0].box[1], Interval(-1, 1));
  EXPECT_EQ(boxes[1].names[0], "");
  EXPECT_TRUE(std::isinf(boxes[1].box[1].hi));
}

TEST(SolFormatTest, MalformedGroupReportsLineAndColumn) {
  try {
    ParseSolBoxes("ok\n{ 2 x[0,1] y[0;1] }\n", "bad.sol");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 15);
    EXPECT_NE(std::string(e.what()).find("bad.sol:2:15"), std::string::npos);
  }
  EXPECT_THROW(ParseSolBoxes("{ -3 }", "n.sol"), InputError);
  EXPECT_THROW(ParseSolBoxes("{ 1 x[0,1]", "n.sol"), InputError);
}

}  // namespace
}  // namespace cuik
