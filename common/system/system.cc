#include "system/system.h"

#include <algorithm>
#include <cmath>

namespace cuik {

int Monomial::Degree() const {
  int d = 0;
  for (const Factor& f : factors) d += f.exponent;
  return d;
}

bool Monomial::IsPolynomial() const {
  return std::all_of(factors.begin(), factors.end(),
                     [](const Factor& f) { return f.kind == FactorKind::kPower; });
}

void Monomial::Canonicalize() {
  std::sort(factors.begin(), factors.end(), [](const Factor& a, const Factor& b) {
    return a.var != b.var ? a.var < b.var : a.kind < b.kind;
  });
  std::vector<Factor> merged;
  for (const Factor& f : factors) {
    if (!merged.empty() && merged.back().var == f.var && merged.back().kind == f.kind) {
      merged.back().exponent += f.exponent;
    } else {
      merged.push_back(f);
    }
  }
  factors = std::move(merged);
}

int Equation::Degree() const {
  int d = 0;
  for (const Monomial& m : terms) d = std::max(d, m.Degree());
  return d;
}

bool Equation::IsPolynomial() const {
  return std::all_of(terms.begin(), terms.end(), [](const Monomial& m) { return m.IsPolynomial(); });
}

void Equation::Normalize() {
  std::vector<Monomial> out;
  for (Monomial m : terms) {
    m.Canonicalize();
    if (m.factors.empty()) {
      rhs -= m.coefficient;
      continue;
    }
    auto same = std::find_if(out.begin(), out.end(),
                             [&](const Monomial& o) { return o.factors == m.factors; });
    if (same != out.end()) {
      same->coefficient += m.coefficient;
    } else {
      out.push_back(std::move(m));
    }
  }
  std::erase_if(out, [](const Monomial& m) { return m.coefficient == 0.0; });
  terms = std::move(out);
}

int System::FindVariable(const std::string& name) const {
  for (size_t i = 0; i < variables.size(); ++i)
    if (variables[i].name == name) return static_cast<int>(i);
  return -1;
}

const char* ToString(VariableKind kind) {
  switch (kind) {
    case VariableKind::kSystem: return "system";
    case VariableKind::kSecondary: return "secondary";
    case VariableKind::kDummy: return "dummy";
    case VariableKind::kCartesian: return "cartesian";
    case VariableKind::kVelocity: return "velocity";
  }
  return "?";
}

const char* ToString(EquationClass cls) {
  switch (cls) {
    case EquationClass::kLinear: return "linear";
    case EquationClass::kParabola: return "parabola";
    case EquationClass::kSaddle: return "saddle";
    case EquationClass::kBilinearMonomial: return "bilinear";
    case EquationClass::kCircle: return "circle";
    case EquationClass::kSphere: return "sphere";
    case EquationClass::kGeneral: return "general";
  }
  return "?";
}

const char* ToString(Comparison cmp) {
  switch (cmp) {
    case Comparison::kEqual: return "=";
    case Comparison::kLessEqual: return "<=";
    case Comparison::kGreaterEqual: return ">=";
  }
  return "?";
}

namespace {

bool IsSquareOfVariable(const Monomial& m) {
  return m.factors.size() == 1 && m.factors[0].kind == FactorKind::kPower && m.factors[0].exponent == 2;
}
bool IsProductOfTwo(const Monomial& m) {
  return m.factors.size() == 2 && m.factors[0].kind == FactorKind::kPower &&
         m.factors[1].kind == FactorKind::kPower && m.factors[0].exponent == 1 &&
         m.factors[1].exponent == 1;
}
bool IsLinear(const Monomial& m) {
  return m.factors.size() == 1 && m.factors[0].kind == FactorKind::kPower && m.factors[0].exponent == 1;
}

}  // namespace

EquationClass Classify(const Equation& eq) {
  if (!eq.IsPolynomial()) return EquationClass::kGeneral;
  int linear = 0, squares = 0, products = 0;
  bool unit_squares = true;
  double square_coefficient = 0.0;
  for (const Monomial& m : eq.terms) {
    if (IsLinear(m)) {
      ++linear;
    } else if (IsSquareOfVariable(m)) {
      if (squares > 0 && m.coefficient != square_coefficient) unit_squares = false;
      square_coefficient = m.coefficient;
      ++squares;
    } else if (IsProductOfTwo(m)) {
      ++products;
    } else {
      return EquationClass::kGeneral;
    }
  }
  if (squares == 0 && products == 0) return EquationClass::kLinear;
  if (!eq.IsEquality()) return EquationClass::kGeneral;
  if (products == 0 && linear == 0 && unit_squares) {
    if (squares == 2) return EquationClass::kCircle;
    if (squares == 3) return EquationClass::kSphere;
  }
  if (squares == 1 && products == 0 && linear == 1) return EquationClass::kParabola;
  if (squares == 0 && products == 1 && linear == 1) return EquationClass::kSaddle;
  if (squares == 0 && products == 1 && linear == 0) return EquationClass::kBilinearMonomial;
  return EquationClass::kGeneral;
}

namespace {

Interval EvaluateFactor(const Factor& f, const Interval& x) {
  Interval base;
  switch (f.kind) {
    case FactorKind::kPower: return Pow(x, f.exponent);
    case FactorKind::kSin: base = Sin(x); break;
    case FactorKind::kCos: base = Cos(x); break;
    case FactorKind::kTan: base = Tan(x); break;
    case FactorKind::kExp: base = Exp(x); break;
    case FactorKind::kPwp: base = Pwp(x); break;
  }
  return Pow(base, f.exponent);
}

double EvaluateFactor(const Factor& f, double x) {
  double base = x;
  switch (f.kind) {
    case FactorKind::kPower: break;
    case FactorKind::kSin: base = std::sin(x); break;
    case FactorKind::kCos: base = std::cos(x); break;
    case FactorKind::kTan: base = std::tan(x); break;
    case FactorKind::kExp: base = std::exp(x); break;
    case FactorKind::kPwp: base = x < 0 ? x * x : 0.0; break;
  }
  double r = 1.0;
  for (int i = 0; i < f.exponent; ++i) r *= base;
  return r;
}

}  // namespace

Interval Evaluate(const Monomial& m, const std::vector<Interval>& box) {
  Interval r(m.coefficient);
  for (const Factor& f : m.factors) r = r * EvaluateFactor(f, box[f.var]);
  return r;
}

Interval EvaluateLhs(const Equation& eq, const std::vector<Interval>& box) {
  Interval r(0.0);
  for (const Monomial& m : eq.terms) r = r + Evaluate(m, box);
  return r;
}

double EvaluateLhs(const Equation& eq, const std::vector<double>& point) {
  double r = 0.0;
  for (const Monomial& m : eq.terms) {
    double v = m.coefficient;
    for (const Factor& f : m.factors) v *= EvaluateFactor(f, point[f.var]);
    r += v;
  }
  return r;
}

Interval AllowedRange(const Equation& eq) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (eq.cmp) {
    case Comparison::kEqual: return Interval(eq.rhs);
    case Comparison::kLessEqual: return {-kInf, eq.rhs};
    case Comparison::kGreaterEqual: return {eq.rhs, kInf};
  }
  return Interval::Entire();
}

double Residual(const Equation& eq, const std::vector<double>& point) {
  const double d = EvaluateLhs(eq, point) - eq.rhs;
  switch (eq.cmp) {
    case Comparison::kEqual: return d;
    case Comparison::kLessEqual: return std::max(0.0, d);
    case Comparison::kGreaterEqual: return std::min(0.0, d);
  }
  return d;
}

double MaxResidual(const System& system, const std::vector<double>& point) {
  double worst = 0.0;
  for (const Equation& eq : system.equations) worst = std::max(worst, std::abs(Residual(eq, point)));
  return worst;
}

}  // namespace cuik
