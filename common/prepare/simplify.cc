#include "prepare/simplify.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace cuik {
namespace {

/// What limits the elimination of each variable.
struct Restrictions {
  std::vector<bool> in_matrix;      ///< used by a matrix equation
  std::vector<unsigned> functions;  ///< bit k set: some factor of kind k applies to it
};

Restrictions ComputeRestrictions(const System& sys) {
  const size_t n = sys.variables.size();
  Restrictions r{std::vector<bool>(n, false), std::vector<unsigned>(n, 0)};
  auto mark = [&](const std::vector<Monomial>& terms) {
    for (const Monomial& m : terms)
      for (const Factor& f : m.factors)
        if (f.kind != FactorKind::kPower) r.functions[f.var] |= 1u << static_cast<unsigned>(f.kind);
  };
  for (const Equation& eq : sys.equations) mark(eq.terms);
  mark(sys.objective);
  for (const MatrixEquation& eq : sys.matrix_equations)
    for (const auto& product : eq.products)
      for (const MatrixFactor& f : product) {
        for (int v : f.vars)
          if (v >= 0) r.in_matrix[v] = true;
        if (f.scale_var >= 0) r.in_matrix[f.scale_var] = true;
      }
  return r;
}

bool Allowed(const Substitution& s, const Workspace& ws, const Restrictions& r) {
  if (ws.status[s.x] != VariableStatus::kAlive || r.in_matrix[s.x]) return false;
  if (!s.IsConstant()) {
    if (ws.status[s.y] != VariableStatus::kAlive) return false;
    if (ws.system.variables[s.x].circular) return false;
    if (s.beta_enclosure.Mignitude() == 0.0) return false;  // the crop of y would be unbounded
  }
  for (unsigned k = 0; k < 8; ++k)
    if ((r.functions[s.x] >> k & 1u) && !CanRewrite(s, static_cast<FactorKind>(k))) return false;
  return true;
}

// q = a / b, exact when the remainder a - q*b vanishes.
bool DivideExactly(double a, double b, double& q) {
  q = a / b;
  return std::isfinite(q) && std::fma(q, b, -a) == 0.0;
}

struct Candidate {
  Substitution s;
  int equation = -1;  ///< source equation, -1 for a fixed range
  int category = 0;   ///< 0 fixed range, 1 constant from an equation, 2 two-variable relation

  auto Rank(const Workspace& ws) const {
    const bool system_var = ws.system.variables[s.x].kind == VariableKind::kSystem;
    return std::make_tuple(category, system_var, !s.exact, equation, s.x);
  }
};

Substitution ConstantSubstitution(int x, double b, double a) {
  Substitution s;
  s.x = x;
  s.exact = DivideExactly(b, a, s.alpha);
  s.alpha_enclosure = s.exact ? Interval(s.alpha) : Interval(b) / Interval(a);
  return s;
}

// x = c/a - (b/a)*y from a*x + b*y = c.
Substitution LinearSubstitution(int x, double a, int y, double b, double c) {
  Substitution s;
  s.x = x;
  s.y = y;
  double q = 0.0;
  const bool exact_alpha = DivideExactly(c, a, s.alpha);
  const bool exact_beta = DivideExactly(b, a, q);
  s.beta = -q;
  s.exact = exact_alpha && exact_beta;
  s.alpha_enclosure = exact_alpha ? Interval(s.alpha) : Interval(c) / Interval(a);
  s.beta_enclosure = exact_beta ? Interval(s.beta) : -(Interval(b) / Interval(a));
  return s;
}

Interval Inflate(const Interval& x, double d) { return {RoundDown(x.lo - d), RoundUp(x.hi + d)}; }

// A tainted source's coefficients carry rounding: widen the enclosures by the assumed bound on it
// (errors of kTaintTolerance * scale in the pivot a and in the other coefficients).
void WidenForTaint(Substitution& s, double scale, double pivot) {
  const double d = kTaintTolerance * scale / std::fabs(pivot);
  s.alpha_enclosure = Inflate(s.alpha_enclosure, RoundUp(d * (1.0 + std::fabs(s.alpha))));
  if (!s.IsConstant())
    s.beta_enclosure = Inflate(s.beta_enclosure, RoundUp(d * (1.0 + std::fabs(s.beta))));
}

// The substitutions equation e offers at this level.
void CollectFromEquation(const Workspace& ws, int e, int level, std::vector<Candidate>& out) {
  const Equation& eq = ws.system.equations[e];
  if (!IsSubstitutionSource(eq)) return;
  if (eq.terms.size() == 1 && eq.terms[0].factors.size() == 1) {
    const Monomial& m = eq.terms[0];
    const Factor& f = m.factors[0];
    if (f.exponent == 1) {
      Substitution s = ConstantSubstitution(f.var, eq.rhs, m.coefficient);
      if (ws.tainted[e]) WidenForTaint(s, ws.scale[e], m.coefficient);
      out.push_back({s, e, 1});
    } else if (eq.rhs == 0.0) {  // a*x^n = 0 has the single root 0
      out.push_back({ConstantSubstitution(f.var, 0.0, 1.0), e, 1});
    }
    return;
  }
  if (level < 2 || eq.terms.size() != 2) return;
  const Monomial& m0 = eq.terms[0];
  const Monomial& m1 = eq.terms[1];
  if (!IsLinearTerm(m0) || !IsLinearTerm(m1)) return;
  for (int pivot = 0; pivot < 2; ++pivot) {
    const Monomial& a = pivot == 0 ? m0 : m1;
    const Monomial& b = pivot == 0 ? m1 : m0;
    Substitution s = LinearSubstitution(a.factors[0].var, a.coefficient, b.factors[0].var,
                                        b.coefficient, eq.rhs);
    if (level < 3 && !s.exact) continue;
    if (ws.tainted[e]) WidenForTaint(s, ws.scale[e], a.coefficient);
    out.push_back({s, e, 2});
  }
}

std::optional<Candidate> BestCandidate(const Workspace& ws, int level) {
  const Restrictions r = ComputeRestrictions(ws.system);
  std::vector<Candidate> all;
  for (size_t i = 0; i < ws.system.variables.size(); ++i) {
    const Interval& range = ws.system.variables[i].range;
    if (ws.status[i] == VariableStatus::kAlive && range.lo == range.hi && std::isfinite(range.lo))
      all.push_back({ConstantSubstitution(static_cast<int>(i), range.lo, 1.0), -1, 0});
  }
  for (int e = 0; e < ws.size(); ++e) CollectFromEquation(ws, e, level, all);
  std::optional<Candidate> best;
  for (const Candidate& c : all) {
    if (!Allowed(c.s, ws, r)) continue;
    if (!best || c.Rank(ws) < best->Rank(ws)) best = c;
  }
  return best;
}

}  // namespace

int EffectiveLevel(const System& system, int level) {
  level = std::clamp(level, 0, 3);
  bool polynomial = !system.HasMatrixEquations();
  for (const Equation& eq : system.equations) polynomial = polynomial && eq.IsPolynomial();
  for (const Monomial& m : system.objective) polynomial = polynomial && m.IsPolynomial();
  return polynomial ? level : std::min(level, 2);
}

void Simplify(Workspace& ws, int level) {
  level = EffectiveLevel(ws.system, level);
  if (level == 0) return;
  while (!ws.inconsistent) {
    const std::optional<Candidate> best = BestCandidate(ws, level);
    if (!best) break;
    std::string origin;
    if (best->equation >= 0) {
      origin = ToString(ws.system.equations[best->equation].where);
      if (origin.empty()) origin = "equation";
      ws.EraseEquation(best->equation);
    } else {
      origin = "range of " + ws.system.variables[best->s.x].name;
    }
    ws.Apply(best->s, origin);
  }
}

}  // namespace cuik
