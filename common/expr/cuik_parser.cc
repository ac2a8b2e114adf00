#include "expr/cuik_parser.h"

#include <charconv>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <numbers>

#include "expr/cuik_keywords.h"
#include "expr/cuik_parse_context.h"
#include "param/param_reader.h"

namespace cuik {

CuikParseContext::CuikParseContext(std::string_view text, const std::string& file_name,
                                   const Params& params)
    : tokens(text, file_name), params_(params) {
  dialect_.param_language = false;
  dialect_.resolve = [this](TokenStream& ts, const Token& name) { return Resolve(ts, name); };
}

double CuikParseContext::Resolve(TokenStream& ts, const Token& name) {
  if (name.IsWord("PARAMETER")) {
    ts.Expect("(", "after PARAMETER");
    const Token key = ts.Next();
    if (key.kind != TokenKind::kIdentifier)
      ts.Fail(key, "expected a parameter name, found " + Describe(key));
    double value = 0.0;
    if (!LookupParameter(params_, ToUpper(key.text), &value))
      ts.Fail(key, "unknown parameter '" + std::string(key.text) + "'");
    ts.Expect(")", "after the parameter name");
    return value;
  }
  if (IsConstant(name.text)) return ConstantValue(name.text);
  if (VariableIndex(name.text) >= 0 || name.IsWord("DIFF"))
    ts.Fail(name, "No operation is allowed with variables ('" + std::string(name.text) +
                      "' in a constant expression)");
  RejectOldTransform(name);
  if (IsCuikKeyword(name.text))
    ts.Fail(name,
            "keyword '" + std::string(name.text) + "' cannot appear in a constant expression");
  ts.Fail(name, "unknown constant '" + std::string(name.text) + "'");
}

double CuikParseContext::ParseConstant() {
  return ConstantExpressionParser(tokens, dialect_).Parse();
}

double CuikParseContext::ParseConstantPrimary() {
  return ConstantExpressionParser(tokens, dialect_).ParsePrimary();
}

int CuikParseContext::VariableIndex(std::string_view name) const {
  auto it = variables_.find(std::string(name));
  return it == variables_.end() ? -1 : it->second;
}

bool CuikParseContext::IsConstant(std::string_view name) const {
  return constants_.count(std::string(name)) > 0;
}

double CuikParseContext::ConstantValue(std::string_view name) const {
  return constants_.at(std::string(name));
}

void CuikParseContext::CheckNewName(const Token& token, std::string_view full_name) const {
  if (IsCuikKeyword(token.text))
    tokens.Fail(token, "'" + std::string(token.text) +
                           "' is a reserved keyword and cannot be used as a name");
  if (IsConstant(full_name))
    tokens.Fail(token, "'" + std::string(full_name) + "' is already defined as a constant");
  if (VariableIndex(full_name) >= 0)
    tokens.Fail(token, "'" + std::string(full_name) + "' is already declared as a variable");
}

void CuikParseContext::AddVariable(Variable v, const Token& at) {
  if (system.variables.size() >= kMaxVariables)
    tokens.Fail(at, "too many variables (at most " + std::to_string(kMaxVariables) + ")");
  variables_.emplace(v.name, static_cast<int>(system.variables.size()));
  system.variables.push_back(std::move(v));
}

void CuikParseContext::AddConstant(const Token& name, double value) {
  constants_.emplace(std::string(name.text), value);
}

void CuikParseContext::Seed(const System& base,
                            const std::vector<std::pair<std::string, double>>& constants) {
  system = base;
  for (size_t i = 0; i < system.variables.size(); ++i)
    variables_.emplace(system.variables[i].name, static_cast<int>(i));
  for (const auto& [name, value] : constants) constants_.emplace(name, value);
}

void CuikParseContext::RejectOldTransform(const Token& token) {
  if (token.kind == TokenKind::kIdentifier && (token.text == "T" || token.text == "t") &&
      tokens.Peek().Is("("))
    tokens.Fail(token,
                "'T(' transforms are no longer accepted: use 'Tr(' for a constant 3x4 "
                "homogeneous transform");
}

namespace {

enum class Section {
  kNone,
  kConstants,
  kVariables,
  kNonDynamicVars,
  kSystemEqs,
  kCoordEqs,
  kDummyEqs,
  kNonDynamicEqs,
  kVelocityEqs,
  kSearch,
};

struct SectionHeader {
  Section section = Section::kNone;
  VariableKind kind = VariableKind::kSystem;  // for variable blocks
};

SectionHeader ParseSectionHeader(CuikParseContext& ctx) {
  const Token open = ctx.tokens.Next();
  std::string name;
  while (ctx.tokens.Peek().kind == TokenKind::kIdentifier) {
    if (!name.empty()) name += ' ';
    name += ToUpper(ctx.tokens.Next().text);
  }
  ctx.tokens.Expect("]", "to close the section header");
  static const std::pair<const char*, SectionHeader> kHeaders[] = {
      {"CONSTANTS", {Section::kConstants, VariableKind::kSystem}},
      {"SYSTEM VARS", {Section::kVariables, VariableKind::kSystem}},
      {"SECONDARY VARS", {Section::kVariables, VariableKind::kSecondary}},
      {"DUMMY VARS", {Section::kVariables, VariableKind::kDummy}},
      {"CARTESIAN VARS", {Section::kVariables, VariableKind::kCartesian}},
      {"VELOCITY VARS", {Section::kVariables, VariableKind::kVelocity}},
      {"NON DYNAMIC VARS", {Section::kNonDynamicVars, VariableKind::kSystem}},
      {"SYSTEM EQS", {Section::kSystemEqs, VariableKind::kSystem}},
      {"COORD EQS", {Section::kCoordEqs, VariableKind::kSystem}},
      {"DUMMY EQS", {Section::kDummyEqs, VariableKind::kSystem}},
      {"NON DYNAMIC EQS", {Section::kNonDynamicEqs, VariableKind::kSystem}},
      {"VELOCITY EQS", {Section::kVelocityEqs, VariableKind::kSystem}},
      {"SEARCH", {Section::kSearch, VariableKind::kSystem}},
  };
  for (const auto& [text, header] : kHeaders)
    if (name == text) return header;
  ctx.tokens.Fail(open, "unknown section [" + name + "]");
}

std::string Shortest(double v) {
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

void ParseConstantEntry(CuikParseContext& ctx) {
  const Token name = ctx.tokens.Next();
  if (name.IsWord("PRINT")) {
    const Token what = ctx.tokens.Next();
    if (what.kind != TokenKind::kIdentifier || !ctx.IsConstant(what.text))
      ctx.tokens.Fail(what, "PRINT expects the name of a constant, found " + Describe(what));
    std::cerr << what.text << " = " << Shortest(ctx.ConstantValue(what.text)) << "\n";
    return;
  }
  if (name.kind != TokenKind::kIdentifier)
    ctx.tokens.Fail(name,
                    "expected a constant definition 'name := value', found " + Describe(name));
  ctx.CheckNewName(name, name.text);
  ctx.tokens.Expect(":=", "after the constant name");
  ctx.AddConstant(name, ctx.ParseConstant());
}

constexpr double kSpeedOfLight = 299792458.0;

void ParseVariableEntry(CuikParseContext& ctx, VariableKind kind, bool non_dynamic) {
  const Token first = ctx.tokens.Next();
  if (first.kind != TokenKind::kIdentifier)
    ctx.tokens.Fail(first,
                    "expected a variable declaration 'name : [lo, hi]', found " + Describe(first));
  Variable v;
  v.kind = kind;
  v.non_dynamic = non_dynamic;
  v.where = ctx.tokens.Where(first);
  Token name = first;
  bool velocity_form = false;
  if (first.IsWord("DIFF") && kind == VariableKind::kVelocity) {
    ctx.tokens.Expect("(", "after DIFF");
    name = ctx.tokens.Next();
    if (name.kind != TokenKind::kIdentifier)
      ctx.tokens.Fail(name, "expected a variable name inside diff(), found " + Describe(name));
    ctx.tokens.Expect(")", "after the variable name");
    v.name = "diff(" + std::string(name.text) + ")";
    velocity_form = true;
  } else {
    v.name = std::string(first.text);
  }
  ctx.CheckNewName(name, v.name);
  const Token sep = ctx.tokens.Next();
  if (!sep.Is(":") && !sep.Is("~"))
    ctx.tokens.Fail(sep, "expected ':' or '~' after the variable name, found " + Describe(sep));
  const Token open = ctx.tokens.Expect("[", "to open the variable range");
  const double lo = ctx.ParseConstant();
  ctx.tokens.Expect(",", "between the bounds of the range");
  const double hi = ctx.ParseConstant();
  ctx.tokens.Expect("]", "to close the variable range");
  if (sep.Is("~")) {
    if (lo != -std::numbers::pi || hi != std::numbers::pi)
      ctx.tokens.Fail(open, "a circular variable ('~') must have the range [-pi, pi]");
    v.circular = true;
    v.range = Interval(RoundDown(-std::numbers::pi), RoundUp(std::numbers::pi));
  } else {
    if (!(lo <= hi))
      ctx.tokens.Fail(open, "empty range [" + Shortest(lo) + ", " + Shortest(hi) + "]");
    v.range = Interval(lo, hi);
  }
  if (kind == VariableKind::kVelocity) {
    v.range = Interval(std::max(v.range.lo, -kSpeedOfLight), std::min(v.range.hi, kSpeedOfLight));
    if (v.range.IsEmpty()) ctx.tokens.Fail(open, "velocity range outside +-speed of light");
    if (velocity_form)
      std::cerr << ToString(v.where) << ": warning: velocity variable " << v.name
                << " declared by hand (these are normally generated automatically)\n";
  }
  ctx.AddVariable(std::move(v), first);
}

void ParseSearch(CuikParseContext& ctx) {
  const Token t = ctx.tokens.Next();
  if (t.IsWord("DEPTH") || t.IsWord("BREADTH")) {
    const Token second = ctx.tokens.Next();
    if (!second.IsWord("FIRST")) ctx.tokens.Fail(second, "expected FIRST after " + ToUpper(t.text));
    ctx.system.search = t.IsWord("DEPTH") ? SearchOrder::kDepthFirst : SearchOrder::kBreadthFirst;
  } else if (t.IsWord("MIN")) {
    Equation criterion;
    size_t budget = kMaxTermsPerEquation;
    ParseMonomialSum(ctx, &criterion.terms, &budget);
    criterion.Normalize();
    CheckExponents(ctx, criterion.terms, t);
    ctx.system.search = SearchOrder::kMinimize;
    ctx.system.objective = std::move(criterion.terms);
    ctx.system.objective_constant = -criterion.rhs;
    ctx.tokens.Accept(";");
  } else {
    ctx.tokens.Fail(
        t, "expected DEPTH FIRST, BREADTH FIRST or MIN <polynomial>, found " + Describe(t));
  }
  if (ctx.tokens.Peek().kind != TokenKind::kEnd)
    ctx.tokens.Fail(ctx.tokens.Peek(),
                    "unexpected " + Describe(ctx.tokens.Peek()) + " after the [SEARCH] criterion");
}

EquationRole RoleOf(Section s) {
  switch (s) {
    case Section::kCoordEqs:
      return EquationRole::kCoord;
    case Section::kDummyEqs:
      return EquationRole::kDummy;
    case Section::kNonDynamicEqs:
      return EquationRole::kNonDynamic;
    case Section::kVelocityEqs:
      return EquationRole::kVelocity;
    default:
      return EquationRole::kSystem;
  }
}

void ParseEquationStatement(CuikParseContext& ctx, Section section, bool* matrix_seen) {
  const Token first = ctx.tokens.Peek();
  const bool matrix_allowed = section == Section::kSystemEqs ||
                              section == Section::kNonDynamicEqs ||
                              section == Section::kVelocityEqs;
  if (StartsMatrixEquation(ctx)) {
    if (!matrix_allowed)
      ctx.tokens.Fail(first,
                      "matrix equations are only allowed in [SYSTEM EQS], "
                      "[NON DYNAMIC EQS] and [VELOCITY EQS]");
    *matrix_seen = true;
    ctx.system.matrix_equations.push_back(ParseMatrixEquation(ctx, RoleOf(section)));
    return;
  }
  if (*matrix_seen)
    ctx.tokens.Fail(first, "scalar equations must come before the matrix equations of a section");
  if (ctx.system.equations.size() >= kMaxEquations)
    ctx.tokens.Fail(first, "too many equations (at most " + std::to_string(kMaxEquations) + ")");
  ctx.system.equations.push_back(ParseScalarEquation(ctx, RoleOf(section)));
}

void ParseSections(CuikParseContext& ctx) {
  Section current = Section::kNone;
  SectionHeader header;
  bool matrix_seen = false;
  while (ctx.tokens.Peek().kind != TokenKind::kEnd) {
    if (ctx.tokens.Peek().Is("[")) {
      const Token open = ctx.tokens.Peek();
      const SectionHeader next = ParseSectionHeader(ctx);
      const bool repeatable = next.section == Section::kVariables;
      if (next.section < current || (next.section == current && !repeatable))
        ctx.tokens.Fail(open,
                        "section out of order or repeated (the order is [CONSTANTS], "
                        "variable blocks, [NON DYNAMIC VARS], [SYSTEM EQS], [COORD EQS], "
                        "[DUMMY EQS], [NON DYNAMIC EQS], [VELOCITY EQS], [SEARCH])");
      header = next;
      current = next.section;
      matrix_seen = false;
      continue;
    }
    switch (current) {
      case Section::kNone:
        ctx.tokens.Fail(ctx.tokens.Peek(),
                        "expected a section header such as [SYSTEM VARS], "
                        "found " +
                            Describe(ctx.tokens.Peek()));
      case Section::kConstants:
        ParseConstantEntry(ctx);
        break;
      case Section::kVariables:
        ParseVariableEntry(ctx, header.kind, false);
        break;
      case Section::kNonDynamicVars:
        ParseVariableEntry(ctx, VariableKind::kSystem, true);
        break;
      case Section::kSearch:
        ParseSearch(ctx);
        break;
      default:
        ParseEquationStatement(ctx, current, &matrix_seen);
        break;
    }
  }
}

}  // namespace

System ParseCuik(std::string_view text, const std::string& file_name, const Params& params) {
  if (text.size() > kMaxCuikFileBytes)
    throw InputError({file_name, 0, 0}, "input larger than 64 MiB");
  CuikParseContext ctx(text, file_name, params);
  ParseSections(ctx);
  ctx.system.source_file = file_name;
  ctx.system.source_text = std::string(text);
  return std::move(ctx.system);
}

System ParseCuikExtension(std::string_view text, const std::string& file_name,
                          const Params& params, const System& base,
                          const std::vector<std::pair<std::string, double>>& constants) {
  if (text.size() > kMaxCuikFileBytes)
    throw InputError({file_name, 0, 0}, "input larger than 64 MiB");
  CuikParseContext ctx(text, file_name, params);
  ctx.Seed(base, constants);
  ParseSections(ctx);
  return std::move(ctx.system);
}

System ReadCuikFile(const std::string& path, const Params& params) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError({path, 0, 0}, "cannot read the file");
  if (static_cast<size_t>(size) > kMaxCuikFileBytes)
    throw InputError({path, 0, 0}, "file larger than 64 MiB");
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<size_t>(size), '\0');
  if (!in.read(text.data(), size)) throw InputError({path, 0, 0}, "cannot read the file");
  return ParseCuik(text, path, params);
}

}  // namespace cuik
