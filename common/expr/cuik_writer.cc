#include "expr/cuik_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "expr/cuik_keywords.h"
#include "expr/lexer.h"

namespace cuik {

namespace {

std::string Number(double v) {
  if (std::isnan(v)) throw std::invalid_argument("cannot write NaN into a .cuik file");
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

bool IsIdentifier(const std::string& s) {
  if (s.empty() || s.size() > kMaxIdentifierLength) return false;
  if (!std::isalpha(static_cast<unsigned char>(s[0])) && s[0] != '_') return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return !IsCuikKeyword(s);
}

// Velocity variables are named "diff(x)"; everything else must be a plain identifier.
bool IsVelocityName(const std::string& s) {
  return s.size() > 6 && s.compare(0, 5, "diff(") == 0 && s.back() == ')' &&
         IsIdentifier(s.substr(5, s.size() - 6));
}

void CheckName(const Variable& v) {
  if (IsIdentifier(v.name)) return;
  if (v.kind == VariableKind::kVelocity && IsVelocityName(v.name)) return;
  throw std::invalid_argument("variable name '" + v.name + "' cannot be written to a .cuik file");
}

const char* BlockHeader(const Variable& v) {
  if (v.non_dynamic) return "[NON DYNAMIC VARS]";
  switch (v.kind) {
    case VariableKind::kSystem:
      return "[SYSTEM VARS]";
    case VariableKind::kSecondary:
      return "[SECONDARY VARS]";
    case VariableKind::kDummy:
      return "[DUMMY VARS]";
    case VariableKind::kCartesian:
      return "[CARTESIAN VARS]";
    case VariableKind::kVelocity:
      return "[VELOCITY VARS]";
  }
  return "";
}

void WriteVariable(const Variable& v, std::ostream& out) {
  CheckName(v);
  if (v.circular) {
    out << " " << v.name << " ~ [-pi, pi]\n";
    return;
  }
  if (v.range.IsEmpty()) throw std::invalid_argument("variable " + v.name + " has an empty range");
  out << " " << v.name << " : [" << Number(v.range.lo) << ", " << Number(v.range.hi) << "]\n";
}

void WriteVariables(const System& s, std::ostream& out) {
  const char* open = nullptr;
  for (bool non_dynamic : {false, true}) {
    for (const Variable& v : s.variables) {
      if (v.non_dynamic != non_dynamic) continue;
      const char* header = BlockHeader(v);
      if (open == nullptr || std::string(open) != header) out << header << "\n";
      open = header;
      WriteVariable(v, out);
    }
  }
}

const char* FunctionName(FactorKind kind) {
  switch (kind) {
    case FactorKind::kPower:
      return "";
    case FactorKind::kSin:
      return "sin";
    case FactorKind::kCos:
      return "cos";
    case FactorKind::kTan:
      return "tan";
    case FactorKind::kExp:
      return "exp";
    case FactorKind::kPwp:
      return "pwp";
  }
  return "";
}

const std::string& VariableName(const System& s, int index) {
  if (index < 0 || index >= static_cast<int>(s.variables.size()))
    throw std::invalid_argument("variable index " + std::to_string(index) + " out of range");
  return s.variables[index].name;
}

void WriteTerms(const System& s, const std::vector<Monomial>& terms, std::ostream& out) {
  bool first = true;
  for (const Monomial& m : terms) {
    const bool negative = std::signbit(m.coefficient);
    out << (first ? (negative ? "-" : "") : (negative ? " - " : " + "));
    first = false;
    const double magnitude = std::fabs(m.coefficient);
    bool need_star = false;
    if (magnitude != 1.0 || m.factors.empty()) {
      out << Number(magnitude);
      need_star = true;
    }
    for (const Factor& f : m.factors) {
      const std::string& name = VariableName(s, f.var);
      if (f.kind != FactorKind::kPower && !IsIdentifier(name))
        throw std::invalid_argument(std::string(FunctionName(f.kind)) + " of " + name +
                                    " cannot be written to a .cuik file");
      out << (need_star ? "*" : "");
      need_star = true;
      if (f.kind == FactorKind::kPower) {
        out << name;
      } else {
        out << FunctionName(f.kind) << "(" << name << ")";
      }
      if (f.exponent != 1) out << "^" << f.exponent;
    }
  }
  if (first) out << "0";
}

void WriteEquation(const System& s, const Equation& eq, std::ostream& out) {
  out << " ";
  WriteTerms(s, eq.terms, out);
  out << " " << ToString(eq.cmp) << " " << Number(eq.rhs) << ";\n";
}

void WriteMatrixFactor(const System& s, const MatrixFactor& f, std::ostream& out) {
  const std::string_view spelling = MatrixFunctionSpelling(f.function);
  if (spelling.empty()) throw std::invalid_argument("unknown matrix transform " + f.function);
  out << spelling << "(";
  const auto constants = [&](size_t from, size_t n, const char* sep) {
    for (size_t i = 0; i < n; ++i) {
      if (from + i >= f.constants.size())
        throw std::invalid_argument("too few constants in " + f.function);
      out << (i > 0 ? sep : "") << Number(f.constants[from + i]);
    }
  };
  const auto var = [&](size_t i) -> const std::string& {
    if (i >= f.vars.size()) throw std::invalid_argument("too few variables in " + f.function);
    return VariableName(s, f.vars[i]);
  };
  if (f.function == "tr") {
    for (size_t row = 0; row < 3; ++row) {
      out << (row > 0 ? "; " : "");
      constants(4 * row, 4, ", ");
    }
  } else if (f.function == "tv") {
    constants(0, 3, ", ");
    out << ", " << var(0);
  } else if (f.function.find("pa") != std::string::npos) {
    for (size_t row = 0; row < 4; ++row) {
      constants(3 * row, 3, ", ");
      out << "; ";
    }
    out << var(0) << ", " << var(1);
  } else if (!f.vars.empty() && f.vars[0] >= 0) {
    out << var(0);
  } else {
    constants(0, 1, "");
  }
  out << ")" << (f.inverse ? "^-1" : "");
}

void WriteMatrixEquation(const System& s, const MatrixEquation& eq, std::ostream& out) {
  out << " ";
  for (size_t p = 0; p < eq.products.size(); ++p) {
    double scale = 1.0;
    int scale_var = -1;
    for (const MatrixFactor& f : eq.products[p]) {
      scale *= f.scale;
      if (f.scale_var >= 0 && scale_var >= 0)
        throw std::invalid_argument("a matrix product scaled by two velocity variables");
      if (f.scale_var >= 0) scale_var = f.scale_var;
    }
    const bool negative = std::signbit(scale);
    out << (p == 0 ? (negative ? "-" : "") : (negative ? " - " : " + "));
    if (std::fabs(scale) != 1.0) out << Number(std::fabs(scale)) << "*";
    if (scale_var >= 0) {
      const std::string& name = VariableName(s, scale_var);
      if (!IsVelocityName(name))
        throw std::invalid_argument("matrix products can only be scaled by diff() variables");
      out << name << "*";
    }
    for (size_t i = 0; i < eq.products[p].size(); ++i) {
      out << (i > 0 ? "*" : "");
      WriteMatrixFactor(s, eq.products[p][i], out);
    }
  }
  out << " = " << (eq.equals_zero ? "ZE" : "Id") << ";\n";
}

void WriteEquations(const System& s, std::ostream& out) {
  static const std::pair<EquationRole, const char*> kSections[] = {
      {EquationRole::kSystem, "[SYSTEM EQS]"},
      {EquationRole::kCoord, "[COORD EQS]"},
      {EquationRole::kDummy, "[DUMMY EQS]"},
      {EquationRole::kNonDynamic, "[NON DYNAMIC EQS]"},
      {EquationRole::kVelocity, "[VELOCITY EQS]"}};
  for (const auto& section : kSections) {
    // Not a structured binding: clang before 16 cannot capture those in a lambda.
    const EquationRole role = section.first;
    const auto& header = section.second;
    bool opened = false;
    const auto open = [&] {
      if (!opened) out << "\n" << header << "\n";
      opened = true;
    };
    for (const Equation& eq : s.equations) {
      if (eq.role != role) continue;
      open();
      WriteEquation(s, eq, out);
    }
    for (const MatrixEquation& eq : s.matrix_equations) {
      if (eq.role != role) continue;
      if (role == EquationRole::kCoord || role == EquationRole::kDummy)
        throw std::invalid_argument("matrix equations cannot have the COORD or DUMMY role");
      open();
      WriteMatrixEquation(s, eq, out);
    }
  }
}

void WriteSearch(const System& s, std::ostream& out) {
  out << "\n[SEARCH]\n ";
  switch (s.search) {
    case SearchOrder::kDepthFirst:
      out << "DEPTH FIRST\n";
      return;
    case SearchOrder::kBreadthFirst:
      out << "BREADTH FIRST\n";
      return;
    case SearchOrder::kMinimize:
      break;
  }
  std::vector<Monomial> criterion = s.objective;
  if (s.objective_constant != 0.0) criterion.push_back(Monomial{s.objective_constant, {}});
  out << "MIN ";
  WriteTerms(s, criterion, out);
  out << "\n";
}

}  // namespace

void WriteCuik(const System& system, std::ostream& out) {
  WriteVariables(system, out);
  WriteEquations(system, out);
  WriteSearch(system, out);
}

}  // namespace cuik
