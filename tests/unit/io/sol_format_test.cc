#include "io/sol_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

// The text the writer printed before it used to_chars: printf's %.12g, moved outwards while it
// rounds inwards. Files must not change with the faster writer.
std::string PrintfBound(double x, bool lower) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  double shifted = x;
  for (int attempt = 0; attempt < 4; ++attempt) {
    std::snprintf(buf, sizeof buf, "%.12g", shifted);
    const double back = std::strtod(buf, nullptr);
    if (lower ? back <= x : back >= x) return buf;
    const double unit = std::max(std::fabs(x) * 1e-12, 1e-300);
    shifted = lower ? shifted - unit : shifted + unit;
  }
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

TEST(SolFormatTest, BoundsAreTheCharactersPrintfPrinted) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-100, 100);
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-300, -4.9e-324, 1e300, 123456789012.5,
                            3.14159265358979, 1.0 / 3, 2.0 / 3, 9.999999999995, 99999999999.95};
  for (int i = 0; i < 100000; ++i)
    xs.push_back(u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20));
  // Doubles one ulp from a 12-digit decimal, where the rounding direction decides the text.
  for (int i = 0; i < 20000; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.11e", u(rng));
    const double d = std::strtod(buf, nullptr);
    xs.push_back(std::nextafter(d, INFINITY));
    xs.push_back(std::nextafter(d, -INFINITY));
  }
  for (double x : xs) {
    ASSERT_EQ(FormatBound(x, true), PrintfBound(x, true)) << x;
    ASSERT_EQ(FormatBound(x, false), PrintfBound(x, false)) << x;
  }
}

TEST(SolFormatTest, BoxLineHasTheOriginalsLayout) {
  System s;
  s.variables.resize(2);
  s.variables[0].name = "x";
  s.variables[0].kind = VariableKind::kSystem;
  s.variables[1].name = "y";
  s.variables[1].kind = VariableKind::kSecondary;
  ReportedBox b;
  b.box = {Interval(0.25, 0.5), Interval(-1.0 / 3, 2.0 / 3)};
  b.error = 1.25e-7;
  b.seconds = 0.123456789;
  b.verified = true;
  EXPECT_EQ(FormatSolBoxLine(s, b, 7),
            "7 (err:1.25e-07 tm:0.123457):<S> { 2 x[0.25,0.5] y[-0.333333333334,0.666666666667] }");
  b.verified = false;
  b.lp_error = true;
  s.search = SearchOrder::kMinimize;
  b.criterion = 42;
  EXPECT_EQ(FormatSolBoxLine(s, b, 1),
            "E 1 (err:1.25e-07 min:42 tm:0.123457):{ 2 x[0.25,0.5] y[-0.333333333334,0.666666666667] }");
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
