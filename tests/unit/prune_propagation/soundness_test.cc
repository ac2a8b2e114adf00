// Property tests: random systems with a planted solution p; every contraction of every random box
// containing p must keep p and must never report kEmpty.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "prune/krawczyk.h"
#include "prune/propagation.h"

namespace cuik {
namespace {

struct Planted {
  System system;
  std::vector<double> p;
};

// A coordinate of p: a multiple of 1/8 in [-2, 2], so that integer-coefficient monomials of degree
// <= 3 evaluate exactly in double.
double DyadicCoordinate(std::mt19937& rng) {
  return std::uniform_int_distribution<int>(-16, 16)(rng) / 8.0;
}

// A random monomial with integer coefficient: power factors of total degree 1..3 and, when
// trig_vars is non-empty, sometimes a sin/cos/exp factor of one of those variables.
Monomial RandomMonomial(std::mt19937& rng, int n, const std::vector<int>& trig_vars,
                        double trig_probability) {
  std::uniform_int_distribution<int> coef(-5, 5), var(0, n - 1), degree(1, 3);
  std::uniform_real_distribution<double> u(0, 1);
  Monomial m;
  do m.coefficient = coef(rng);
  while (m.coefficient == 0);
  const int d = degree(rng);
  for (int i = 0; i < d; ++i) m.factors.push_back({var(rng), FactorKind::kPower, 1});
  if (!trig_vars.empty() && u(rng) < trig_probability) {
    const FactorKind kinds[] = {FactorKind::kSin, FactorKind::kCos, FactorKind::kExp};
    const int v = trig_vars[std::uniform_int_distribution<size_t>(0, trig_vars.size() - 1)(rng)];
    const FactorKind k = kinds[std::uniform_int_distribution<int>(0, 2)(rng)];
    const int e = std::uniform_int_distribution<int>(1, 2)(rng);
    if (u(rng) < 0.5) m.factors.clear();  // sometimes the transcendental factor alone
    m.factors.push_back({v, k, e});
  }
  return m;
}

Equation RandomEquation(std::mt19937& rng, int n, const std::vector<int>& trig_vars,
                        double trig_p) {
  Equation eq;
  const int terms = std::uniform_int_distribution<int>(1, 5)(rng);
  for (int t = 0; t < terms; ++t) eq.terms.push_back(RandomMonomial(rng, n, trig_vars, trig_p));
  eq.Normalize();
  return eq;
}

void AddVariables(System& s, int n) {
  for (int i = 0; i < n; ++i) {
    Variable v;
    v.name = "x" + std::to_string(i);
    v.range = {-4, 4};
    s.variables.push_back(v);
  }
}

// Mixed system: polynomial equalities and one-sided inequalities with exact rhs, and
// transcendental equations as an inequality pair around an interval enclosure of lhs(p).
Planted RandomMixedSystem(std::mt19937& rng) {
  Planted r;
  const int n = std::uniform_int_distribution<int>(1, 5)(rng);
  AddVariables(r.system, n);
  for (int i = 0; i < n; ++i) r.p.push_back(DyadicCoordinate(rng));
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  Box at_p(r.p.begin(), r.p.end());
  const int m = std::uniform_int_distribution<int>(1, 6)(rng);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < m; ++k) {
    Equation eq = RandomEquation(rng, n, all, 0.3);
    if (eq.terms.empty()) continue;
    const EquationRole roles[] = {EquationRole::kSystem, EquationRole::kCoord, EquationRole::kDummy,
                                  EquationRole::kNonDynamic};
    eq.role = roles[std::uniform_int_distribution<int>(0, 3)(rng)];
    if (eq.IsPolynomial()) {
      eq.rhs = EvaluateLhs(eq, r.p);  // exact: dyadic arithmetic
      const double slack = std::uniform_int_distribution<int>(0, 2)(rng) / 4.0;
      const double c = u(rng);
      if (c < 0.6) {
        eq.cmp = Comparison::kEqual;
      } else if (c < 0.8) {
        eq.cmp = Comparison::kLessEqual;
        eq.rhs += slack;
      } else {
        eq.cmp = Comparison::kGreaterEqual;
        eq.rhs -= slack;
      }
      r.system.equations.push_back(eq);
    } else {
      const Interval value = EvaluateLhs(eq, at_p);
      eq.cmp = Comparison::kLessEqual;
      eq.rhs = value.hi;
      r.system.equations.push_back(eq);
      eq.cmp = Comparison::kGreaterEqual;
      eq.rhs = value.lo;
      r.system.equations.push_back(eq);
    }
  }
  return r;
}

// Inexact arithmetic everywhere: p and the coefficients are arbitrary doubles, and every equation
// becomes the inequality pair lo <= lhs <= hi around the (ulp-tight) enclosure of lhs(p), so a
// single missing outward rounding step can cut p off.
Planted RandomRoundedSystem(std::mt19937& rng) {
  Planted r;
  const int n = std::uniform_int_distribution<int>(1, 4)(rng);
  AddVariables(r.system, n);
  std::uniform_real_distribution<double> coordinate(-2, 2), coefficient(-5, 5);
  for (int i = 0; i < n; ++i) r.p.push_back(coordinate(rng));
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const Box at_p(r.p.begin(), r.p.end());
  const int m = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int k = 0; k < m; ++k) {
    Equation eq = RandomEquation(rng, n, all, 0.2);
    for (Monomial& mono : eq.terms) mono.coefficient = coefficient(rng);
    if (eq.terms.empty()) continue;
    const Interval value = EvaluateLhs(eq, at_p);
    eq.cmp = Comparison::kLessEqual;
    eq.rhs = value.hi;
    r.system.equations.push_back(eq);
    eq.cmp = Comparison::kGreaterEqual;
    eq.rhs = value.lo;
    r.system.equations.push_back(eq);
  }
  return r;
}

// Tight right-hand sides under inexact arithmetic: p_i = k_i / 2^20 (so products need up to 63
// bits), integer coefficients, and lhs(p) computed exactly in 128-bit integers (scaled by 2^60).
// An exactly representable value gives an equality; otherwise the 1-ulp pair around it.
__extension__ typedef __int128 Int128;  // GCC/Clang extension, enough for these exact sums

Planted RandomTightPolynomialSystem(std::mt19937& rng) {
  Planted r;
  const int n = std::uniform_int_distribution<int>(1, 4)(rng);
  AddVariables(r.system, n);
  std::vector<long long> k(n);
  for (int i = 0; i < n; ++i) {
    k[i] = std::uniform_int_distribution<long long>(-(1 << 21), 1 << 21)(rng);
    r.p.push_back(std::ldexp(static_cast<double>(k[i]), -20));
  }
  const int m = std::uniform_int_distribution<int>(1, 5)(rng);
  for (int e = 0; e < m; ++e) {
    Equation eq = RandomEquation(rng, n, {}, 0.0);
    if (eq.terms.empty()) continue;
    Int128 scaled = 0;  // lhs(p) * 2^60
    for (const Monomial& mono : eq.terms) {
      Int128 v = static_cast<Int128>(mono.coefficient);
      int degree = 0;
      for (const Factor& f : mono.factors)
        for (int j = 0; j < f.exponent; ++j, ++degree) v *= k[f.var];
      scaled += v << (20 * (3 - degree));
    }
    const double nearest = static_cast<double>(scaled);
    const Int128 back = static_cast<Int128>(nearest);
    const double lo = back > scaled ? RoundDown(nearest) : nearest;
    const double hi = back < scaled ? RoundUp(nearest) : nearest;
    if (lo == hi) {
      eq.cmp = Comparison::kEqual;
      eq.rhs = std::ldexp(nearest, -60);
      r.system.equations.push_back(eq);
      continue;
    }
    eq.cmp = Comparison::kLessEqual;
    eq.rhs = std::ldexp(hi, -60);
    r.system.equations.push_back(eq);
    eq.cmp = Comparison::kGreaterEqual;
    eq.rhs = std::ldexp(lo, -60);
    r.system.equations.push_back(eq);
  }
  return r;
}

// Square system of n polynomial equalities with exact rhs; variables whose p coordinate is 0 may
// also appear in sin/cos/exp factors (exact there: sin 0 = 0, cos 0 = exp 0 = 1).
Planted RandomSquareSystem(std::mt19937& rng) {
  Planted r;
  const int n = std::uniform_int_distribution<int>(1, 4)(rng);
  AddVariables(r.system, n);
  std::vector<int> zero_vars;
  for (int i = 0; i < n; ++i) {
    r.p.push_back(std::uniform_int_distribution<int>(0, 3)(rng) == 0 ? 0.0 : DyadicCoordinate(rng));
    if (r.p.back() == 0.0) zero_vars.push_back(i);
  }
  while (static_cast<int>(r.system.equations.size()) < n) {
    Equation eq = RandomEquation(rng, n, zero_vars, 0.3);
    if (eq.terms.empty()) continue;
    eq.rhs = EvaluateLhs(eq, r.p);
    r.system.equations.push_back(eq);
  }
  return r;
}

// A random box containing p: sides of random scale, often with p on a bound or degenerate.
Box RandomBoxAround(std::mt19937& rng, const std::vector<double>& p) {
  std::uniform_real_distribution<double> u(0, 1);
  Box box;
  for (double x : p) {
    const double scale = std::pow(10.0, -9.0 + 9.6 * u(rng));
    const double a = u(rng) < 0.15 ? 0.0 : scale * u(rng);
    const double b = u(rng) < 0.15 ? 0.0 : scale * u(rng);
    box.push_back({x - a, x + b});
    // Rounding of x - a may exclude x only if a is tiny; make sure p is in the box.
    box.back().lo = std::min(box.back().lo, x);
    box.back().hi = std::max(box.back().hi, x);
  }
  return box;
}

// The system, p and the box before and after, for failure messages.
std::string Describe(const Planted& planted, const Box& before, const Box& after) {
  std::ostringstream os;
  os.precision(17);
  const char* kinds[] = {"", "sin", "cos", "tan", "exp", "pwp"};
  for (const Equation& eq : planted.system.equations) {
    for (const Monomial& m : eq.terms) {
      os << " + " << m.coefficient;
      for (const Factor& f : m.factors)
        os << "*" << kinds[static_cast<int>(f.kind)] << "(x" << f.var << ")^" << f.exponent;
    }
    os << " " << ToString(eq.cmp) << " " << eq.rhs << "\n";
  }
  for (size_t i = 0; i < planted.p.size(); ++i)
    os << "x" << i << " = " << planted.p[i] << ": " << before[i] << " -> " << after[i] << "\n";
  return os.str();
}

bool BoxContains(const Box& box, const std::vector<double>& p) {
  for (size_t i = 0; i < p.size(); ++i)
    if (!box[i].Contains(p[i])) return false;
  return true;
}

TEST(SoundnessTest, PropagationNeverLosesAPlantedSolution) {
  std::mt19937 rng(12345);
  int boxes = 0, reduced = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Planted planted = RandomMixedSystem(rng);
    PropagationOptions tight;
    tight.epsilon = 0.0;
    tight.min_relative_gain = 0.0;
    PropagationContractor normal(planted.system), strict(planted.system, tight);
    for (int k = 0; k < 12; ++k) {
      for (PropagationContractor* ctc : {&normal, &strict}) {
        Box box = RandomBoxAround(rng, planted.p);
        const Box before = box;
        const ContractResult r = ctc->Contract(box);
        ++boxes;
        ASSERT_NE(r, ContractResult::kEmpty) << Describe(planted, before, box);
        ASSERT_TRUE(BoxContains(box, planted.p)) << Describe(planted, before, box);
        if (r == ContractResult::kReduced) {
          ++reduced;
          ASSERT_FALSE(box == before);
        } else {
          ASSERT_EQ(box, before);
        }
      }
    }
  }
  std::cout << "propagation: " << reduced << " reduced of " << boxes << "\n";
  // The property is only meaningful if the contractor actually removes something.
  EXPECT_GT(reduced, boxes / 4) << reduced << " of " << boxes;
}

TEST(SoundnessTest, PropagationKeepsTheSolutionUnderInexactArithmetic) {
  std::mt19937 rng(2024);
  int boxes = 0, reduced = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Planted planted = RandomRoundedSystem(rng);
    PropagationOptions tight;
    tight.epsilon = 0.0;
    PropagationContractor ctc(planted.system, tight);
    for (int k = 0; k < 4; ++k) {
      Box box = RandomBoxAround(rng, planted.p);
      const Box before = box;
      const ContractResult r = ctc.Contract(box);
      ++boxes;
      ASSERT_NE(r, ContractResult::kEmpty) << Describe(planted, before, box);
      ASSERT_TRUE(BoxContains(box, planted.p)) << Describe(planted, before, box);
      if (r == ContractResult::kReduced) ++reduced;
    }
  }
  EXPECT_GT(reduced, boxes / 2) << reduced << " of " << boxes;
}

TEST(SoundnessTest, PropagationKeepsTheSolutionWithTightRightHandSides) {
  std::mt19937 rng(31337);
  int boxes = 0, reduced = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Planted planted = RandomTightPolynomialSystem(rng);
    PropagationOptions tight;
    tight.epsilon = 0.0;
    PropagationContractor ctc(planted.system, tight);
    for (int k = 0; k < 4; ++k) {
      Box box = RandomBoxAround(rng, planted.p);
      const Box before = box;
      const ContractResult r = ctc.Contract(box);
      ++boxes;
      ASSERT_NE(r, ContractResult::kEmpty) << Describe(planted, before, box);
      ASSERT_TRUE(BoxContains(box, planted.p)) << Describe(planted, before, box);
      if (r == ContractResult::kReduced) ++reduced;
    }
  }
  EXPECT_GT(reduced, boxes / 2) << reduced << " of " << boxes;
}

TEST(SoundnessTest, TrigonometricProjectionsAcrossBranchEndsKeepTheSolution) {
  // c * g(x)^e between the bounds of its enclosure at p, g in {sin, cos}, on boxes up to 4*pi wide
  // around points that often sit on a branch end k*pi/2.
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  int reduced = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    double p = -8 + 16 * u(rng);
    if (trial % 3 == 0) p = std::round(p / (pi / 2)) * (pi / 2);
    System s;
    AddVariables(s, 1);
    Equation eq;
    const FactorKind kind = trial % 2 == 0 ? FactorKind::kSin : FactorKind::kCos;
    eq.terms = {{static_cast<double>(1 + trial % 3), {{0, kind, 1 + (trial / 2) % 3}}}};
    eq.Normalize();
    const Interval value = EvaluateLhs(eq, Box{Interval(p)});
    eq.cmp = Comparison::kLessEqual;
    eq.rhs = value.hi;
    s.equations.push_back(eq);
    eq.cmp = Comparison::kGreaterEqual;
    eq.rhs = value.lo;
    s.equations.push_back(eq);
    PropagationContractor ctc(s);
    const double a = u(rng) < 0.2 ? 0.0 : 2 * pi * u(rng);
    const double b = u(rng) < 0.2 ? 0.0 : 2 * pi * u(rng);
    Box box = {Interval(std::min(p, p - a), std::max(p, p + b))};
    const Box before = box;
    const ContractResult r = ctc.Contract(box);
    const Planted planted{s, {p}};
    ASSERT_NE(r, ContractResult::kEmpty) << Describe(planted, before, box);
    ASSERT_TRUE(box[0].Contains(p)) << Describe(planted, before, box);
    if (r == ContractResult::kReduced) ++reduced;
  }
  EXPECT_GT(reduced, 2000);
}

TEST(SoundnessTest, KrawczykNeverLosesAPlantedSolution) {
  std::mt19937 rng(777);
  int boxes = 0, reduced = 0, verified = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Planted planted = RandomSquareSystem(rng);
    KrawczykContractor ctc(planted.system);
    ASSERT_TRUE(ctc.applicable());
    for (int k = 0; k < 12; ++k) {
      Box box = RandomBoxAround(rng, planted.p);
      const Box before = box;
      const ContractResult r = ctc.Contract(box);
      ++boxes;
      ASSERT_NE(r, ContractResult::kEmpty) << Describe(planted, before, box);
      ASSERT_TRUE(BoxContains(box, planted.p)) << Describe(planted, before, box);
      if (r == ContractResult::kReduced) ++reduced;
      if (ctc.last_box_verified()) ++verified;
    }
  }
  std::cout << "krawczyk: " << reduced << " reduced, " << verified << " verified of " << boxes
            << "\n";
  EXPECT_GT(reduced, boxes / 10) << reduced << " of " << boxes;
  EXPECT_GT(verified, boxes / 20) << verified << " of " << boxes;
}

TEST(SoundnessTest, PropagationThenKrawczykIteratedKeepsTheSolution) {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 200; ++trial) {
    const Planted planted = RandomSquareSystem(rng);
    PropagationContractor propagation(planted.system);
    KrawczykContractor krawczyk(planted.system);
    Box box = RandomBoxAround(rng, planted.p);
    for (int round = 0; round < 6; ++round) {
      ASSERT_NE(propagation.Contract(box), ContractResult::kEmpty) << trial;
      ASSERT_NE(krawczyk.Contract(box), ContractResult::kEmpty) << trial;
      ASSERT_TRUE(BoxContains(box, planted.p)) << trial;
    }
  }
}

}  // namespace
}  // namespace cuik
