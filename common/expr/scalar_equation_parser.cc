// Scalar equations and monomial sums of the `.cuik` language (FORMATS.md §1.4).
#include <cmath>
#include <string>

#include "expr/cuik_keywords.h"
#include "expr/cuik_parse_context.h"

namespace cuik {

namespace {

// Functions that become a Factor when applied to a single variable.
bool FactorFunction(const Token& t, FactorKind* kind) {
  static const std::pair<const char*, FactorKind> kTable[] = {{"SIN", FactorKind::kSin},
                                                              {"COS", FactorKind::kCos},
                                                              {"TAN", FactorKind::kTan},
                                                              {"EXP", FactorKind::kExp},
                                                              {"PWP", FactorKind::kPwp}};
  for (const auto& [name, k] : kTable) {
    if (t.IsWord(name)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

// Reads `^n` after a variable factor: a non-negative integer not above kMaxExponent.
int ParseVariableExponent(CuikParseContext& ctx) {
  TokenStream& ts = ctx.tokens;
  if (ts.Peek().Is("^-1")) ts.Fail(ts.Peek(), "negative powers of variables are not allowed");
  if (!ts.Accept("^")) return 1;
  const Token n = ts.Next();
  if (n.Is("-")) ts.Fail(n, "negative powers of variables are not allowed");
  if (n.kind != TokenKind::kNumber)
    ts.Fail(n, "the power of a variable must be an integer number, found " + Describe(n));
  if (n.number != std::floor(n.number))
    ts.Fail(n, "non-integer power " + std::string(n.text) + " of a variable");
  if (n.number > kMaxExponent)
    ts.Fail(n, "exponent " + std::string(n.text) + " too large (at most " +
                   std::to_string(kMaxExponent) + ")");
  return static_cast<int>(n.number);
}

// Reads an optional `^e` after a constant item and applies it.
double ApplyConstantExponent(CuikParseContext& ctx, double value) {
  TokenStream& ts = ctx.tokens;
  if (ts.Peek().Is("^-1")) {
    const Token op = ts.Next();
    if (value == 0.0) ts.Fail(op, "division by zero");
    return 1.0 / value;
  }
  if (!ts.Peek().Is("^")) return value;
  const Token op = ts.Next();
  const bool negative = ts.Accept("-");
  const Token n = ts.Next();
  if (n.kind != TokenKind::kNumber) ts.Fail(n, "expected a number after '^', found " + Describe(n));
  const double e = negative ? -n.number : n.number;
  if (value == 0.0 && e < 0.0) ts.Fail(op, "division by zero");
  const double r = std::pow(value, e);
  if (!std::isfinite(r) && std::isfinite(value)) ts.Fail(op, "undefined or out-of-range power");
  return r;
}

void AddFactor(CuikParseContext& ctx, Monomial* m, int var, FactorKind kind) {
  const int exponent = ParseVariableExponent(ctx);
  if (exponent > 0) m->factors.push_back(Factor{var, kind, exponent});
}

// One `*`-separated item of a monomial.
void ParseItem(CuikParseContext& ctx, Monomial* m) {
  TokenStream& ts = ctx.tokens;
  const Token t = ts.Peek();
  if (t.Is("("))
    ts.Fail(t, "parentheses are not allowed in equations (only inside function arguments)");
  if (t.kind == TokenKind::kIdentifier) {
    FactorKind kind = FactorKind::kPower;
    if (t.IsWord("DIFF")) {
      ts.Next();
      ts.Expect("(", "after DIFF");
      const Token name = ts.Next();
      if (name.kind != TokenKind::kIdentifier)
        ts.Fail(name, "expected a variable name inside diff(), found " + Describe(name));
      ts.Expect(")", "after the variable name");
      const std::string full = "diff(" + std::string(name.text) + ")";
      const int var = ctx.VariableIndex(full);
      if (var < 0) ts.Fail(name, "velocity variable " + full + " is not declared");
      AddFactor(ctx, m, var, FactorKind::kPower);
      return;
    }
    if (FactorFunction(t, &kind) && ts.Peek(1).Is("(") &&
        ts.Peek(2).kind == TokenKind::kIdentifier && ts.Peek(3).Is(")") &&
        ctx.VariableIndex(ts.Peek(2).text) >= 0) {
      ts.Next();
      ts.Next();
      const int var = ctx.VariableIndex(ts.Next().text);
      ts.Next();
      AddFactor(ctx, m, var, kind);
      return;
    }
    const int var = ctx.VariableIndex(t.text);
    if (var >= 0) {
      ts.Next();
      AddFactor(ctx, m, var, FactorKind::kPower);
      return;
    }
    if (IsMatrixFunction(t) || t.IsWord("ID") || t.IsWord("ZE"))
      ts.Fail(t, "matrix transforms cannot appear in a scalar equation");
  }
  m->coefficient *= ApplyConstantExponent(ctx, ctx.ParseConstantPrimary());
}

Monomial ParseMonomial(CuikParseContext& ctx, double sign) {
  Monomial m;
  m.coefficient = sign;
  ParseItem(ctx, &m);
  while (ctx.tokens.Accept("*")) ParseItem(ctx, &m);
  if (ctx.tokens.Peek().Is("/"))
    ctx.tokens.Fail(ctx.tokens.Peek(), "division is not allowed in equations");
  return m;
}

}  // namespace

void ParseMonomialSum(CuikParseContext& ctx, std::vector<Monomial>* terms, size_t* term_budget) {
  TokenStream& ts = ctx.tokens;
  double sign = 1.0;
  if (ts.Accept("-")) {
    sign = -1.0;
  } else {
    ts.Accept("+");
  }
  while (true) {
    if (*term_budget == 0)
      ts.Fail(ts.Peek(), "too many terms in one equation (at most " +
                             std::to_string(kMaxTermsPerEquation) + ")");
    --*term_budget;
    terms->push_back(ParseMonomial(ctx, sign));
    if (ts.Accept("+")) {
      sign = 1.0;
    } else if (ts.Accept("-")) {
      sign = -1.0;
    } else {
      return;
    }
  }
}

void CheckExponents(CuikParseContext& ctx, const std::vector<Monomial>& terms, const Token& at) {
  for (const Monomial& m : terms)
    for (const Factor& f : m.factors)
      if (f.exponent > kMaxExponent)
        ctx.tokens.Fail(at, "a variable is raised to " + std::to_string(f.exponent) + " (at most " +
                                std::to_string(kMaxExponent) + ")");
}

Equation ParseScalarEquation(CuikParseContext& ctx, EquationRole role) {
  TokenStream& ts = ctx.tokens;
  const Token first = ts.Peek();
  Equation eq;
  eq.role = role;
  eq.where = ts.Where(first);
  size_t budget = kMaxTermsPerEquation;
  ParseMonomialSum(ctx, &eq.terms, &budget);
  const Token cmp = ts.Next();
  if (cmp.Is("=")) {
    eq.cmp = Comparison::kEqual;
  } else if (cmp.Is("<=")) {
    eq.cmp = Comparison::kLessEqual;
  } else if (cmp.Is(">=")) {
    eq.cmp = Comparison::kGreaterEqual;
  } else if (cmp.Is("<") || cmp.Is(">") || cmp.Is("==") || cmp.Is("!=")) {
    ts.Fail(cmp,
            "only '=', '<=' and '>=' can relate the sides of an equation, found " + Describe(cmp));
  } else {
    ts.Fail(cmp, "expected '*', '+', '-', '=', '<=' or '>=', found " + Describe(cmp));
  }
  std::vector<Monomial> right;
  ParseMonomialSum(ctx, &right, &budget);
  for (Monomial& m : right) {
    m.coefficient = -m.coefficient;
    eq.terms.push_back(std::move(m));
  }
  const Token end = ts.Next();
  if (!end.Is(";"))
    ts.Fail(end, "expected '*', '+', '-' or ';' to end the equation, found " + Describe(end));
  eq.Normalize();
  CheckExponents(ctx, eq.terms, first);
  return eq;
}

}  // namespace cuik
