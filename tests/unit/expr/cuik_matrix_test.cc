// Matrix (loop) equations of the .cuik reader.
#include <gtest/gtest.h>

#include "expr/cuik_parser.h"

namespace cuik {
namespace {

System Parse(std::string_view text) { return ParseCuik(text, "m.cuik", Params{}); }

TEST(CuikMatrix, ThreeBarLoopExample) {
  const System s = Parse(R"([SYSTEM VARS]
 q1 ~ [-pi,pi] q2 ~ [-pi,pi] q3 ~ [-pi,pi]
[SYSTEM EQS]
 Rz(q1)*Tx(1)*Rz(q2)*Tx(1)*Rz(q3)*Tx(1)*Tr(0,-1,0,0.4; 1,0,0,1.1; 0,0,1,0)^-1 = Id;
)");
  EXPECT_TRUE(s.HasMatrixEquations());
  EXPECT_TRUE(s.equations.empty());
  ASSERT_EQ(s.matrix_equations.size(), 1u);
  const MatrixEquation& eq = s.matrix_equations[0];
  EXPECT_FALSE(eq.equals_zero);
  EXPECT_EQ(eq.role, EquationRole::kSystem);
  EXPECT_EQ(eq.where.line, 4);
  EXPECT_EQ(eq.where.column, 2);
  ASSERT_EQ(eq.products.size(), 1u);
  const auto& f = eq.products[0];
  ASSERT_EQ(f.size(), 7u);
  const char* functions[] = {"rz", "tx", "rz", "tx", "rz", "tx", "tr"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(f[i].function, functions[i]);
  EXPECT_EQ(f[0].vars, std::vector<int>{0});
  EXPECT_EQ(f[2].vars, std::vector<int>{1});
  EXPECT_EQ(f[4].vars, std::vector<int>{2});
  EXPECT_EQ(f[1].vars, std::vector<int>{-1});
  EXPECT_EQ(f[1].constants, std::vector<double>{1.0});
  EXPECT_FALSE(f[5].inverse);
  EXPECT_TRUE(f[6].inverse);
  EXPECT_EQ(f[6].constants, (std::vector<double>{0, -1, 0, 0.4, 1, 0, 0, 1.1, 0, 0, 1, 0}));
  EXPECT_TRUE(f[6].vars.empty());
  EXPECT_EQ(f[0].scale, 1.0);
  EXPECT_EQ(f[0].scale_var, -1);
}

TEST(CuikMatrix, EveryTransformKind) {
  const System s = Parse(R"([CONSTANTS] a := 0.5
[SYSTEM VARS] u : [0,1] v : [0,1] w : [-1,1]
[SYSTEM EQS]
 u + v = 1;
 Tx(u)*Ty(a)*Tz(2*a)*Rx(w)*Ry(PI)*Rz(-a)*dRx(w)*dRy(w)*dRz(w)*ddRx(w)*ddRy(w)*ddRz(w) = Id;
 Tv(1,0,0, w)^-1*Pa(0,0,0; 1,0,0; 0,1,0; 1,1,0; u, v)*dPa_u(0,0,0;1,0,0;0,1,0;1,1,1;u,v) = Id;
 dPa_v(0,0,0;1,0,0;0,1,0;1,1,1;u,v)*ddPa_uu(0,0,0;1,0,0;0,1,0;1,1,1;u,v)*
   ddPa_uv(0,0,0;1,0,0;0,1,0;1,1,1;u,v)*DDPA_VV(0,0,0;1,0,0;0,1,0;1,1,1;u,v) = id;
)");
  ASSERT_EQ(s.equations.size(), 1u);
  ASSERT_EQ(s.matrix_equations.size(), 3u);
  const auto& p0 = s.matrix_equations[0].products[0];
  ASSERT_EQ(p0.size(), 12u);
  EXPECT_EQ(p0[0].vars, std::vector<int>{0});
  EXPECT_EQ(p0[1].constants, std::vector<double>{0.5});
  EXPECT_EQ(p0[2].constants, std::vector<double>{1.0});
  EXPECT_EQ(p0[5].constants, std::vector<double>{-0.5});
  EXPECT_EQ(p0[6].function, "drx");
  EXPECT_EQ(p0[11].function, "ddrz");
  EXPECT_EQ(p0[11].vars, std::vector<int>{2});
  const auto& p1 = s.matrix_equations[1].products[0];
  EXPECT_EQ(p1[0].function, "tv");
  EXPECT_TRUE(p1[0].inverse);
  EXPECT_EQ(p1[0].constants, (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(p1[0].vars, std::vector<int>{2});
  EXPECT_EQ(p1[1].function, "pa");
  EXPECT_EQ(p1[1].constants.size(), 12u);
  EXPECT_EQ(p1[1].constants[9], 1.0);
  EXPECT_EQ(p1[1].vars, (std::vector<int>{0, 1}));
  EXPECT_EQ(p1[2].function, "dpa_u");
  const auto& p2 = s.matrix_equations[2].products[0];
  EXPECT_EQ(p2[3].function, "ddpa_vv");
}

TEST(CuikMatrix, VelocitySumsOfScaledProducts) {
  const System s = Parse(R"([SYSTEM VARS] q1 ~ [-pi,pi] q2 ~ [-pi,pi]
[VELOCITY VARS] diff(q1) : [-1,1] diff(q2) : [-1,1]
[VELOCITY EQS]
 diff(q1) + diff(q2) <= 1;
 dRz(q1)*Rz(q2)*diff(q1) - 2*Rz(q1)*dRz(q2)*diff(q2) + 0.5*Tx(1) = ZE;
 Rz(q1) = Id;
)");
  ASSERT_EQ(s.equations.size(), 1u);
  EXPECT_EQ(s.equations[0].role, EquationRole::kVelocity);
  ASSERT_EQ(s.matrix_equations.size(), 2u);
  const MatrixEquation& eq = s.matrix_equations[0];
  EXPECT_TRUE(eq.equals_zero);
  EXPECT_EQ(eq.role, EquationRole::kVelocity);
  ASSERT_EQ(eq.products.size(), 3u);
  EXPECT_EQ(eq.products[0][0].scale, 1.0);
  EXPECT_EQ(eq.products[0][0].scale_var, 2);
  EXPECT_EQ(eq.products[1][0].scale, -2.0);
  EXPECT_EQ(eq.products[1][0].scale_var, 3);
  EXPECT_EQ(eq.products[2][0].scale, 0.5);
  EXPECT_EQ(eq.products[2][0].scale_var, -1);
  EXPECT_FALSE(s.matrix_equations[1].equals_zero);
}

TEST(CuikMatrix, NonDynamicSectionAcceptsMatrixEquations) {
  const System s = Parse(R"([SYSTEM VARS] q ~ [-pi,pi]
[NON DYNAMIC EQS] Rz(q)*Rz(q)^-1 = Id;
)");
  ASSERT_EQ(s.matrix_equations.size(), 1u);
  EXPECT_EQ(s.matrix_equations[0].role, EquationRole::kNonDynamic);
}

}  // namespace
}  // namespace cuik
