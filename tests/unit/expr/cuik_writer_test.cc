// WriteCuik round trips: parse(write(S)) == S for the examples and for random systems.
#include "expr/cuik_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "expr/cuik_parser.h"

namespace cuik {
namespace {

std::string Write(const System& s) {
  std::ostringstream out;
  WriteCuik(s, out);
  return out.str();
}

void ExpectSameMonomials(const std::vector<Monomial>& a, const std::vector<Monomial>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].coefficient, b[i].coefficient) << i;
    EXPECT_EQ(a[i].factors, b[i].factors) << i;
  }
}

void ExpectEqualSystems(const System& a, const System& b, const std::string& text) {
  SCOPED_TRACE(text);
  ASSERT_EQ(a.variables.size(), b.variables.size());
  for (size_t i = 0; i < a.variables.size(); ++i) {
    const Variable &x = a.variables[i], &y = b.variables[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.kind, y.kind) << x.name;
    EXPECT_EQ(x.range.lo, y.range.lo) << x.name;
    EXPECT_EQ(x.range.hi, y.range.hi) << x.name;
    EXPECT_EQ(x.circular, y.circular) << x.name;
    EXPECT_EQ(x.non_dynamic, y.non_dynamic) << x.name;
  }
  ASSERT_EQ(a.equations.size(), b.equations.size());
  for (size_t i = 0; i < a.equations.size(); ++i) {
    ExpectSameMonomials(a.equations[i].terms, b.equations[i].terms);
    EXPECT_EQ(a.equations[i].cmp, b.equations[i].cmp);
    EXPECT_EQ(a.equations[i].rhs, b.equations[i].rhs);
    EXPECT_EQ(a.equations[i].role, b.equations[i].role);
  }
  ASSERT_EQ(a.matrix_equations.size(), b.matrix_equations.size());
  for (size_t i = 0; i < a.matrix_equations.size(); ++i) {
    const MatrixEquation &x = a.matrix_equations[i], &y = b.matrix_equations[i];
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.equals_zero, y.equals_zero);
    ASSERT_EQ(x.products.size(), y.products.size());
    for (size_t p = 0; p < x.products.size(); ++p) {
      ASSERT_EQ(x.products[p].size(), y.products[p].size());
      for (size_t f = 0; f < x.products[p].size(); ++f) {
        const MatrixFactor &u = x.products[p][f], &v = y.products[p][f];
        EXPECT_EQ(u.function, v.function);
        EXPECT_EQ(u.constants, v.constants);
        EXPECT_EQ(u.vars, v.vars);
        EXPECT_EQ(u.inverse, v.inverse);
        EXPECT_EQ(u.scale, v.scale);
        EXPECT_EQ(u.scale_var, v.scale_var);
      }
    }
  }
  EXPECT_EQ(a.search, b.search);
  ExpectSameMonomials(a.objective, b.objective);
  EXPECT_EQ(a.objective_constant, b.objective_constant);
}

TEST(CuikWriter, ExamplesRoundTrip) {
  const char* examples[] = {
      R"([CONSTANTS] l1 := 1 l2 := 0.8 px := 1.2 py := 0.5
[SYSTEM VARS] c1 : [-1,1] s1 : [-1,1] c2 : [-1,1] s2 : [-1,1]
[SYSTEM EQS] c1^2 + s1^2 = 1; c2^2 + s2^2 = 1; l1*c1 + l2*c2 = px; l1*s1 + l2*s2 = py;
 s1 >= 0;
[SEARCH] DEPTH FIRST)",
      R"([SYSTEM VARS] th ~ [-pi,pi] y : [-2, 2]
[SYSTEM EQS] cos(th) + y = 0.5; y*sin(th)^2 <= 1;
[SEARCH] MIN y^2 - 2*y + 1)",
      R"([SYSTEM VARS] q1 ~ [-pi,pi] q2 ~ [-pi,pi] q3 ~ [-pi,pi]
[SYSTEM EQS]
 Rz(q1)*Tx(1)*Rz(q2)*Tx(1)*Rz(q3)*Tx(1)*Tr(0,-1,0,0.4; 1,0,0,1.1; 0,0,1,0)^-1 = Id;)",
      R"([SYSTEM VARS] u : [0,1] v : [0,1] w : [-1,1]
[VELOCITY VARS] diff(w) : [-3, 3]
[NON DYNAMIC VARS] n : [-INF, INF]
[SYSTEM EQS] exp(u) - tan(v)*pwp(w) = -0.1;
 Tv(1,0,0, w)^-1*Pa(0,0,0; 1,0,0; 0,1,0; 1,1,0; u, v)*ddPa_uv(0,0,0;1,0,0;0,1,0;1,1,1;u,v) = Id;
[COORD EQS] n = 0;
[VELOCITY EQS] -3*diff(w)*dRz(w)*Ty(0.25) + Rx(w)*Rx(w)^-1 = ZE;
[SEARCH] BREADTH FIRST)",
  };
  for (const char* text : examples) {
    const System s = ParseCuik(text, "example.cuik", Params{});
    const std::string written = Write(s);
    ExpectEqualSystems(s, ParseCuik(written, "w.cuik", Params{}), written);
    EXPECT_EQ(written.find('{'), std::string::npos);
  }
}

// Random normal-range doubles (both signs), so %.17g round trips exactly.
double RandomNumber(std::mt19937& rng) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  return std::ldexp(mantissa(rng), exponent(rng));
}

Monomial RandomMonomial(std::mt19937& rng, int n_vars, int n_plain) {
  Monomial m;
  m.coefficient = RandomNumber(rng);
  std::uniform_int_distribution<int> count(1, 3), kind(0, 5), exponent(1, 4);
  const int k = count(rng);
  for (int i = 0; i < k; ++i) {
    Factor f;
    // Functions only of plain variables (velocity variables are named diff(x)).
    const bool trig = kind(rng) < 2;
    f.var = std::uniform_int_distribution<int>(0, (trig ? n_plain : n_vars) - 1)(rng);
    f.kind = trig ? static_cast<FactorKind>(1 + kind(rng) % 5) : FactorKind::kPower;
    f.exponent = exponent(rng);
    m.factors.push_back(f);
  }
  return m;
}

System RandomSystem(std::mt19937& rng) {
  System s;
  std::uniform_int_distribution<int> small(0, 3), coin(0, 1);
  const VariableKind kinds[] = {VariableKind::kSystem, VariableKind::kSecondary,
                                VariableKind::kDummy, VariableKind::kCartesian};
  const int n_plain = 2 + small(rng) * 2;
  for (int i = 0; i < n_plain; ++i) {
    Variable v;
    v.name = (coin(rng) ? "v" : "_w") + std::to_string(i);
    v.kind = kinds[small(rng)];
    if (small(rng) == 0) {
      v.circular = true;
      v.range = Interval(RoundDown(-M_PI), RoundUp(M_PI));
    } else if (small(rng) == 0) {
      v.range = Interval::Entire();
    } else {
      const double a = RandomNumber(rng), b = RandomNumber(rng);
      v.range = Interval(std::min(a, b), std::max(a, b));
    }
    s.variables.push_back(v);
  }
  const int n_velocity = std::min(small(rng), n_plain);
  for (int i = 0; i < n_velocity; ++i) {
    Variable v;
    v.name = "diff(" + s.variables[i].name + ")";
    v.kind = VariableKind::kVelocity;
    v.range = Interval(-1.5 * (i + 1), 2.0);
    s.variables.push_back(v);
  }
  Variable nd;
  nd.name = "nd";
  nd.non_dynamic = true;
  nd.range = Interval(0, 1);
  s.variables.push_back(nd);
  const int n_vars = static_cast<int>(s.variables.size());
  for (EquationRole role : {EquationRole::kSystem, EquationRole::kCoord, EquationRole::kDummy,
                            EquationRole::kNonDynamic, EquationRole::kVelocity}) {
    const int n_eqs = small(rng);
    for (int e = 0; e < n_eqs; ++e) {
      Equation eq;
      eq.role = role;
      eq.cmp = static_cast<Comparison>(small(rng) % 3);
      eq.rhs = RandomNumber(rng);
      const int n_terms = 1 + small(rng);
      for (int t = 0; t < n_terms; ++t) eq.terms.push_back(RandomMonomial(rng, n_vars, n_plain));
      eq.Normalize();
      s.equations.push_back(eq);
    }
    if (role == EquationRole::kSystem && coin(rng)) {
      MatrixEquation m;
      m.role = role;
      MatrixFactor rz{"rz", {0.0}, {0}, coin(rng) == 1, 1.0, -1};
      MatrixFactor tx{"tx", {RandomNumber(rng)}, {-1}, false, 1.0, -1};
      MatrixFactor tr{"tr", {}, {}, true, 1.0, -1};
      for (int i = 0; i < 12; ++i) tr.constants.push_back(RandomNumber(rng));
      m.products.push_back({rz, tx, tr});
      s.matrix_equations.push_back(m);
    }
  }
  const int search = small(rng) % 3;
  s.search = static_cast<SearchOrder>(search);
  if (s.search == SearchOrder::kMinimize) {
    Equation criterion;
    for (int t = 0; t < 3; ++t) criterion.terms.push_back(RandomMonomial(rng, n_vars, n_plain));
    criterion.Normalize();
    s.objective = criterion.terms;
    s.objective_constant = coin(rng) ? RandomNumber(rng) : 0.0;
  }
  return s;
}

TEST(CuikWriter, RandomSystemsRoundTrip) {
  std::mt19937 rng(20240601);
  testing::internal::CaptureStderr();  // velocity declarations warn
  for (int trial = 0; trial < 200; ++trial) {
    const System s = RandomSystem(rng);
    const std::string text = Write(s);
    System back;
    ASSERT_NO_THROW(back = ParseCuik(text, "random.cuik", Params{})) << text;
    ExpectEqualSystems(s, back, text);
    if (HasFailure()) break;
  }
  testing::internal::GetCapturedStderr();
}

TEST(CuikWriter, RefusesWhatCuikCannotExpress) {
  System s;
  Variable bad;
  bad.name = "pi";
  bad.range = Interval(0, 1);
  s.variables.push_back(bad);
  EXPECT_THROW(Write(s), std::invalid_argument);
  s.variables[0].name = "ok";
  s.variables[0].range = Interval::Empty();
  EXPECT_THROW(Write(s), std::invalid_argument);
  s.variables[0].range = Interval(0, 1);
  Equation eq;
  eq.terms.push_back(Monomial{std::nan(""), {Factor{0, FactorKind::kPower, 1}}});
  s.equations.push_back(eq);
  EXPECT_THROW(Write(s), std::invalid_argument);
}

}  // namespace
}  // namespace cuik
