// Property: preparation keeps a known solution. Random polynomial systems are built around a
// planted point p with dyadic coordinates and integer coefficients (so every right-hand side is
// exact); at every simplification level and DUMMIFY level, p mapped to the simplified variables
// must satisfy the simplified system, lie in its ranges, and map back to itself.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "builder.h"
#include "prepare/prepare.h"

namespace cuik {
namespace {

using testing::AddEq;
using testing::AddVar;

struct Planted {
  System system;
  std::vector<double> point;
};

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  Planted Make() {
    Planted out;
    const int n = Int(3, 7);
    for (int i = 0; i < n; ++i) {
      const double p = Int(-8, 8) / 4.0;
      out.point.push_back(p);
      const bool fixed = Int(0, 9) == 0;
      const Interval range =
          fixed ? Interval(p) : Interval(p - Int(0, 6) / 4.0, p + Int(1, 6) / 4.0);
      const VariableKind kinds[] = {VariableKind::kSystem, VariableKind::kSystem,
                                    VariableKind::kSecondary, VariableKind::kCartesian,
                                    VariableKind::kDummy};
      AddVar(out.system, "v" + std::to_string(i), range, kinds[Int(0, 4)]);
    }
    const int m = Int(2, 7);
    for (int e = 0; e < m; ++e) AddEquation(out);
    return out;
  }

 private:
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double Coefficient() {
    const int c = Int(1, 3);
    return Int(0, 1) ? c : -c;
  }
  int Var(const Planted& p) { return Int(0, static_cast<int>(p.point.size()) - 1); }

  Monomial RandomMonomial(const Planted& p) {
    Monomial m{Coefficient(), {}};
    const int factors = Int(1, 2);
    for (int f = 0; f < factors; ++f) m.factors.push_back({Var(p), FactorKind::kPower, Int(1, 2)});
    m.Canonicalize();
    return m;
  }

  void AddEquation(Planted& p) {
    std::vector<Monomial> terms;
    const int shape = Int(0, 9);
    if (shape <= 2) {  // two-variable linear: feeds levels 2 and 3
      terms = {Monomial{Coefficient(), {{Var(p), FactorKind::kPower, 1}}},
               Monomial{Coefficient(), {{Var(p), FactorKind::kPower, 1}}}};
    } else if (shape == 3) {  // a*x = b
      terms = {Monomial{Coefficient(), {{Var(p), FactorKind::kPower, 1}}}};
    } else {
      const int count = Int(1, 4);
      for (int t = 0; t < count; ++t) terms.push_back(RandomMonomial(p));
    }
    Equation probe;
    probe.terms = terms;
    probe.Normalize();
    if (probe.terms.empty()) return;
    const double value = EvaluateLhs(probe, p.point);  // exact: dyadic point, small integers
    const int kind = Int(0, 9);
    const EquationRole role = Int(0, 5) == 0 ? EquationRole::kCoord : EquationRole::kSystem;
    if (kind == 0) {
      AddEq(p.system, terms, value + Int(0, 2), Comparison::kLessEqual, role);
    } else if (kind == 1) {
      AddEq(p.system, terms, value - Int(0, 2), Comparison::kGreaterEqual, role);
    } else {
      AddEq(p.system, terms, value, Comparison::kEqual, role);
    }
  }

  std::mt19937 rng_;
};

// |lhs - rhs| bound for an equation evaluated at a point whose monomials are about that large.
double Tolerance(const Equation& eq, const std::vector<double>& x) {
  double mag = std::fabs(eq.rhs);
  for (const Monomial& m : eq.terms) {
    Equation single;
    single.terms = {m};
    mag += std::fabs(EvaluateLhs(single, x));
  }
  return 1e-9 * std::max(1.0, mag);
}

void CheckPrepared(const Planted& planted, const PreparedSystem& prep, int level) {
  const std::vector<double>& p = planted.point;
  ASSERT_FALSE(prep.inconsistent) << prep.inconsistency;
  ASSERT_EQ(prep.classes.size(), prep.system.equations.size());
  const VariableMap& map = prep.map;
  ASSERT_EQ(map.simplified_size(), static_cast<int>(prep.system.variables.size()));
  const std::vector<double> ps = map.ToSimplified(p);
  for (size_t k = 0; k < ps.size(); ++k)
    EXPECT_TRUE(prep.system.variables[k].range.Contains(ps[k]))
        << prep.system.variables[k].name << " = " << ps[k] << " outside "
        << prep.system.variables[k].range;
  for (const Equation& eq : prep.system.equations)
    EXPECT_LE(std::fabs(Residual(eq, ps)), Tolerance(eq, ps)) << ToString(eq.where);

  const std::vector<double> back = map.ToOriginal(ps);
  Box point_box(ps.begin(), ps.end());
  const Box box = map.ToOriginal(point_box);
  for (size_t i = 0; i < p.size(); ++i) {
    if (!map.images()[i].free) {
      EXPECT_NEAR(back[i], p[i], 1e-9) << "variable " << i;
    }
    EXPECT_TRUE(box[i].Contains(p[i]))
        << "variable " << i << " level " << level << " box " << box[i] << " p " << p[i];
  }
  // Restarting from the planted box gives a box holding the planted simplified point.
  Box original_box(p.begin(), p.end());
  const Box restart = map.ToSimplified(original_box);
  for (size_t k = 0; k < ps.size(); ++k) EXPECT_TRUE(restart[k].Contains(ps[k])) << k;
}

TEST(Planted, EveryLevelKeepsThePlantedSolution) {
  int eliminated = 0, dummies = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const Planted planted = Generator(seed).Make();
    for (int level = 0; level <= 3; ++level) {
      for (int dummify = 0; dummify <= 4; ++dummify) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " level " + std::to_string(level) +
                     " dummify " + std::to_string(dummify));
        Params params;
        params.simplification_level = level;
        params.dummify = dummify;
        const PreparedSystem prep = Prepare(planted.system, params);
        CheckPrepared(planted, prep, level);
        if (::testing::Test::HasFailure()) return;
        for (const SimplifiedSource& s : prep.map.sources()) dummies += s.original < 0;
        for (const VariableImage& im : prep.map.images())
          eliminated += !im.free && (im.terms.size() != 1 || im.constant != 0.0);
      }
    }
  }
  // The generator must actually exercise substitution and dummification.
  EXPECT_GT(eliminated, 1000);
  EXPECT_GT(dummies, 1000);
}

TEST(Planted, ContradictionIsDetected) {
  // Planted systems plus one equation the planted point violates: at level >= 1 the two linear
  // relations x = a and x + y = b, y = c pin every variable, so the contradiction becomes 0 = d.
  for (unsigned seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    System s;
    const int x = AddVar(s, "x", {-4, 4}), y = AddVar(s, "y", {-4, 4});
    const double px = std::uniform_int_distribution<int>(-8, 8)(rng) / 4.0;
    const double py = std::uniform_int_distribution<int>(-8, 8)(rng) / 4.0;
    AddEq(s, {Monomial{2, {{x, FactorKind::kPower, 1}}}}, 2 * px);
    AddEq(s, {Monomial{1, {{x, FactorKind::kPower, 1}}}, Monomial{1, {{y, FactorKind::kPower, 1}}}},
          px + py);
    AddEq(s, {Monomial{1, {{x, FactorKind::kPower, 1}, {y, FactorKind::kPower, 2}}}},
          px * py * py + 0.5, Comparison::kEqual, EquationRole::kSystem, 7);
    Params params;
    params.simplification_level = 2;
    const PreparedSystem prep = Prepare(s, params);
    EXPECT_TRUE(prep.inconsistent);
    EXPECT_NE(prep.inconsistency.find("test.cuik:7:1"), std::string::npos) << prep.inconsistency;
    params.simplification_level = 0;
    EXPECT_FALSE(Prepare(s, params).inconsistent);
  }
}

}  // namespace
}  // namespace cuik
