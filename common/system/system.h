// The equation system in canonical form: variables with ranges and roles, scalar equations as
// sums of monomials compared with a constant, matrix (loop) equations kept for the atlas, and the
// search criterion. Parsed from a `.cuik` file (expr/cuik_parser.h), transformed by preparation
// (prepare/prepare.h), read by the contractors (prune/).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "diag/diagnostic.h"
#include "interval/interval.h"

namespace cuik {

/// The role of a variable (FORMATS.md §1.2).
enum class VariableKind : uint8_t {
  kSystem,     ///< configuration variable: bisected and reported
  kSecondary,  ///< derivable from system variables: bisected (as the original does) and reported
  kDummy,      ///< auxiliary linearisation variable: neither bisected nor reported
  kCartesian,  ///< coordinate of a point: reported, not bisected
  kVelocity,   ///< dynamics velocity `diff(x)`: kept, unused by the position solver
};

/// A variable of the system.
struct Variable {
  std::string name;                          ///< identifier as written (case-sensitive)
  VariableKind kind = VariableKind::kSystem;  ///< role
  Interval range;                            ///< initial range
  bool circular = false;                     ///< declared with `~ [-pi,pi]` (S^1 topology)
  bool non_dynamic = false;                  ///< declared in `[NON DYNAMIC VARS]`
  SourceLocation where;                      ///< declaration
};

/// What a factor applies to its variable.
enum class FactorKind : uint8_t { kPower, kSin, kCos, kTan, kExp, kPwp };

/// One factor of a monomial: (kind(x_var))^exponent, e.g. x^2, sin(t), cos(t)^2.
struct Factor {
  int var = 0;                         ///< variable index
  FactorKind kind = FactorKind::kPower;  ///< function applied to the variable
  int exponent = 1;                    ///< integer power >= 1 applied after the function
  friend bool operator==(const Factor&, const Factor&) = default;
};

/// coefficient * product of factors. Factors are sorted by (var, kind) with equal pairs merged,
/// so equal monomials compare equal. No factors means a constant.
struct Monomial {
  double coefficient = 0.0;    ///< multiplies the product
  std::vector<Factor> factors;  ///< canonical order (see Canonicalize)

  /// Total polynomial degree (non-power factors count their exponent too).
  int Degree() const;
  /// True when every factor is a power of a variable.
  bool IsPolynomial() const;
  /// Sorts the factors and merges repeated ones (x*x -> x^2).
  void Canonicalize();
};

/// How the left-hand side compares with the right-hand constant.
enum class Comparison : uint8_t { kEqual, kLessEqual, kGreaterEqual };

/// The section an equation came from (FORMATS.md §1.2).
enum class EquationRole : uint8_t { kSystem, kCoord, kDummy, kNonDynamic, kVelocity };

/// Shape of an equation, used to choose dummification and relaxations (ALGORITHMS.md §6.1.4).
enum class EquationClass : uint8_t {
  kLinear,           ///< sum a_i x_i
  kParabola,         ///< x^2 + a*y = b
  kSaddle,           ///< x*y + a*z = b
  kBilinearMonomial, ///< x*y = b
  kCircle,           ///< x^2 + y^2 = r^2
  kSphere,           ///< x^2 + y^2 + z^2 = r^2
  kGeneral,          ///< anything else
};

/// A scalar equation or inequality: sum of terms `cmp` rhs. Terms never hold a constant monomial
/// (constants are folded into rhs) and never hold two equal factor lists (they are merged).
struct Equation {
  std::vector<Monomial> terms;             ///< left-hand side
  Comparison cmp = Comparison::kEqual;     ///< relation
  double rhs = 0.0;                        ///< right-hand constant
  EquationRole role = EquationRole::kSystem;  ///< section it came from
  SourceLocation where;                    ///< position of its first token

  /// True for `=`.
  bool IsEquality() const { return cmp == Comparison::kEqual; }
  /// Largest monomial degree.
  int Degree() const;
  /// True when every term is polynomial.
  bool IsPolynomial() const;
  /// Merges equal monomials and drops zero ones; moves constant terms into rhs.
  void Normalize();
};

/// One factor of a matrix equation (FORMATS.md §1.5), kept as parsed.
struct MatrixFactor {
  std::string function;          ///< lower-case name: tx ty tz rx ry rz drx ... tr tv pa dpa_u ...
  std::vector<double> constants;  ///< constant arguments (Tr: 12 numbers, Tv: 3, Pa: 12, ...)
  std::vector<int> vars;         ///< variable arguments (-1 where the argument is a constant)
  bool inverse = false;          ///< followed by ^-1
  double scale = 1.0;            ///< velocity terms may be scaled by a constant
  int scale_var = -1;            ///< ... or by diff(v): index of that velocity variable
};

/// T1 * T2 * ... = Id (or, for velocity equations, a sum of such products = ZE).
struct MatrixEquation {
  std::vector<std::vector<MatrixFactor>> products;  ///< summands, each a product of factors
  bool equals_zero = false;                         ///< `= ZE` rather than `= Id`
  EquationRole role = EquationRole::kSystem;        ///< section
  SourceLocation where;                             ///< first token
};

/// The `[SEARCH]` box-selection order.
enum class SearchOrder : uint8_t { kDepthFirst, kBreadthFirst, kMinimize };

/// A system of equations as parsed, or after preparation.
struct System {
  std::vector<Variable> variables;               ///< in declaration order
  std::vector<Equation> equations;               ///< scalar equations, in file order
  std::vector<MatrixEquation> matrix_equations;  ///< loop equations (refused by `solve`)
  SearchOrder search = SearchOrder::kDepthFirst; ///< box order
  std::vector<Monomial> objective;               ///< MIN criterion terms (kMinimize only)
  double objective_constant = 0.0;               ///< constant part of the criterion
  std::string source_file;                       ///< path read from ("" for generated systems)
  std::string source_text;                       ///< verbatim text, echoed into `.sol`

  /// Index of the variable called name, or -1.
  int FindVariable(const std::string& name) const;
  /// True when the system holds matrix equations.
  bool HasMatrixEquations() const { return !matrix_equations.empty(); }
};

/// Printable names, for messages and writers.
const char* ToString(VariableKind kind);
const char* ToString(EquationClass cls);
const char* ToString(Comparison cmp);

/// Classifies an equation by shape (polynomial equalities only; everything else is kGeneral,
/// inequalities too).
EquationClass Classify(const Equation& eq);

/// Interval image of a monomial over a box.
Interval Evaluate(const Monomial& m, const std::vector<Interval>& box);
/// Interval image of an equation's left-hand side over a box.
Interval EvaluateLhs(const Equation& eq, const std::vector<Interval>& box);
/// Point value of an equation's left-hand side (plain floating point).
double EvaluateLhs(const Equation& eq, const std::vector<double>& point);
/// The set the left-hand side must lie in: [rhs, rhs], [-inf, rhs] or [rhs, +inf].
Interval AllowedRange(const Equation& eq);
/// Residual lhs - rhs at a point (for inequalities, the amount of violation, 0 when satisfied).
double Residual(const Equation& eq, const std::vector<double>& point);
/// Largest |Residual| over the scalar equations of system at point (0 for no equations).
double MaxResidual(const System& system, const std::vector<double>& point);

}  // namespace cuik
