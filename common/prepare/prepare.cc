#include "prepare/prepare.h"

#include <cmath>
#include <cstdio>

#include "prepare/dummify.h"
#include "prepare/elimination.h"
#include "prepare/removal.h"
#include "prepare/simplify.h"
#include "prepare/workspace.h"

namespace cuik {
namespace {

void RemapTerms(std::vector<Monomial>& terms, const std::vector<int>& index) {
  for (Monomial& m : terms)
    for (Factor& f : m.factors) f.var = index[f.var];
}

void RemapMatrix(MatrixEquation& eq, const std::vector<int>& index) {
  for (auto& product : eq.products)
    for (MatrixFactor& f : product) {
      for (int& v : f.vars)
        if (v >= 0) v = index[v];
      if (f.scale_var >= 0) f.scale_var = index[f.scale_var];
    }
}

// The alive variables of ws, renumbered in their original order; index[i] = new index or -1.
System Compact(Workspace& ws, std::vector<int>& index) {
  System& from = ws.system;
  System out;
  index.assign(from.variables.size(), -1);
  for (size_t i = 0; i < from.variables.size(); ++i) {
    if (ws.status[i] != VariableStatus::kAlive) continue;
    index[i] = static_cast<int>(out.variables.size());
    out.variables.push_back(from.variables[i]);
  }
  out.equations = std::move(from.equations);
  for (Equation& eq : out.equations) RemapTerms(eq.terms, index);
  out.matrix_equations = std::move(from.matrix_equations);
  for (MatrixEquation& eq : out.matrix_equations) RemapMatrix(eq, index);
  out.objective = std::move(from.objective);
  RemapTerms(out.objective, index);
  out.objective_constant = from.objective_constant;
  out.search = from.search;
  out.source_file = from.source_file;
  out.source_text = from.source_text;
  return out;
}

VariableMap BuildMap(const Workspace& ws, const System& original, const std::vector<int>& index,
                     const System& prepared, const std::vector<std::vector<Factor>>& dummies) {
  const size_t n = original.variables.size();
  std::vector<AffineImage> images(n);
  std::vector<Interval> bounds(n);
  for (size_t i = 0; i < n; ++i) {
    const bool removed = ws.status[i] == VariableStatus::kRemoved;
    bounds[i] = removed ? ws.system.variables[i].range : original.variables[i].range;
    images[i] = ws.images[i];
    for (AffineTerm& t : images[i].terms) t.var = index[t.var];
  }
  std::vector<SimplifiedSource> sources(prepared.variables.size());
  for (size_t i = 0; i < n; ++i)
    if (index[i] >= 0) sources[index[i]].original = static_cast<int>(i);
  const size_t first_dummy = prepared.variables.size() - dummies.size();
  for (size_t d = 0; d < dummies.size(); ++d) sources[first_dummy + d].monomial = dummies[d];
  Box ranges;
  for (const Variable& v : prepared.variables) ranges.push_back(v.range);
  return VariableMap(std::move(images), std::move(bounds), std::move(sources), std::move(ranges));
}

std::string FormatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string FormatAffine(const VariableImage& image, const System& simplified) {
  std::string out = image.constant != 0.0 ? FormatNumber(image.constant) : "";
  for (const auto& [var, coefficient] : image.terms) {
    const double mag = std::fabs(coefficient);
    const std::string term =
        (mag == 1.0 ? "" : FormatNumber(mag) + "*") + simplified.variables[var].name;
    if (out.empty()) {
      out = (coefficient < 0 ? "-" : "") + term;
    } else {
      out += (coefficient < 0 ? " - " : " + ") + term;
    }
  }
  return out.empty() ? "0" : out;
}

}  // namespace

PreparedSystem Prepare(const System& original, const Params& params) {
  Workspace ws(original, params.epsilon);
  DropVelocityEquations(ws);
  RemoveUnused(ws);
  const int level = EffectiveLevel(ws.system, params.simplification_level);
  Simplify(ws, level);
  if (level >= 2 && !ws.inconsistent) ReduceSharedNonlinearParts(ws);
  RemoveUnused(ws);

  PreparedSystem out;
  out.inconsistent = ws.inconsistent;
  out.inconsistency = ws.inconsistency;
  std::vector<int> index;
  out.system = Compact(ws, index);
  std::vector<std::vector<Factor>> dummies;
  if (!out.inconsistent) dummies = Dummify(out.system, params.dummify);
  out.map = BuildMap(ws, original, index, out.system, dummies);
  for (const Equation& eq : out.system.equations) out.classes.push_back(Classify(eq));
  return out;
}

std::string PreparedSystem::DescribeMapping(const System& original) const {
  std::string out;
  const std::vector<VariableImage>& images = map.images();
  for (size_t i = 0; i < images.size(); ++i) {
    const VariableImage& im = images[i];
    const std::string& name = original.variables[i].name;
    if (im.free) {
      const Interval& b = map.bounds()[i];
      out += "% " + name + " : [" + FormatNumber(b.lo) + ", " + FormatNumber(b.hi) +
             "] (unused, removed)\n";
    } else if (im.terms.empty()) {
      out += "% " + name + " = " + FormatNumber(im.constant) + " (constant)\n";
    } else if (im.terms.size() == 1 && im.constant == 0.0 && im.terms[0].second == 1.0 &&
               map.sources()[im.terms[0].first].original == static_cast<int>(i)) {
      continue;  // kept as it is
    } else {
      out += "% " + name + " = " + FormatAffine(im, system) + "\n";
    }
  }
  return out;
}

}  // namespace cuik
