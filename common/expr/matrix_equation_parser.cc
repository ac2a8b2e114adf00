// Matrix (loop) equations of the `.cuik` language (FORMATS.md §1.5).
#include <cctype>
#include <string>

#include "expr/cuik_keywords.h"
#include "expr/cuik_parse_context.h"

namespace cuik {

namespace {

// Look-ahead cap when deciding whether a statement is a matrix equation: beyond it the statement
// is parsed as scalar, where the term limit stops it.
constexpr size_t kMaxScan = 200000;

int ExpectVariable(CuikParseContext& ctx, const std::string& what) {
  const Token t = ctx.tokens.Next();
  const int var = t.kind == TokenKind::kIdentifier ? ctx.VariableIndex(t.text) : -1;
  if (var < 0) ctx.tokens.Fail(t, "expected a variable as " + what + ", found " + Describe(t));
  return var;
}

// `n` constant expressions separated by `,`, appended to out.
void ParseConstantList(CuikParseContext& ctx, int n, const std::string& fname,
                       std::vector<double>* out) {
  for (int i = 0; i < n; ++i) {
    if (i > 0) ctx.tokens.Expect(",", "between the arguments of " + fname);
    out->push_back(ctx.ParseConstant());
  }
}

// Rows of three numbers separated by `;` (the corner points of a patch), then `; u, v`.
void ParsePatchArguments(CuikParseContext& ctx, const std::string& fname, MatrixFactor* f) {
  for (int row = 0; row < 4; ++row) {
    ParseConstantList(ctx, 3, fname, &f->constants);
    ctx.tokens.Expect(";", "after each point of " + fname);
  }
  f->vars.push_back(ExpectVariable(ctx, "the first parameter of " + fname));
  ctx.tokens.Expect(",", "between the parameters of " + fname);
  f->vars.push_back(ExpectVariable(ctx, "the second parameter of " + fname));
}

MatrixFactor ParseMatrixFactor(CuikParseContext& ctx) {
  TokenStream& ts = ctx.tokens;
  const Token name = ts.Next();
  MatrixFactor f;
  f.function = ToUpper(name.text);
  for (char& c : f.function) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string fname(MatrixFunctionSpelling(f.function));
  ts.Expect("(", "after " + fname);
  const std::string& fn = f.function;
  if (fn == "tr") {
    for (int row = 0; row < 3; ++row) {
      if (row > 0) ts.Expect(";", "between the rows of Tr");
      ParseConstantList(ctx, 4, fname, &f.constants);
    }
  } else if (fn == "tv") {
    ParseConstantList(ctx, 3, fname, &f.constants);
    ts.Expect(",", "before the variable of Tv");
    f.vars.push_back(ExpectVariable(ctx, "the last argument of Tv"));
  } else if (fn.find("pa") != std::string::npos) {
    ParsePatchArguments(ctx, fname, &f);
  } else {
    const bool derivative = fn[0] == 'd';
    const Token arg = ts.Peek();
    const int var = arg.kind == TokenKind::kIdentifier ? ctx.VariableIndex(arg.text) : -1;
    if (var >= 0 && ts.Peek(1).Is(")")) {
      ts.Next();
      f.constants.push_back(0.0);
      f.vars.push_back(var);
    } else if (derivative) {
      ts.Fail(arg, "the argument of " + fname + " must be a variable");
    } else {
      f.constants.push_back(ctx.ParseConstant());
      f.vars.push_back(-1);
    }
  }
  ts.Expect(")", "to close the arguments of " + fname);
  f.inverse = ts.Accept("^-1");
  return f;
}

// One summand: transforms, and in velocity equations scale items (constants, diff(v)).
std::vector<MatrixFactor> ParseMatrixProduct(CuikParseContext& ctx, double sign) {
  TokenStream& ts = ctx.tokens;
  const Token start = ts.Peek();
  std::vector<MatrixFactor> factors;
  double scale = sign;
  int scale_var = -1;
  do {
    const Token t = ts.Peek();
    if (IsMatrixFunction(t)) {
      factors.push_back(ParseMatrixFactor(ctx));
    } else if (t.IsWord("DIFF")) {
      ts.Next();
      ts.Expect("(", "after DIFF");
      const Token name = ts.Next();
      ts.Expect(")", "after the variable name");
      const int var = ctx.VariableIndex("diff(" + std::string(name.text) + ")");
      if (var < 0)
        ts.Fail(name, "velocity variable diff(" + std::string(name.text) + ") is not declared");
      if (scale_var >= 0) ts.Fail(t, "a matrix product can be scaled by one diff() only");
      scale_var = var;
    } else if (t.kind == TokenKind::kIdentifier && ctx.VariableIndex(t.text) >= 0) {
      ts.Fail(t, "a variable cannot multiply a matrix (only diff(v) in velocity equations)");
    } else if (t.IsWord("ID") || t.IsWord("ZE")) {
      ts.Fail(t, "'" + std::string(t.text) + "' is only allowed on the right of '='");
    } else {
      scale *= ctx.ParseConstantPrimary();
    }
  } while (ts.Accept("*"));
  if (factors.empty()) ts.Fail(start, "a matrix product needs at least one transform");
  factors.front().scale = scale;
  factors.front().scale_var = scale_var;
  return factors;
}

}  // namespace

bool StartsMatrixEquation(CuikParseContext& ctx) {
  for (size_t i = 0; i < kMaxScan; ++i) {
    const Token& t = ctx.tokens.Peek(i);
    if (t.kind == TokenKind::kEnd || t.Is(";") || t.Is("[") || t.Is("=") || t.Is("<=") ||
        t.Is(">="))
      return false;
    if (IsMatrixFunction(t)) return true;
    if (t.kind == TokenKind::kIdentifier && (t.text == "T" || t.text == "t") &&
        ctx.tokens.Peek(i + 1).Is("(") && ctx.VariableIndex(t.text) < 0 && !ctx.IsConstant(t.text))
      ctx.tokens.Fail(t,
                      "'T(' transforms are no longer accepted: use 'Tr(' for a constant 3x4 "
                      "homogeneous transform");
  }
  return false;
}

MatrixEquation ParseMatrixEquation(CuikParseContext& ctx, EquationRole role) {
  TokenStream& ts = ctx.tokens;
  const Token first = ts.Peek();
  MatrixEquation eq;
  eq.role = role;
  eq.where = ts.Where(first);
  double sign = ts.Accept("-") ? -1.0 : 1.0;
  if (sign > 0) ts.Accept("+");
  while (true) {
    if (eq.products.size() >= kMaxTermsPerEquation)
      ts.Fail(ts.Peek(), "too many terms in one equation");
    eq.products.push_back(ParseMatrixProduct(ctx, sign));
    if (ts.Accept("+")) {
      sign = 1.0;
    } else if (ts.Accept("-")) {
      sign = -1.0;
    } else {
      break;
    }
  }
  ts.Expect("=", "after the matrix product");
  const Token rhs = ts.Next();
  if (rhs.IsWord("ZE")) {
    eq.equals_zero = true;
  } else if (!rhs.IsWord("ID")) {
    ts.Fail(rhs, "a matrix equation must equal Id (or ZE in velocity equations), found " +
                     Describe(rhs));
  }
  ts.Expect(";", "to end the matrix equation");
  const bool scaled =
      eq.products.size() > 1 || eq.products[0][0].scale != 1.0 || eq.products[0][0].scale_var >= 0;
  if (role != EquationRole::kVelocity && (scaled || eq.equals_zero))
    ts.Fail(first, "sums, scaled products and '= ZE' are only allowed in [VELOCITY EQS]");
  if (role == EquationRole::kVelocity && scaled && !eq.equals_zero)
    ts.Fail(rhs, "a sum or scaled product of matrices must equal ZE");
  return eq;
}

}  // namespace cuik
