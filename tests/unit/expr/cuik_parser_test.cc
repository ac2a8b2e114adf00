// Sections, variable kinds, scalar equations and [SEARCH] of the .cuik reader.
#include "expr/cuik_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cuik {
namespace {

System Parse(std::string_view text, const Params& params = {}) {
  return ParseCuik(text, "test.cuik", params);
}

// Coefficient of the monomial with exactly these factors, or NaN when absent.
double Coefficient(const Equation& eq, std::vector<Factor> factors) {
  for (const Monomial& m : eq.terms)
    if (m.factors == factors) return m.coefficient;
  return std::nan("");
}

Factor Pow(int var, int e = 1) { return Factor{var, FactorKind::kPower, e}; }

constexpr const char* kTwoLinkArm = R"(% two links, unit circle encoding of each angle
[CONSTANTS]
 l1 := 1
 l2 := 0.8
 px := 1.2
 py := 0.5
[SYSTEM VARS]
 c1 : [-1,1] s1 : [-1,1]
 c2 : [-1,1] s2 : [-1,1]
[SYSTEM EQS]
 c1^2 + s1^2 = 1;
 c2^2 + s2^2 = 1;
 l1*c1 + l2*c2 = px;
 l1*s1 + l2*s2 = py;
 s1 >= 0; % keep the "elbow-up" branch
[SEARCH]
 DEPTH FIRST
)";

TEST(CuikParser, TwoLinkArmExample) {
  const System s = Parse(kTwoLinkArm);
  ASSERT_EQ(s.variables.size(), 4u);
  const char* names[] = {"c1", "s1", "c2", "s2"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.variables[i].name, names[i]);
    EXPECT_EQ(s.variables[i].kind, VariableKind::kSystem);
    EXPECT_EQ(s.variables[i].range.lo, -1.0);
    EXPECT_EQ(s.variables[i].range.hi, 1.0);
    EXPECT_FALSE(s.variables[i].circular);
  }
  ASSERT_EQ(s.equations.size(), 5u);
  EXPECT_EQ(Classify(s.equations[0]), EquationClass::kCircle);
  EXPECT_EQ(Classify(s.equations[1]), EquationClass::kCircle);
  EXPECT_EQ(s.equations[0].rhs, 1.0);
  EXPECT_EQ(Coefficient(s.equations[0], {Pow(0, 2)}), 1.0);
  EXPECT_EQ(Coefficient(s.equations[0], {Pow(1, 2)}), 1.0);
  EXPECT_EQ(Classify(s.equations[2]), EquationClass::kLinear);
  EXPECT_EQ(Coefficient(s.equations[2], {Pow(0)}), 1.0);
  EXPECT_EQ(Coefficient(s.equations[2], {Pow(2)}), 0.8);
  EXPECT_EQ(s.equations[2].rhs, 1.2);
  EXPECT_EQ(Coefficient(s.equations[3], {Pow(3)}), 0.8);
  EXPECT_EQ(s.equations[3].rhs, 0.5);
  EXPECT_EQ(s.equations[4].cmp, Comparison::kGreaterEqual);
  EXPECT_EQ(s.equations[4].rhs, 0.0);
  EXPECT_EQ(Coefficient(s.equations[4], {Pow(1)}), 1.0);
  for (const Equation& eq : s.equations) EXPECT_EQ(eq.role, EquationRole::kSystem);
  EXPECT_EQ(s.search, SearchOrder::kDepthFirst);
  EXPECT_EQ(s.source_text, kTwoLinkArm);
  EXPECT_EQ(s.source_file, "test.cuik");
  // Locations: the third equation starts at line 13, column 2.
  EXPECT_EQ(s.equations[2].where.line, 13);
  EXPECT_EQ(s.equations[2].where.column, 2);
  EXPECT_EQ(s.variables[3].where.line, 9);
  EXPECT_EQ(s.variables[3].where.column, 14);
}

TEST(CuikParser, TrigonometricExampleWithMinimisation) {
  const System s = Parse(R"([SYSTEM VARS]
 th ~ [-pi,pi]
 y : [-2, 2]
[SYSTEM EQS]
 cos(th) + y = 0.5;
 y*sin(th)^2 <= 1;
[SEARCH]
 MIN y^2 - 2*y + 1
)");
  ASSERT_EQ(s.variables.size(), 2u);
  EXPECT_TRUE(s.variables[0].circular);
  // The stored range contains the real pi on both sides.
  EXPECT_LT(s.variables[0].range.lo, -std::numbers::pi);
  EXPECT_GT(s.variables[0].range.hi, std::numbers::pi);
  EXPECT_LT(s.variables[0].range.hi, 3.1416);
  ASSERT_EQ(s.equations.size(), 2u);
  EXPECT_EQ(Coefficient(s.equations[0], {Factor{0, FactorKind::kCos, 1}}), 1.0);
  EXPECT_EQ(Coefficient(s.equations[0], {Pow(1)}), 1.0);
  EXPECT_EQ(s.equations[0].rhs, 0.5);
  EXPECT_FALSE(s.equations[0].IsPolynomial());
  EXPECT_EQ(Classify(s.equations[0]), EquationClass::kGeneral);
  EXPECT_EQ(s.equations[1].cmp, Comparison::kLessEqual);
  EXPECT_EQ(Coefficient(s.equations[1], {Factor{0, FactorKind::kSin, 2}, Pow(1)}), 1.0);
  EXPECT_EQ(s.search, SearchOrder::kMinimize);
  ASSERT_EQ(s.objective.size(), 2u);
  EXPECT_EQ(s.objective[0].coefficient, 1.0);
  EXPECT_EQ(s.objective[0].factors, std::vector<Factor>{Pow(1, 2)});
  EXPECT_EQ(s.objective[1].coefficient, -2.0);
  EXPECT_EQ(s.objective_constant, 1.0);
}

TEST(CuikParser, EveryVariableKindAndRepeatedBlocks) {
  const System s = Parse(R"([SYSTEM VARS] a : [0, 1]
[SECONDARY VARS] b : [1, 2]
[DUMMY VARS] c : [-INF, INF]
[CARTESIAN VARS] d : [2, 3]
[SYSTEM VARS] e : [0, 0]
[VELOCITY VARS] diff(a) : [-1e10, 5] v : [-1, 1]
[NON DYNAMIC VARS] f : [0, 1]
)");
  ASSERT_EQ(s.variables.size(), 8u);
  EXPECT_EQ(s.variables[0].kind, VariableKind::kSystem);
  EXPECT_EQ(s.variables[1].kind, VariableKind::kSecondary);
  EXPECT_EQ(s.variables[2].kind, VariableKind::kDummy);
  EXPECT_TRUE(std::isinf(s.variables[2].range.lo) && s.variables[2].range.lo < 0);
  EXPECT_EQ(s.variables[3].kind, VariableKind::kCartesian);
  EXPECT_EQ(s.variables[4].kind, VariableKind::kSystem);
  EXPECT_EQ(s.variables[4].range.lo, s.variables[4].range.hi);
  EXPECT_EQ(s.variables[5].name, "diff(a)");
  EXPECT_EQ(s.variables[5].kind, VariableKind::kVelocity);
  EXPECT_EQ(s.variables[5].range.lo, -299792458.0);  // clipped to the speed of light
  EXPECT_EQ(s.variables[5].range.hi, 5.0);
  EXPECT_EQ(s.variables[6].kind, VariableKind::kVelocity);
  EXPECT_TRUE(s.variables[7].non_dynamic);
  EXPECT_FALSE(s.variables[0].non_dynamic);
}

TEST(CuikParser, EquationSectionsRecordTheirRole) {
  const System s = Parse(R"([SYSTEM VARS] x : [0, 1] y : [0, 1]
[VELOCITY VARS] diff(x) : [-1, 1]
[SYSTEM EQS] x + y = 1;
[COORD EQS] x - y = 0;
[DUMMY EQS] x*y = 0.25;
[NON DYNAMIC EQS] x <= 0.9;
[VELOCITY EQS] 2*x*diff(x) + y = 0;
)");
  ASSERT_EQ(s.equations.size(), 5u);
  EXPECT_EQ(s.equations[0].role, EquationRole::kSystem);
  EXPECT_EQ(s.equations[1].role, EquationRole::kCoord);
  EXPECT_EQ(s.equations[2].role, EquationRole::kDummy);
  EXPECT_EQ(Classify(s.equations[2]), EquationClass::kBilinearMonomial);
  EXPECT_EQ(s.equations[3].role, EquationRole::kNonDynamic);
  EXPECT_EQ(s.equations[4].role, EquationRole::kVelocity);
  EXPECT_EQ(Coefficient(s.equations[4], {Pow(0), Pow(2)}), 2.0);
}

TEST(CuikParser, RightSideMovedLeftAndConstantsFolded) {
  const System s = Parse(R"([CONSTANTS] k := 3 h := k^2 - 1
[SYSTEM VARS] x : [-10, 10] y : [-10, 10]
[SYSTEM EQS]
 2*x + 1 = y - k*x + 4 + h*PI;
 x*y*x = 2*y*x^2 + 0.5*x*x*y;
 -x + 1 >= 3 - 2;
 x^0*y = 1;
 x = x;
)");
  ASSERT_EQ(s.equations.size(), 5u);
  const Equation& e0 = s.equations[0];
  EXPECT_EQ(Coefficient(e0, {Pow(0)}), 5.0);
  EXPECT_EQ(Coefficient(e0, {Pow(1)}), -1.0);
  EXPECT_DOUBLE_EQ(e0.rhs, 3.0 + 8.0 * std::numbers::pi);
  // x*y*x merges into x^2*y; 1 - 2 - 0.5 = -1.5.
  ASSERT_EQ(s.equations[1].terms.size(), 1u);
  EXPECT_EQ(Coefficient(s.equations[1], {Pow(0, 2), Pow(1)}), -1.5);
  EXPECT_EQ(Coefficient(s.equations[2], {Pow(0)}), -1.0);
  EXPECT_EQ(s.equations[2].rhs, 0.0);
  EXPECT_EQ(s.equations[3].terms.size(), 1u);
  EXPECT_EQ(Coefficient(s.equations[3], {Pow(1)}), 1.0);
  EXPECT_TRUE(s.equations[4].terms.empty());
  EXPECT_EQ(s.equations[4].rhs, 0.0);
}

TEST(CuikParser, FunctionFactorsOfVariablesAndOfConstants) {
  const System s = Parse(R"([CONSTANTS] a := 0.5
[SYSTEM VARS] t : [-1, 1] u : [-1, 1]
[SYSTEM EQS]
 sin(t) + cos(t)^2 + tan(u) + exp(t) + pwp(u) = 1;
 sin(a)*t + cos(2*a)*u + exp(0)*t^3 + pwp(-2)*u^2 + sqrt(4)*cot(1)*t*u = 0;
)");
  const Equation& e0 = s.equations[0];
  EXPECT_EQ(e0.terms.size(), 5u);
  EXPECT_EQ(Coefficient(e0, {Factor{0, FactorKind::kSin, 1}}), 1.0);
  EXPECT_EQ(Coefficient(e0, {Factor{0, FactorKind::kCos, 2}}), 1.0);
  EXPECT_EQ(Coefficient(e0, {Factor{1, FactorKind::kTan, 1}}), 1.0);
  EXPECT_EQ(Coefficient(e0, {Factor{0, FactorKind::kExp, 1}}), 1.0);
  EXPECT_EQ(Coefficient(e0, {Factor{1, FactorKind::kPwp, 1}}), 1.0);
  const Equation& e1 = s.equations[1];
  EXPECT_TRUE(e1.IsPolynomial());
  EXPECT_EQ(Coefficient(e1, {Pow(0)}), std::sin(0.5));
  EXPECT_EQ(Coefficient(e1, {Pow(1)}), std::cos(1.0));
  EXPECT_EQ(Coefficient(e1, {Pow(0, 3)}), 1.0);
  EXPECT_EQ(Coefficient(e1, {Pow(1, 2)}), 4.0);
  EXPECT_DOUBLE_EQ(Coefficient(e1, {Pow(0), Pow(1)}), 2.0 / std::tan(1.0));
}

TEST(CuikParser, ParameterReadsTheParamSet) {
  Params p;
  p.sigma = 0.25;
  p.representation = Representation::kLinks;
  const System s = Parse(R"([CONSTANTS] s := PARAMETER(SIGMA) r := parameter(representation)
[SYSTEM VARS] x : [0, PARAMETER(Sigma)*4]
[SYSTEM EQS] s*x = r;
)",
                         p);
  EXPECT_EQ(s.variables[0].range.hi, 1.0);
  EXPECT_EQ(s.equations[0].terms[0].coefficient, 0.25);
  EXPECT_EQ(s.equations[0].rhs, 0.0);
}

TEST(CuikParser, CommentsOfEveryKindAndCaseInsensitiveKeywords) {
  const System s = Parse(R"(# hash comment
// slash comment
/* block
   comment [SYSTEM EQS] x = 1; */
[system vars] % trailing
 X : [0, 1] /* inline */ x : [0, 2]
[System Eqs]
 X + x = 1; // two distinct variables: identifiers are case-sensitive
 SIN(x) + Cos(X) = 1;
[search] breadth First
)");
  ASSERT_EQ(s.variables.size(), 2u);
  EXPECT_EQ(s.variables[0].name, "X");
  EXPECT_EQ(s.variables[1].name, "x");
  ASSERT_EQ(s.equations.size(), 2u);
  EXPECT_EQ(s.equations[0].terms.size(), 2u);
  EXPECT_EQ(Coefficient(s.equations[1], {Factor{1, FactorKind::kSin, 1}}), 1.0);
  EXPECT_EQ(s.search, SearchOrder::kBreadthFirst);
}

TEST(CuikParser, EmptyInputAndEmptySections) {
  const System empty = Parse("");
  EXPECT_TRUE(empty.variables.empty());
  EXPECT_EQ(empty.search, SearchOrder::kDepthFirst);
  const System s = Parse("[CONSTANTS]\n[SYSTEM VARS]\n[SYSTEM EQS]\n[SEARCH]\n");
  EXPECT_TRUE(s.equations.empty());
}

TEST(CuikParser, ConstantsAndPrint) {
  testing::internal::CaptureStderr();
  const System s = Parse(R"([CONSTANTS]
 a := 2
 b := a*3
 PRINT b
[SYSTEM VARS] x : [-b, b]
)");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("b = 6"), std::string::npos) << err;
  EXPECT_EQ(s.variables[0].range.lo, -6.0);
}

TEST(CuikParser, VelocityDeclarationWarns) {
  testing::internal::CaptureStderr();
  Parse("[SYSTEM VARS] q : [0,1]\n[VELOCITY VARS] diff(q) : [-1,1]\n");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("test.cuik:2:17: warning"), std::string::npos) << err;
}

TEST(CuikParser, ReadCuikFile) {
  const std::string path = std::string(CUIK_BINARY_DIR) + "/parser_read_test.cuik";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("[SYSTEM VARS] x : [0, 1]\n[SYSTEM EQS] x = 0.5;\n", f);
    std::fclose(f);
  }
  const System s = ReadCuikFile(path, {});
  EXPECT_EQ(s.source_file, path);
  EXPECT_EQ(s.equations.size(), 1u);
  EXPECT_THROW(ReadCuikFile(path + ".missing", {}), InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace cuik
