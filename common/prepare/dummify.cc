#include "prepare/dummify.h"

#include <map>

namespace cuik {
namespace {

bool IsQuadratic(const Monomial& m) { return m.IsPolynomial() && m.Degree() == 2; }

std::string DummyName(const System& system, const std::vector<Factor>& factors) {
  const std::vector<Variable>& v = system.variables;
  std::string name = factors.size() == 1
                         ? "dummy_" + v[factors[0].var].name + "_2"
                         : "dummy_" + v[factors[0].var].name + "_" + v[factors[1].var].name;
  while (system.FindVariable(name) >= 0) name += "_";  // never capture a user's variable
  return name;
}

Interval DummyRange(const System& system, const std::vector<Factor>& factors) {
  const std::vector<Variable>& v = system.variables;
  if (factors.size() == 1) return Sqr(v[factors[0].var].range);
  return v[factors[0].var].range * v[factors[1].var].range;
}

/// The dummies created so far, keyed by the monomial they replace.
class DummyTable {
 public:
  explicit DummyTable(System& system) : system_(system) {}

  /// Index of the dummy standing for factors (created with its equation on first use).
  int Get(const std::vector<Factor>& factors) {
    auto it = index_.find(Key(factors));
    if (it != index_.end()) return it->second;
    const int d = static_cast<int>(system_.variables.size());
    Variable var;
    var.name = DummyName(system_, factors);
    var.kind = VariableKind::kDummy;
    var.range = DummyRange(system_, factors);
    system_.variables.push_back(std::move(var));
    Equation eq;
    eq.terms = {Monomial{1.0, factors}, Monomial{-1.0, {Factor{d, FactorKind::kPower, 1}}}};
    eq.role = EquationRole::kDummy;
    eq.Normalize();
    new_equations_.push_back(std::move(eq));
    index_.emplace(Key(factors), d);
    definitions_.push_back(factors);
    return d;
  }
  /// The dummy equations, in creation order.
  std::vector<Equation>& new_equations() { return new_equations_; }
  /// The monomial of each dummy, in creation order.
  std::vector<std::vector<Factor>>& definitions() { return definitions_; }

 private:
  static std::vector<int> Key(const std::vector<Factor>& factors) {
    std::vector<int> key;
    for (const Factor& f : factors) key.insert(key.end(), {f.var, f.exponent});
    return key;
  }
  System& system_;
  std::map<std::vector<int>, int> index_;
  std::vector<Equation> new_equations_;
  std::vector<std::vector<Factor>> definitions_;
};

}  // namespace

bool KeptByDummify(const Equation& eq, int level) {
  if (level <= 0 || level > 4) return true;
  if (eq.role == EquationRole::kDummy || !eq.IsPolynomial() || eq.Degree() != 2 ||
      eq.terms.size() <= 1)
    return true;
  if (!eq.IsEquality()) return level >= 3;
  const bool keep_round = level == 1 || level == 3;  // circles, spheres, bilinear monomials
  switch (Classify(eq)) {
    case EquationClass::kLinear:
    case EquationClass::kParabola:
    case EquationClass::kSaddle:
      return true;
    case EquationClass::kCircle:
    case EquationClass::kSphere:
    case EquationClass::kBilinearMonomial:
      return keep_round;
    case EquationClass::kGeneral:
      return false;
  }
  return false;
}

std::vector<std::vector<Factor>> Dummify(System& system, int level) {
  DummyTable table(system);
  const size_t original_count = system.equations.size();
  for (size_t e = 0; e < original_count; ++e) {
    if (KeptByDummify(system.equations[e], level)) continue;
    // New dummy equations wait in the table, so this reference stays valid.
    Equation& eq = system.equations[e];
    for (Monomial& m : eq.terms) {
      if (!IsQuadratic(m)) continue;
      const int d = table.Get(m.factors);
      m.factors = {Factor{d, FactorKind::kPower, 1}};
    }
    eq.Normalize();
  }
  for (Equation& eq : table.new_equations()) system.equations.push_back(std::move(eq));
  return std::move(table.definitions());
}

}  // namespace cuik
