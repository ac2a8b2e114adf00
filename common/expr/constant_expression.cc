#include "expr/constant_expression.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace cuik {

namespace {

struct FunctionInfo {
  const char* name;  // upper case
  int arity;
  bool in_cuik;
  bool in_param;
};

constexpr std::array<FunctionInfo, 13> kFunctions = {{
    {"SIN", 1, true, true},
    {"COS", 1, true, true},
    {"TAN", 1, true, true},
    {"COT", 1, true, false},
    {"ASIN", 1, true, false},
    {"ACOS", 1, true, false},
    {"ATAN", 1, true, false},
    {"ATAN2", 2, true, false},
    {"EXP", 1, true, true},
    {"SQRT", 1, true, true},
    {"ABS", 1, true, false},
    {"PWP", 1, true, false},
    {"LOG", 1, false, true},
}};

const FunctionInfo* FindFunction(const Token& t, bool param_language) {
  for (const FunctionInfo& f : kFunctions)
    if (t.IsWord(f.name) && (param_language ? f.in_param : f.in_cuik)) return &f;
  return nullptr;
}

// Counts recursion depth so that adversarial nesting is an error, not a stack overflow.
class DepthGuard {
 public:
  DepthGuard(int& depth, TokenStream& tokens) : depth_(depth) {
    if (++depth_ > kMaxExpressionDepth)
      tokens.Fail(tokens.Peek(), "expression nested too deeply (more than " +
                                     std::to_string(kMaxExpressionDepth) + " levels)");
  }
  ~DepthGuard() { --depth_; }
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;

 private:
  int& depth_;
};

}  // namespace

bool IsExpressionFunction(std::string_view name, bool param_language) {
  Token t{TokenKind::kIdentifier, name, 0.0, 0, 0};
  return FindFunction(t, param_language) != nullptr;
}

double ConstantExpressionParser::Checked(const Token& at, double value, bool operands_finite) {
  if (std::isnan(value)) tokens_.Fail(at, "undefined result of '" + std::string(at.text) + "'");
  if (operands_finite && std::isinf(value))
    tokens_.Fail(at, "result of '" + std::string(at.text) + "' out of range");
  return value;
}

double ConstantExpressionParser::Parse() { return ParseTernary(); }

double ConstantExpressionParser::ParseTernary() {
  const double condition = ParseOr();
  if (!tokens_.Peek().Is("?")) return condition;
  tokens_.Next();
  const double a = ParseTernary();
  tokens_.Expect(":", "in a conditional expression 'c ? a : b'");
  const double b = ParseTernary();
  return condition != 0.0 ? a : b;
}

double ConstantExpressionParser::Logical(const Token& op, double value) {
  if (value != 0.0 && value != 1.0)
    tokens_.Fail(op, "the operands of " + ToUpper(op.text) + " must be 0/1 (boolean) values");
  return value;
}

double ConstantExpressionParser::ParseOr() {
  double v = ParseAnd();
  while (dialect_.param_language && tokens_.Peek().IsWord("OR")) {
    const Token op = tokens_.Next();
    const double rhs = ParseAnd();
    v = (Logical(op, v) != 0.0 || Logical(op, rhs) != 0.0) ? 1.0 : 0.0;
  }
  return v;
}

double ConstantExpressionParser::ParseAnd() {
  double v = ParseNot();
  while (dialect_.param_language && tokens_.Peek().IsWord("AND")) {
    const Token op = tokens_.Next();
    const double rhs = ParseNot();
    v = (Logical(op, v) != 0.0 && Logical(op, rhs) != 0.0) ? 1.0 : 0.0;
  }
  return v;
}

double ConstantExpressionParser::ParseNot() {
  if (dialect_.param_language && tokens_.Peek().IsWord("NOT")) {
    DepthGuard guard(depth_, tokens_);
    const Token op = tokens_.Next();
    return Logical(op, ParseNot()) != 0.0 ? 0.0 : 1.0;
  }
  return ParseComparison();
}

double ConstantExpressionParser::ParseComparison() {
  const double a = ParseAdditive();
  const Token& t = tokens_.Peek();
  static constexpr std::array<std::string_view, 6> kOps = {"==", "!=", "<=", ">=", "<", ">"};
  for (std::string_view op : kOps) {
    if (!t.Is(op)) continue;
    tokens_.Next();
    const double b = ParseAdditive();
    bool r = false;
    if (op == "==") r = a == b;
    if (op == "!=") r = a != b;
    if (op == "<=") r = a <= b;
    if (op == ">=") r = a >= b;
    if (op == "<") r = a < b;
    if (op == ">") r = a > b;
    return r ? 1.0 : 0.0;
  }
  return a;
}

double ConstantExpressionParser::ParseAdditive() {
  double v = ParseMultiplicative();
  while (tokens_.Peek().Is("+") || tokens_.Peek().Is("-")) {
    const Token op = tokens_.Next();
    const double rhs = ParseMultiplicative();
    const bool finite = std::isfinite(v) && std::isfinite(rhs);
    v = Checked(op, op.Is("+") ? v + rhs : v - rhs, finite);
  }
  return v;
}

double ConstantExpressionParser::ParseMultiplicative() {
  double v = ParseUnary();
  while (tokens_.Peek().Is("*") || tokens_.Peek().Is("/")) {
    const Token op = tokens_.Next();
    const double rhs = ParseUnary();
    if (op.Is("/") && rhs == 0.0) tokens_.Fail(op, "division by zero");
    const bool finite = std::isfinite(v) && std::isfinite(rhs);
    v = Checked(op, op.Is("*") ? v * rhs : v / rhs, finite);
  }
  return v;
}

double ConstantExpressionParser::ParseUnary() {
  DepthGuard guard(depth_, tokens_);
  if (tokens_.Peek().Is("-")) {
    tokens_.Next();
    return -ParseUnary();
  }
  if (tokens_.Peek().Is("+")) {
    tokens_.Next();
    return ParseUnary();
  }
  return ParsePower();
}

double ConstantExpressionParser::ParsePower() {
  const double base = ParsePrimary();
  if (tokens_.Peek().Is("^-1")) {
    const Token op = tokens_.Next();
    if (base == 0.0) tokens_.Fail(op, "division by zero");
    return Checked(op, 1.0 / base, std::isfinite(base));
  }
  if (!tokens_.Peek().Is("^")) return base;
  const Token op = tokens_.Next();
  const double exponent = ParseUnary();  // right associative: 2^3^2 = 2^9
  if (base == 0.0 && exponent < 0.0) tokens_.Fail(op, "division by zero");
  return Checked(op, std::pow(base, exponent), std::isfinite(base) && std::isfinite(exponent));
}

double ConstantExpressionParser::ParsePrimary() {
  const Token t = tokens_.Next();
  if (t.kind == TokenKind::kNumber) return t.number;
  if (t.Is("(")) {
    const double v = ParseTernary();
    tokens_.Expect(")", "to close '('");
    return v;
  }
  if (t.kind != TokenKind::kIdentifier)
    tokens_.Fail(t, "expected a number, a name or '(', found " + Describe(t));
  if (t.IsWord("PI")) return std::numbers::pi;
  if (t.IsWord("INF")) return std::numeric_limits<double>::infinity();
  if (dialect_.param_language && (t.IsWord("TRUE") || t.IsWord("ON"))) return 1.0;
  if (dialect_.param_language && (t.IsWord("FALSE") || t.IsWord("OFF"))) return 0.0;
  if (FindFunction(t, dialect_.param_language) != nullptr) return ParseCall(t);
  return dialect_.resolve(tokens_, t);
}

double ConstantExpressionParser::ParseCall(const Token& name) {
  const FunctionInfo& f = *FindFunction(name, dialect_.param_language);
  const std::string fname = ToUpper(name.text);
  tokens_.Expect("(", "after " + fname);
  std::vector<double> args;
  {
    DepthGuard guard(depth_, tokens_);
    args.push_back(ParseTernary());
    while (static_cast<int>(args.size()) < f.arity) {
      tokens_.Expect(",", "between the arguments of " + fname);
      args.push_back(ParseTernary());
    }
  }
  tokens_.Expect(")", "to close the arguments of " + fname);
  const double x = args[0];
  const bool finite = std::isfinite(x) && (f.arity < 2 || std::isfinite(args[1]));
  const auto domain = [&](const char* what) {
    tokens_.Fail(name, fname + " of " + std::to_string(x) + ": " + what);
  };
  double r = 0.0;
  if (fname == "SIN") r = std::sin(x);
  if (fname == "COS") r = std::cos(x);
  if (fname == "TAN") r = std::tan(x);
  if (fname == "COT") {
    const double t = std::tan(x);
    if (t == 0.0) domain("division by zero");
    r = 1.0 / t;
  }
  if (fname == "ASIN" || fname == "ACOS") {
    if (!(x >= -1.0 && x <= 1.0)) domain("argument outside [-1, 1]");
    r = fname == "ASIN" ? std::asin(x) : std::acos(x);
  }
  if (fname == "ATAN") r = std::atan(x);
  if (fname == "ATAN2") r = std::atan2(x, args[1]);
  if (fname == "EXP") r = std::exp(x);
  if (fname == "SQRT") {
    if (x < 0.0) domain("negative argument");
    r = std::sqrt(x);
  }
  if (fname == "ABS") r = std::fabs(x);
  if (fname == "PWP") r = x < 0.0 ? x * x : 0.0;
  if (fname == "LOG") {
    if (!(x > 0.0)) domain("argument not positive");
    r = std::log(x);
  }
  return Checked(name, r, finite);
}

}  // namespace cuik
