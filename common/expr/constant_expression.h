// Parse-time evaluation of constant expressions (FORMATS.md §1.3 for `.cuik`, §3 for `.param`):
// a recursive-descent parser over a TokenStream that computes a double directly. Domain errors
// (division by zero, sqrt of a negative number, ...) are located InputErrors, never NaN.
#pragma once

#include <functional>
#include <string_view>

#include "expr/lexer.h"

namespace cuik {

/// Deepest nesting of parentheses/unary operators accepted (guards the recursion).
inline constexpr int kMaxExpressionDepth = 200;

/// The language variant: which functions and operators exist and how names are resolved.
struct ExpressionDialect {
  /// `.param` language: AND OR NOT, TRUE FALSE ON OFF, log; no cot/asin/acos/atan/abs/pwp.
  bool param_language = false;
  /// Value of an identifier that is not built in. Called after the identifier is consumed; may
  /// consume more tokens (e.g. `PARAMETER(NAME)`); throws InputError when the name is invalid.
  std::function<double(TokenStream& tokens, const Token& name)> resolve;
};

/// True when name (any case) is a function of the dialect.
bool IsExpressionFunction(std::string_view name, bool param_language);

/// Evaluates constant expressions read from a token stream (borrowed, not owned).
class ConstantExpressionParser {
 public:
  /// Reads from tokens using dialect (both must outlive the parser).
  ConstantExpressionParser(TokenStream& tokens, const ExpressionDialect& dialect)
      : tokens_(tokens), dialect_(dialect) {}
  /// Parses and evaluates a whole expression (ternary level); stops before the first token that
  /// cannot continue it.
  double Parse();
  /// Parses and evaluates one primary: number, name, function call or parenthesised expression.
  double ParsePrimary();

 private:
  double ParseTernary();
  double ParseOr();
  double ParseAnd();
  double ParseNot();
  double ParseComparison();
  double ParseAdditive();
  double ParseMultiplicative();
  double ParseUnary();
  double ParsePower();
  double ParseCall(const Token& name);
  double Logical(const Token& op, double value);
  double Checked(const Token& at, double value, bool operands_finite);

  TokenStream& tokens_;
  const ExpressionDialect& dialect_;
  int depth_ = 0;
};

}  // namespace cuik
