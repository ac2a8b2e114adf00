// Parse-time evaluation of constant expressions, through [CONSTANTS] of a .cuik file.
#include "expr/constant_expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "expr/cuik_parser.h"

namespace cuik {
namespace {

// Value of `expr` as the range bound of a variable (through the real parser).
double Eval(const std::string& expr, const std::string& constants = "") {
  const System s =
      ParseCuik("[CONSTANTS] " + constants + " k__ := " + expr + "\n[SYSTEM VARS] x : [k__, k__]",
                "c.cuik", Params{});
  return s.variables.at(0).range.lo;
}

TEST(ConstantExpression, ArithmeticAndPrecedence) {
  EXPECT_EQ(Eval("1 + 2 * 3"), 7.0);
  EXPECT_EQ(Eval("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(Eval("-2^2"), -4.0);
  EXPECT_EQ(Eval("2^3^2"), 512.0);
  EXPECT_EQ(Eval("2^0.5"), std::sqrt(2.0));
  EXPECT_EQ(Eval("4^-1"), 0.25);
  EXPECT_EQ(Eval("2^-2"), 0.25);
  EXPECT_EQ(Eval("10 / 4 - 1"), 1.5);
  EXPECT_EQ(Eval("- - + 3"), 3.0);
  EXPECT_EQ(Eval("8 - 2 - 1"), 5.0);
  EXPECT_EQ(Eval("PI"), std::numbers::pi);
  EXPECT_EQ(Eval("pi/2"), std::numbers::pi / 2);
  EXPECT_TRUE(std::isinf(Eval("INF")));
}

TEST(ConstantExpression, ComparisonsAndTernary) {
  EXPECT_EQ(Eval("1 < 2"), 1.0);
  EXPECT_EQ(Eval("1 > 2"), 0.0);
  EXPECT_EQ(Eval("2 <= 2"), 1.0);
  EXPECT_EQ(Eval("3 >= 4"), 0.0);
  EXPECT_EQ(Eval("3 == 3"), 1.0);
  EXPECT_EQ(Eval("3 != 3"), 0.0);
  EXPECT_EQ(Eval("(1 < 2 ? 10 : 20)"), 10.0);
  EXPECT_EQ(Eval("(0 ? 10 : 1 ? 30 : 40)"), 30.0);
}

TEST(ConstantExpression, EveryFunction) {
  EXPECT_EQ(Eval("sin(0.3)"), std::sin(0.3));
  EXPECT_EQ(Eval("cos(0.3)"), std::cos(0.3));
  EXPECT_EQ(Eval("tan(0.3)"), std::tan(0.3));
  EXPECT_EQ(Eval("cot(0.3)"), 1.0 / std::tan(0.3));
  EXPECT_EQ(Eval("asin(0.3)"), std::asin(0.3));
  EXPECT_EQ(Eval("acos(0.3)"), std::acos(0.3));
  EXPECT_EQ(Eval("atan(0.3)"), std::atan(0.3));
  EXPECT_EQ(Eval("atan2(1, -1)"), std::atan2(1.0, -1.0));
  EXPECT_EQ(Eval("exp(0.3)"), std::exp(0.3));
  EXPECT_EQ(Eval("sqrt(2)"), std::sqrt(2.0));
  EXPECT_EQ(Eval("abs(-2.5)"), 2.5);
  EXPECT_EQ(Eval("pwp(-3)"), 9.0);
  EXPECT_EQ(Eval("pwp(3)"), 0.0);
  EXPECT_EQ(Eval("SQRT(ABS(-16)) + Cos(0)"), 5.0);
}

TEST(ConstantExpression, EarlierConstants) { EXPECT_EQ(Eval("a*b", "a := 2 b := a + 1"), 6.0); }

void ExpectError(const std::string& expr, int column, const std::string& fragment) {
  try {
    Eval(expr);
    FAIL() << "no error for " << expr;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1) << expr;
    EXPECT_EQ(e.where().column, 20 + column) << expr << ": " << e.what();
    EXPECT_NE(e.message().find(fragment), std::string::npos) << e.what();
  }
}

TEST(ConstantExpression, DomainErrorsAreLocated) {
  // The expression starts at column 21 of "[CONSTANTS]  k__ := ".
  ExpectError("sqrt(-1)", 1, "negative");
  ExpectError("1/0", 2, "division by zero");
  ExpectError("2 + acos(2)", 5, "outside [-1, 1]");
  ExpectError("asin(-1.5)", 1, "outside [-1, 1]");
  ExpectError("0^-1", 2, "division by zero");
  ExpectError("(-8)^0.5", 5, "undefined");
  ExpectError("exp(1000)", 1, "out of range");
  ExpectError("INF - INF", 5, "undefined");
  ExpectError("cot(0)", 1, "division by zero");
  ExpectError("unknown_c + 1", 1, "unknown constant");
  ExpectError("(1 ? 2 3)", 8, "expected ':'");
  ExpectError("sin 1", 5, "expected '('");
  ExpectError("atan2(1)", 8, "expected ','");
}

TEST(ConstantExpression, NestingDepthIsLimited) {
  const std::string deep_ok = std::string(150, '(') + "1" + std::string(150, ')');
  EXPECT_EQ(Eval(deep_ok), 1.0);
  const std::string too_deep = std::string(300, '(') + "1" + std::string(300, ')');
  try {
    Eval(too_deep);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("nested too deeply"), std::string::npos);
    EXPECT_EQ(e.where().line, 1);
  }
  std::string minus(5000, '-');
  EXPECT_THROW(Eval(minus + "1"), InputError);
}

TEST(ConstantExpression, ParamDialectHasLogicAndLog) {
  ExpressionDialect d;
  d.param_language = true;
  d.resolve = [](TokenStream& ts, const Token& t) -> double { ts.Fail(t, "unknown"); };
  const auto eval = [&](std::string_view text) {
    TokenStream ts(text, "p");
    return ConstantExpressionParser(ts, d).Parse();
  };
  EXPECT_EQ(eval("TRUE AND NOT FALSE"), 1.0);
  EXPECT_EQ(eval("OFF OR ON"), 1.0);
  EXPECT_EQ(eval("1 < 2 AND 3 < 2"), 0.0);
  EXPECT_EQ(eval("log(1)"), 0.0);
  EXPECT_THROW(eval("2 AND 1"), InputError);
  EXPECT_THROW(eval("log(0)"), InputError);
  EXPECT_THROW(eval("abs(1)"), InputError);  // not a .param function
  EXPECT_TRUE(IsExpressionFunction("log", true));
  EXPECT_FALSE(IsExpressionFunction("log", false));
  EXPECT_TRUE(IsExpressionFunction("ATAN2", false));
}

}  // namespace
}  // namespace cuik
