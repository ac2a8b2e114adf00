// State shared by the pieces of the `.cuik` parser (sections, scalar equations, matrix
// equations): the token stream, the system being built, the constants and the parameters.
// Internal to expr/; the public entry point is expr/cuik_parser.h.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "expr/constant_expression.h"
#include "expr/lexer.h"
#include "param/params.h"
#include "system/system.h"

namespace cuik {

/// Limits of FORMATS-conforming inputs; exceeding one is a located error.
inline constexpr size_t kMaxCuikFileBytes = size_t{64} << 20;
inline constexpr size_t kMaxVariables = 100000;
inline constexpr size_t kMaxEquations = 1000000;
inline constexpr size_t kMaxTermsPerEquation = 10000;
inline constexpr int kMaxExponent = 64;

/// The parser's mutable state. Borrows params; owns the system under construction.
class CuikParseContext {
 public:
  /// Parses text (borrowed) reporting errors against file_name.
  CuikParseContext(std::string_view text, const std::string& file_name, const Params& params);

  /// Evaluates a constant expression at the current token.
  double ParseConstant();
  /// Evaluates one constant primary (number, PI, constant, function call) at the current token.
  double ParseConstantPrimary();
  /// Index of a declared variable, or -1.
  int VariableIndex(std::string_view name) const;
  /// True when name is a declared constant.
  bool IsConstant(std::string_view name) const;
  /// Checks that token can name a new variable/constant: not a keyword, not already used.
  void CheckNewName(const Token& token, std::string_view full_name) const;
  /// Appends a variable (enforcing the variable-count limit).
  void AddVariable(Variable v, const Token& at);
  /// Defines a constant.
  void AddConstant(const Token& name, double value);
  /// Starts from base's variables and equations and the given constants (an `[EQUATIONS]`
  /// file extends a generated system).
  void Seed(const System& base, const std::vector<std::pair<std::string, double>>& constants);
  /// Value of a constant (must exist).
  double ConstantValue(std::string_view name) const;
  /// Throws when token starts an old-style `T(` transform.
  void RejectOldTransform(const Token& token);

  TokenStream tokens;  ///< input
  System system;       ///< result under construction

 private:
  double Resolve(TokenStream& tokens, const Token& name);

  const Params& params_;
  ExpressionDialect dialect_;
  std::unordered_map<std::string, double> constants_;
  std::unordered_map<std::string, int> variables_;
};

/// Parses a signed sum of monomials (an equation side or a MIN criterion) into terms; constant
/// monomials have no factors. `term_budget` is decremented per monomial (limit check).
void ParseMonomialSum(CuikParseContext& ctx, std::vector<Monomial>* terms, size_t* term_budget);
/// Parses `<sum> cmp <sum> ;` at the current token.
Equation ParseScalarEquation(CuikParseContext& ctx, EquationRole role);
/// Checks every factor exponent of terms against kMaxExponent (after merging x*x...).
void CheckExponents(CuikParseContext& ctx, const std::vector<Monomial>& terms, const Token& at);

/// True when the statement at the current token is a matrix equation (looks ahead only).
bool StartsMatrixEquation(CuikParseContext& ctx);
/// Parses `T1*T2*... = Id ;` (or a velocity sum `= ZE ;`) at the current token.
MatrixEquation ParseMatrixEquation(CuikParseContext& ctx, EquationRole role);

}  // namespace cuik
