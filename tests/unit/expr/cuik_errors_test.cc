// Malformed .cuik inputs: every one is an InputError with the exact line and column; limits
// fail cleanly.
#include <gtest/gtest.h>

#include <string>

#include "expr/cuik_parser.h"

namespace cuik {
namespace {

struct BadInput {
  std::string text;
  int line;
  int column;
  std::string fragment;
};

const std::string kVars = "[SYSTEM VARS] x : [0, 1] y : [0, 1]\n[SYSTEM EQS]\n";
const std::string kVelocity =
    "[SYSTEM VARS] q : [0,1]\n[VELOCITY VARS] diff(q) : [0,1]\n[VELOCITY EQS] ";

void ExpectError(const BadInput& b) {
  try {
    ParseCuik(b.text, "bad.cuik", Params{});
    ADD_FAILURE() << "no error for:\n" << b.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.cuik");
    EXPECT_EQ(e.where().line, b.line) << b.text << "\n" << e.what();
    EXPECT_EQ(e.where().column, b.column) << b.text << "\n" << e.what();
    EXPECT_NE(e.message().find(b.fragment), std::string::npos)
        << "message '" << e.message() << "' lacks '" << b.fragment << "'";
    const std::string prefix =
        "bad.cuik:" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(CuikErrors, TableOfMalformedInputs) {
  const BadInput table[] = {
      {"[SYSTEM VARS] x : [1, 0]", 1, 19, "empty range"},
      {"[SYSTEM VARS] x ~ [0, pi]", 1, 19, "circular"},
      {"[SYSTEM VARS] pi : [0, 1]", 1, 15, "reserved keyword"},
      {"[SYSTEM VARS] Diff : [0,1]", 1, 15, "reserved keyword"},
      {"[CONSTANTS] tx := 1", 1, 13, "reserved keyword"},
      {"[SYSTEM VARS] x : [0, 1] x : [0, 2]", 1, 26, "already declared"},
      {"[CONSTANTS] a := 1 a := 2", 1, 20, "already defined"},
      {"[CONSTANTS] a := 1\n[SYSTEM VARS] a : [0,1]", 2, 15, "already defined as a constant"},
      {"x : [0,1]", 1, 1, "expected a section header"},
      {"[SYSTEM EQS]\n[SYSTEM VARS] x : [0,1]", 2, 1, "out of order"},
      {"[SYSTEM EQS] [SYSTEM EQS]", 1, 14, "out of order or repeated"},
      {"[SYSTEM VARS] x : [0, 1]\n[CONSTANTS]", 2, 1, "out of order"},
      {"[SYSTEM THINGS]", 1, 1, "unknown section"},
      {kVars + "x + y < 1;", 3, 7, "only '=', '<=' and '>='"},
      {kVars + "x + z = 1;", 3, 5, "unknown constant 'z'"},
      {kVars + "x^1.5 = 1;", 3, 3, "non-integer power"},
      {kVars + "x^65 = 1;", 3, 3, "too large"},
      {kVars + "x^-1 = 1;", 3, 2, "negative powers"},
      {kVars + "x/2 = 1;", 3, 2, "division"},
      {kVars + "(x + y) = 1;", 3, 1, "parentheses"},
      {kVars + "x + y = 1", 3, 10, "';'"},
      {kVars + "x - -1 = 0;", 3, 5, "expected a number"},
      {kVars + "sin(2*x) = 1;", 3, 7, "No operation is allowed with variables"},
      {kVars + "diff(x) = 1;", 3, 6, "not declared"},
      {kVars + "T(1,0,0,0;0,1,0,0;0,0,1,0) = Id;", 3, 1, "use 'Tr('"},
      {kVars + "Rz(x) = Id;\n x = 1;", 4, 2, "scalar equations must come before"},
      {"[SYSTEM VARS] x : [0,1]\n[COORD EQS] Rz(x) = Id;", 2, 13, "only allowed in [SYSTEM EQS]"},
      {kVars + "Rz(x) + Rz(y) = ZE;", 3, 1, "only allowed in [VELOCITY EQS]"},
      {kVars + "Rz(x)*2 = Id;", 3, 1, "only allowed in [VELOCITY EQS]"},
      {kVars + "Rz(x)*Tx(1) = 1;", 3, 15, "must equal Id"},
      {kVars + "dRz(0.5) = Id;", 3, 5, "must be a variable"},
      {kVars + "Tr(1,0,0,0;0,1,0,0) = Id;", 3, 19, "between the rows of Tr"},
      {kVars + "x = Tx(1);", 3, 5, "cannot appear in a scalar equation"},
      {kVars + "sin(x)*x*Rz(x) = Id;", 3, 5, "No operation is allowed with variables"},
      {kVars + "x + y = 1;\n{", 4, 1, "'{'"},
      {kVelocity + "Rz(q)*diff(q) = Id;", 3, 32, "must equal ZE"},
      {"[SYSTEM VARS] x : [0,1]\n[SYSTEM EQS] x*sin(x)^2.5 = 1;", 2, 23, "non-integer"},
      {"[SEARCH] DEPTH LAST", 1, 16, "expected FIRST"},
      {"[SEARCH] MIN x", 1, 14, "unknown constant"},
      {"[SEARCH] DEPTH FIRST extra", 1, 22, "after the [SEARCH]"},
      {"[CONSTANTS] a := b", 1, 18, "unknown constant"},
      {"[CONSTANTS] a = 1", 1, 15, "expected ':='"},
      {"[CONSTANTS] PRINT q", 1, 19, "PRINT expects"},
      {"[SYSTEM VARS] x [0,1]", 1, 17, "expected ':' or '~'"},
      {"[CONSTANTS] a := PARAMETER(NOPE)", 1, 28, "unknown parameter"},
      {"[SYSTEM VARS] x : [0, 1] /* open", 1, 26, "unterminated comment"},
      {"[CONSTANTS] a := sqrt(-2)", 1, 18, "negative"},
      {"[SYSTEM VARS] x : [0, 1/0]", 1, 24, "division by zero"},
      {"[SYSTEM VARS] x : [0, acos(3)]", 1, 23, "outside [-1, 1]"},
  };
  static_assert(sizeof(table) / sizeof(table[0]) >= 25);
  for (const BadInput& b : table) ExpectError(b);
}

TEST(CuikErrors, DeepNestingFailsCleanly) {
  const std::string deep =
      "[SYSTEM VARS] x : [0, " + std::string(300, '(') + "1" + std::string(300, ')') + "]";
  ExpectError({deep, 1, 23 + 200, "nested too deeply"});  // the 201st level
  // Equally deep function nesting.
  std::string f;
  for (int i = 0; i < 300; ++i) f += "abs(";
  f += "1" + std::string(300, ')');
  EXPECT_THROW(ParseCuik("[CONSTANTS] a := " + f, "f", {}), InputError);
}

TEST(CuikErrors, OverLongIdentifier) {
  ExpectError({"[SYSTEM VARS] " + std::string(101, 'v') + " : [0,1]", 1, 15, "longer than 100"});
  EXPECT_NO_THROW(ParseCuik("[SYSTEM VARS] " + std::string(100, 'v') + " : [0,1]", "f", {}));
}

TEST(CuikErrors, TooManyTermsInOneEquation) {
  std::string eq = kVars + "x";
  for (int i = 0; i < 10000; ++i) eq += " + x";
  eq += " = 0;";
  ExpectError({eq, 3, 1 + 10000 * 4, "too many terms"});  // at the 10001st term
}

TEST(CuikErrors, MergedExponentAboveTheLimit) {
  ExpectError({kVars + " x^64*x = 0;", 3, 2, "raised to 65"});
}

TEST(CuikErrors, TooManyVariables) {
  std::string text = "[SYSTEM VARS]\n";
  text.reserve(100001 * 16);
  for (int i = 0; i <= 100000; ++i) text += "v" + std::to_string(i) + ":[0,1]\n";
  ExpectError({text, 100002, 1, "too many variables"});
}

TEST(CuikErrors, TooManyEquations) {
  std::string text = "[SYSTEM VARS] x : [0,1]\n[SYSTEM EQS]\n";
  text.reserve(text.size() + 1000001 * 5);
  for (int i = 0; i <= 1000000; ++i) text += "x=0;\n";
  ExpectError({text, 1000003, 1, "too many equations"});
}

TEST(CuikErrors, InputLargerThanTheLimit) {
  const std::string huge((size_t{64} << 20) + 1, ' ');
  try {
    ParseCuik(huge, "big.cuik", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("64 MiB"), std::string::npos);
  }
}

}  // namespace
}  // namespace cuik
