#include "param/param_reader.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include "diag/diagnostic.h"
#include "expr/constant_expression.h"
#include "expr/lexer.h"

namespace cuik {

namespace {

enum class KeyType { kReal, kInt, kBool, kRepresentation, kEngine, kSampling, kDynamics, kGAxis };

// Numeric codes are the positions in these lists.
constexpr std::array<std::string_view, 4> kRepresentations = {"LINKS", "FLINKS", "QLINKS",
                                                              "JOINTS"};
constexpr std::array<std::string_view, 9> kEngines = {
    "SOLID", "VCOLLIDE", "PQP", "FCL", "C_FCL", "BULLET", "C_BULLET", "RIGIDCLL", "NONE"};
constexpr std::array<std::string_view, 3> kSamplings = {"AMBIENT_SAMPLING", "KDTREE_SAMPLING",
                                                        "TANGENT_SAMPLING"};
constexpr std::array<std::string_view, 6> kDynamics = {
    "NONE", "LOCAL_TRAPEZOID", "LOCAL_EULER", "LOCAL_RK4", "EULER", "RK4"};
constexpr std::array<std::string_view, 7> kAxes = {"0", "X", "Y", "Z", "-X", "-Y", "-Z"};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIntMax = std::numeric_limits<int>::max();

// One key: its type, the accepted range of values and where it lives in Params.
struct KeySpec {
  const char* name;
  KeyType type;
  double lo = -kInf, hi = kInf;  // accepted values
  bool lo_open = false, hi_open = false;
  double Params::*real = nullptr;
  int Params::*integer = nullptr;
  bool Params::*boolean = nullptr;
};

KeySpec Real(const char* n, double Params::*m, double lo = -kInf, double hi = kInf,
             bool lo_open = false, bool hi_open = false) {
  return {n, KeyType::kReal, lo, hi, lo_open, hi_open, m, nullptr, nullptr};
}
KeySpec Int(const char* n, int Params::*m, double lo, double hi) {
  return {n, KeyType::kInt, lo, hi, false, false, nullptr, m, nullptr};
}
KeySpec Bool(const char* n, bool Params::*m) {
  return {n, KeyType::kBool, 0, 1, false, false, nullptr, nullptr, m};
}
KeySpec Symbolic(const char* n, KeyType t, double hi) { return {n, t, 0, hi}; }

// The documented order (FORMATS.md §3), which FormatParams follows.
const std::vector<KeySpec>& Keys() {
  static const std::vector<KeySpec> keys = {
      Real("EPSILON", &Params::epsilon, 0),
      Symbolic("REPRESENTATION", KeyType::kRepresentation, 3),
      Real("RHO", &Params::rho, 0, 1, true, true),
      Real("SIGMA", &Params::sigma, 0),
      Real("SMALL_SIGMA", &Params::small_sigma, 0),
      Int("STATE_PERIOD", &Params::state_period, 0, kIntMax),
      Int("SPLIT_TYPE", &Params::split_type, 0, 2),
      Int("DUMMIFY", &Params::dummify, 0, 4),
      Int("SAFE_SIMPLEX", &Params::safe_simplex, 0, 7),
      Int("SIMPLIFICATION_LEVEL", &Params::simplification_level, 0, 3),
      Real("LR2TM_Q", &Params::lr2tm_q, 0),
      Real("LR2TM_S", &Params::lr2tm_s, 0),
      Int("N_SOLUTIONS", &Params::n_solutions, 0, kIntMax),
      Int("MAX_NEWTON_ITERATIONS", &Params::max_newton_iterations, 0, kIntMax),
      Real("R", &Params::r, 0, kInf, true),
      Real("E", &Params::e, 0, kInf, true),
      Real("CE", &Params::ce, 0),
      Real("SR", &Params::sr, 0),
      Real("DELTA", &Params::delta, 0, kInf, true),
      Real("BETA", &Params::beta, 1),
      Int("N_DOF", &Params::n_dof, 0, kIntMax),
      Real("GAMMA", &Params::gamma, 0),
      Int("DETECT_BIFURCATIONS", &Params::detect_bifurcations, 0, 2),
      Int("MAX_CHARTS", &Params::max_charts, 0, 1e6),
      Real("MAX_PLANNING_TIME", &Params::max_planning_time, 0),
      Int("MAX_PLANNING_ITERATIONS", &Params::max_planning_iterations, 0, kIntMax),
      Int("MAX_NODES_RRT", &Params::max_nodes_rrt, 0, 1e6),
      Bool("BI_RRT", &Params::bi_rrt),
      Bool("RRT_GRAPH", &Params::rrt_graph),
      Real("DYNAMIC_DOMAIN", &Params::dynamic_domain, 0),
      Symbolic("CD_ENGINE", KeyType::kEngine, 8),
      Symbolic("SAMPLING", KeyType::kSampling, 2),
      Real("COEF_TEMP", &Params::coef_temp, 0, kInf, true),
      Int("NFAIL_MAX", &Params::nfail_max, 0, kIntMax),
      Symbolic("DYNAMICS", KeyType::kDynamics, 5),
      Real("INTEGRATION_TIME", &Params::integration_time, 0),
      Real("DEFAULT_MAX_VELOCITY", &Params::default_max_velocity, 0),
      Int("N_DYNAMIC_ACTIONS", &Params::n_dynamic_actions, 0, kIntMax),
      Real("TAU", &Params::tau, 0),
      Real("LQR_PLANNING_TIME", &Params::lqr_planning_time, 0),
      Real("DYNAMIC_GOAL_ERROR", &Params::dynamic_goal_error, 0),
      Bool("G_COMPENSATION", &Params::g_compensation),
      Bool("NEG_LM", &Params::neg_lm),
      Symbolic("G_AXIS", KeyType::kGAxis, 6),
      Real("PRETENSION", &Params::pretension, 0),
      Real("VDW_RATIO", &Params::vdw_ratio, 0, kInf, true),
      Real("CUT_X", &Params::cut_x),
      Real("CUT_Y", &Params::cut_y),
      Real("CUT_Z", &Params::cut_z),
  };
  return keys;
}

// Index into Keys() of an upper-case key or alias, or -1.
int FindKey(std::string_view upper) {
  if (upper == "ERROR_SPLIT") upper = "SPLIT_TYPE";
  if (upper == "SAVE_SIMPLEX") upper = "SAFE_SIMPLEX";
  const auto& keys = Keys();
  for (size_t i = 0; i < keys.size(); ++i)
    if (upper == keys[i].name) return static_cast<int>(i);
  return -1;
}

int AxisCode(int g_axis) { return g_axis >= 0 ? g_axis : 3 - g_axis; }
int AxisFromCode(int code) { return code <= 3 ? code : 3 - code; }

double Get(const Params& p, const KeySpec& k) {
  switch (k.type) {
    case KeyType::kReal:
      return p.*k.real;
    case KeyType::kInt:
      return p.*k.integer;
    case KeyType::kBool:
      return p.*k.boolean ? 1.0 : 0.0;
    case KeyType::kRepresentation:
      return static_cast<double>(p.representation);
    case KeyType::kEngine:
      return static_cast<double>(p.cd_engine);
    case KeyType::kSampling:
      return static_cast<double>(p.sampling);
    case KeyType::kDynamics:
      return p.dynamics;
    case KeyType::kGAxis:
      return AxisCode(p.g_axis);
  }
  return 0.0;
}

void Set(Params& p, const KeySpec& k, double v) {
  const int code = static_cast<int>(v);
  switch (k.type) {
    case KeyType::kReal:
      p.*k.real = v;
      break;
    case KeyType::kInt:
      p.*k.integer = code;
      break;
    case KeyType::kBool:
      p.*k.boolean = v != 0.0;
      break;
    case KeyType::kRepresentation:
      p.representation = static_cast<Representation>(code);
      break;
    case KeyType::kEngine:
      p.cd_engine = static_cast<CollisionEngine>(code);
      break;
    case KeyType::kSampling:
      p.sampling = static_cast<Sampling>(code);
      break;
    case KeyType::kDynamics:
      p.dynamics = code;
      break;
    case KeyType::kGAxis:
      p.g_axis = AxisFromCode(code);
      break;
  }
}

// The symbol names of a symbolic key's codes, or an empty list for numeric keys.
std::vector<std::string_view> SymbolsOf(KeyType type) {
  switch (type) {
    case KeyType::kRepresentation:
      return {kRepresentations.begin(), kRepresentations.end()};
    case KeyType::kEngine:
      return {kEngines.begin(), kEngines.end()};
    case KeyType::kSampling:
      return {kSamplings.begin(), kSamplings.end()};
    case KeyType::kDynamics:
      return {kDynamics.begin(), kDynamics.end()};
    case KeyType::kGAxis:
      return {kAxes.begin(), kAxes.end()};
    default:
      return {};
  }
}

std::string Shortest(double v) {
  if (std::isinf(v)) return v > 0 ? "INF" : "-INF";
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

// Reads one file's assignments; `set` marks keys assigned in this file.
class ParamParser {
 public:
  ParamParser(std::string_view text, const std::string& file, Params* params)
      : tokens_(text, file), params_(*params), set_(Keys().size(), false) {
    dialect_.param_language = true;
    dialect_.resolve = [this](TokenStream& ts, const Token& name) { return Resolve(ts, name); };
  }

  void Run() {
    while (tokens_.Peek().kind != TokenKind::kEnd) ParseAssignment();
  }

 private:
  double Resolve(TokenStream& ts, const Token& name) {
    const int k = FindKey(ToUpper(name.text));
    if (k < 0) ts.Fail(name, "unknown name '" + std::string(name.text) + "' in an expression");
    if (!set_[k])
      ts.Fail(name, "parameter " + ToUpper(name.text) +
                        " has not been set earlier in this file (only those can be used)");
    return Get(params_, Keys()[k]);
  }

  // A symbolic value ([+-]X for G_AXIS), or false when the value is not a symbol.
  bool ParseSymbol(const KeySpec& spec, double* code) {
    const std::vector<std::string_view> names = SymbolsOf(spec.type);
    if (names.empty()) return false;
    size_t at = 0;
    std::string sign;
    if (spec.type == KeyType::kGAxis && (tokens_.Peek().Is("-") || tokens_.Peek().Is("+"))) {
      sign = tokens_.Peek().Is("-") ? "-" : "";
      at = 1;
    }
    const Token& word = tokens_.Peek(at);
    if (word.kind != TokenKind::kIdentifier) return false;
    const std::string upper = sign + ToUpper(word.text);
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] != upper) continue;
      for (size_t j = 0; j <= at; ++j) tokens_.Next();
      *code = static_cast<double>(i);
      return true;
    }
    if (spec.type == KeyType::kGAxis && at == 1)
      tokens_.Fail(word, "G_AXIS must be X, Y, Z, -X, -Y, -Z or a code 0..6");
    // A word that is neither a symbol nor usable in an expression: list the choices.
    if (FindKey(upper) < 0 && !IsExpressionFunction(upper, true) && upper != "PI" &&
        upper != "INF" && upper != "TRUE" && upper != "FALSE" && upper != "ON" && upper != "OFF" &&
        upper != "NOT") {
      std::string choices;
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] != "0") choices += (choices.empty() ? "" : "|") + std::string(names[i]);
      tokens_.Fail(word, std::string(spec.name) + " must be " + choices + " or a numeric code");
    }
    return false;
  }

  void Check(const KeySpec& spec, const Token& at, double v) {
    const std::string key = spec.name;
    if (spec.type != KeyType::kReal && v != std::floor(v))
      tokens_.Fail(at, key + " needs an integer value, got " + Shortest(v));
    if (spec.type == KeyType::kBool && v != 0.0 && v != 1.0)
      tokens_.Fail(at, key + " needs a boolean value (TRUE/FALSE, ON/OFF, 1/0)");
    const bool below = spec.lo_open ? !(v > spec.lo) : !(v >= spec.lo);
    const bool above = spec.hi_open ? !(v < spec.hi) : !(v <= spec.hi);
    if (below || above) {
      const std::string range = std::string(spec.lo_open ? "(" : "[") + Shortest(spec.lo) + ", " +
                                Shortest(spec.hi) + (spec.hi_open ? ")" : "]");
      tokens_.Fail(at, "value " + Shortest(v) + " of " + key + " outside " + range);
    }
  }

  void ParseAssignment() {
    const Token name = tokens_.Next();
    if (name.kind != TokenKind::kIdentifier)
      tokens_.Fail(name, "expected a parameter name, found " + Describe(name));
    const int k = FindKey(ToUpper(name.text));
    if (k < 0) tokens_.Fail(name, "unknown parameter '" + std::string(name.text) + "'");
    const KeySpec& spec = Keys()[k];
    tokens_.Expect("=", "after the parameter name");
    const Token value_start = tokens_.Peek();
    double v = 0.0;
    if (!ParseSymbol(spec, &v)) v = ConstantExpressionParser(tokens_, dialect_).Parse();
    Check(spec, value_start, v);
    const Token& next = tokens_.Peek();
    if (next.kind != TokenKind::kEnd && next.kind != TokenKind::kIdentifier)
      tokens_.Fail(next, "unexpected " + Describe(next) + " after the value of " + spec.name);
    if (set_[k])
      std::cerr << ToString(tokens_.Where(name)) << ": warning: " << spec.name
                << " is set again (the last value is used)\n";
    set_[k] = true;
    Set(params_, spec, v);
  }

  TokenStream tokens_;
  Params& params_;
  std::vector<bool> set_;
  ExpressionDialect dialect_;
};

void CrossCheck(const Params& p, const std::string& file) {
  const SourceLocation where{file, 0, 0};
  if (!(p.small_sigma <= p.sigma))
    throw InputError(where, "SMALL_SIGMA (" + Shortest(p.small_sigma) +
                                ") must not be larger than SIGMA (" + Shortest(p.sigma) + ")");
  if (!(p.epsilon <= p.sigma))
    throw InputError(where, "EPSILON (" + Shortest(p.epsilon) +
                                ") must not be larger than SIGMA (" + Shortest(p.sigma) + ")");
  if (!(p.delta < p.r))
    throw InputError(
        where, "DELTA (" + Shortest(p.delta) + ") must be smaller than R (" + Shortest(p.r) + ")");
}

}  // namespace

Params ParseParams(std::string_view text, const std::string& file_name, const Params& base) {
  Params result = base;
  ParamParser(text, file_name, &result).Run();
  CrossCheck(result, file_name);
  return result;
}

Params ReadParams(const std::string& path, const Params& base) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "cannot open the parameter file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError({path, 0, 0}, "cannot read the parameter file");
  return ParseParams(text.str(), path, base);
}

bool LookupParameter(const Params& params, std::string_view key, double* value) {
  const int k = FindKey(key);
  if (k < 0) return false;
  *value = Get(params, Keys()[k]);
  return true;
}

std::string FormatParams(const Params& params) {
  std::string out;
  for (const KeySpec& k : Keys()) {
    const double v = Get(params, k);
    const std::vector<std::string_view> names = SymbolsOf(k.type);
    std::string text;
    if (k.type == KeyType::kBool) {
      text = v != 0.0 ? "TRUE" : "FALSE";
    } else if (!names.empty() && v >= 0 && v < static_cast<double>(names.size())) {
      text = std::string(names[static_cast<size_t>(v)]);
    } else {
      text = Shortest(v);
    }
    out += std::string(k.name) + " = " + text + "\n";
  }
  return out;
}

}  // namespace cuik
