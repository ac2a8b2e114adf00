#include "singular/singular_problem.h"

#include <algorithm>
#include <stdexcept>

#include "prepare/prepare.h"
#include "singular/regular_rows.h"

namespace cuik::singular {
namespace {

constexpr int kSamples = 6;

std::string Names(const System& s, const std::vector<int>& vars) {
  std::string out;
  for (int v : vars) out += (out.empty() ? "" : ", ") + s.variables[v].name;
  return out;
}

// The base system simplified as the solver would (substitutions, no dummies), so that no
// multiplier is spent on equations that only define eliminated variables (ALGORITHMS.md §6.5:
// the original differentiates its simplified system too). Coordinates that were eliminated come
// back as variables with their affine equation; coords becomes their indices in the result.
System Simplified(const System& base, const Params& params, std::vector<int>& coords,
                  std::vector<int>& reported, std::vector<std::string>& notes) {
  Params p = params;
  p.dummify = 0;
  const PreparedSystem prepared = Prepare(base, p);
  if (prepared.inconsistent)
    throw std::invalid_argument("the equations have no solution: " + prepared.inconsistency);
  System s = prepared.system;
  s.source_file = base.source_file;
  const VariableMap& map = prepared.map;
  std::vector<int*> all;
  for (int& v : coords) all.push_back(&v);
  for (int& v : reported) all.push_back(&v);
  for (int* pv : all) {
    int& v = *pv;
    const VariableImage& image = map.images()[v];
    if (image.free) throw std::invalid_argument("'" + base.variables[v].name + "' is unconstrained");
    if (image.terms.size() == 1 && image.terms[0].second == 1.0 && image.constant == 0.0 &&
        map.sources()[image.terms[0].first].original == v) {
      v = image.terms[0].first;
      continue;
    }
    Variable x = base.variables[v];
    s.variables.push_back(x);
    const int id = static_cast<int>(s.variables.size()) - 1;
    Equation eq;
    eq.role = EquationRole::kCoord;
    eq.terms.push_back(Monomial{1.0, {Factor{id}}});
    for (const auto& [var, coefficient] : image.terms) eq.terms.push_back(Monomial{-coefficient, {Factor{var}}});
    eq.rhs = image.constant;
    eq.Normalize();
    s.equations.push_back(std::move(eq));
    v = id;
  }
  notes.push_back("simplified from " + std::to_string(base.variables.size()) + " variables and " +
                  std::to_string(base.equations.size()) + " equations to " +
                  std::to_string(s.variables.size()) + " and " + std::to_string(s.equations.size()) +
                  " before adding the multipliers");
  return s;
}

// The rows that only define the reported coordinates (COORD rows holding them), when those
// variables occur nowhere else: such rows are solved but need no multiplier, which keeps, e.g.,
// the trigonometric rows of an input angle out of the inverse-singularity equations.
std::vector<int> ReportRows(const System& sys, const std::vector<int>& reported) {
  std::vector<int> rows;
  for (size_t e = 0; e < sys.equations.size(); ++e) {
    bool holds = false;
    for (const Monomial& m : sys.equations[e].terms)
      for (const Factor& f : m.factors)
        holds |= std::find(reported.begin(), reported.end(), f.var) != reported.end();
    if (!holds) continue;
    if (sys.equations[e].role != EquationRole::kCoord) return {};
    rows.push_back(static_cast<int>(e));
  }
  return rows;
}

// True when x occurs in eq only as one term c*x (c constant): eq then fixes x from the rest.
bool DefinesLinearly(const Equation& eq, int x) {
  int terms = 0;
  for (const Monomial& m : eq.terms)
    for (const Factor& f : m.factors)
      if (f.var == x) {
        if (m.factors.size() != 1 || f.kind != FactorKind::kPower || f.exponent != 1) return false;
        ++terms;
      }
  return terms == 1;
}

std::vector<int> VariablesOf(const Equation& eq) {
  std::vector<int> vars;
  for (const Monomial& m : eq.terms)
    for (const Factor& f : m.factors)
      if (std::find(vars.begin(), vars.end(), f.var) == vars.end()) vars.push_back(f.var);
  return vars;
}

// The kept variables and those they determine: a row whose variables are all kept but one, x,
// which it holds linearly, makes x a function of the kept ones (e.g. cos(a) = c for a kept angle
// a). Projecting on that larger set has the same critical points (its image is a graph over the
// kept coordinates), and rows left with only kept variables are that image's own equations: by
// the Lagrange condition over the remaining rows alone, they need no multiplier. Their
// multipliers would be free at every point (lambda^T dF/dx_j is 0 for every differentiated x_j).
std::vector<int> KeptClosure(const System& sys, const std::vector<int>& rows, std::vector<int> kept) {
  std::vector<bool> is_kept(sys.variables.size(), false);
  for (int v : kept) is_kept[v] = true;
  for (bool grew = true; grew;) {
    grew = false;
    for (int r : rows) {
      std::vector<int> free;
      for (int v : VariablesOf(sys.equations[r]))
        if (!is_kept[v]) free.push_back(v);
      if (free.size() != 1 || !DefinesLinearly(sys.equations[r], free[0])) continue;
      is_kept[free[0]] = true;
      kept.push_back(free[0]);
      grew = true;
    }
  }
  return kept;
}

// Extends p.base, differentiating the independent rows of its simplified system and keeping
// the coordinates `keep` that vary independently on the solution set (the others are
// differentiated too, and noted); `reported` are only computed.
void Extend(SingularProblem& p, const Params& params, std::vector<int> keep,
            std::vector<int> reported, uint64_t seed) {
  const System sys = Simplified(p.base.system(), params, keep, reported, p.notes);
  const auto samples = SampleSolutions(sys, kSamples, seed);
  std::vector<int> all = DifferentiableRows(sys);
  const std::vector<int> report_rows = ReportRows(sys, reported);
  std::erase_if(all, [&](int r) {
    return std::find(report_rows.begin(), report_rows.end(), r) != report_rows.end();
  });
  std::vector<int> rows = all, kept = keep;
  if (samples.empty()) {
    p.notes.push_back("no point of the solution set was found by Newton: every equation is "
                      "differentiated and every coordinate kept (redundant equations would make "
                      "every point singular)");
  } else {
    rows = IndependentRows(sys, all, samples);
    if (rows.size() < all.size())
      p.notes.push_back(std::to_string(all.size() - rows.size()) +
                        " equations are dependent on the others at generic points and get no "
                        "multiplier (they are still solved)");
    kept = IndependentCoordinates(sys, rows, keep, samples);
    std::vector<int> dropped;
    for (int v : keep)
      if (std::find(kept.begin(), kept.end(), v) == kept.end()) dropped.push_back(v);
    if (!dropped.empty())
      p.notes.push_back("not independent on the solution set (constant or determined by the "
                        "others), so differentiated: " + Names(sys, dropped));
  }
  const std::vector<int> closure = KeptClosure(sys, rows, kept);
  const size_t before = rows.size();
  std::erase_if(rows, [&](int r) {
    for (int v : VariablesOf(sys.equations[r]))
      if (std::find(closure.begin(), closure.end(), v) == closure.end()) return false;
    return true;
  });
  if (closure.size() > kept.size())
    p.notes.push_back("kept as functions of the kept coordinates: " +
                      Names(sys, std::vector<int>(closure.begin() + kept.size(), closure.end())) +
                      "; " + std::to_string(before - rows.size()) +
                      " rows on kept variables only get no multiplier");
  p.extension = AddJacobian(sys, closure, rows);
}

}  // namespace

SingularProblem WorkspaceProblem(const kinematics::Mechanism& mechanism, const Params& params,
                                 const std::string& link, const Eigen::Vector3d& point,
                                 uint64_t seed) {
  SingularProblem p;
  p.base = SingularEquations(mechanism, params);
  const std::array<int, 3> xyz = AddPointPosition(mechanism, link, point, p.base);
  p.coordinates.assign(xyz.begin(), xyz.end());
  Extend(p, params, p.coordinates, {}, seed);
  return p;
}

SingularProblem SingularityProblem(const kinematics::Mechanism& mechanism, const Params& params,
                                   const std::vector<std::string>& inputs,
                                   const std::vector<std::string>& outputs, SingularityKind kind,
                                   uint64_t seed) {
  if (inputs.empty() || outputs.empty())
    throw std::invalid_argument("singularities need --inputs and --outputs");
  SingularProblem p;
  p.base = SingularEquations(mechanism, params);
  std::vector<int> in, out;
  for (const std::string& t : inputs) in.push_back(AddCoordinate(mechanism, ParseCoordinate(t), p.base));
  for (const std::string& t : outputs) out.push_back(AddCoordinate(mechanism, ParseCoordinate(t), p.base));
  for (int v : in)
    if (std::find(out.begin(), out.end(), v) != out.end())
      throw std::invalid_argument("'" + p.base.system().variables[v].name +
                                  "' is both an input and an output");
  p.coordinates = in;
  p.coordinates.insert(p.coordinates.end(), out.begin(), out.end());
  const bool forward = kind == SingularityKind::kForward;
  Extend(p, params, forward ? in : out, forward ? out : in, seed);
  return p;
}

std::string NotesAsComments(const std::vector<std::string>& notes) {
  std::string out;
  for (const std::string& n : notes) out += "% " + n + "\n";
  return out;
}

}  // namespace cuik::singular
