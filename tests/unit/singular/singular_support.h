// Helpers of the singular-set tests: solve a system given as `.cuik` text and get its solution
// boxes over the original variables.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "expr/cuik_writer.h"
#include "numeric/jacobian.h"
#include "singular/add_jacobian.h"
#include "problem/problem_texts.h"
#include "solve/local_driver.h"

namespace cuik::singular {

/// A solved text: the parsed problem and the solution boxes mapped to its variables.
struct SolvedText {
  ReadyProblem ready;
  std::vector<Box> boxes;
  SolveStatistics statistics;
  /// Index of a variable of the parsed system.
  int Var(const std::string& name) const { return ready.original.FindVariable(name); }
};

/// Parses text with the parameter overrides and solves it on one thread.
inline SolvedText SolveText(const std::string& text, const std::vector<std::string>& overrides) {
  ProblemTexts texts;
  texts.cuik_file = "test.cuik";
  texts.cuik_text = text;
  texts.overrides = overrides;
  SolvedText out;
  out.ready = ReadyFromTexts(texts);
  LocalDriverOptions options;
  options.threads = 1;
  const SolveResult r = SolveLocally(out.ready.prepared.system, out.ready.params, options);
  for (const SolutionBox& s : r.solutions) out.boxes.push_back(out.ready.prepared.map.ToOriginal(s.box));
  out.statistics = r.statistics;
  return out;
}

/// A system as `.cuik` text.
inline std::string CuikText(const System& system) {
  std::ostringstream out;
  WriteCuik(system, out);
  return out.str();
}

/// Smallest singular value of an extension's differentiated rows over its differentiated
/// variables (neither kept nor multipliers) at a point of the extension system: near 0 on the
/// singular set.
inline double SmallestSingularValue(const JacobianExtension& ext, const std::vector<double>& point) {
  Jacobian jac(ext.system, ext.rows);
  Eigen::MatrixXd j;
  jac.EvaluateAt(point, j);
  std::vector<int> columns;
  for (size_t v = 0; v < ext.system.variables.size(); ++v) {
    const auto is = [&](const std::vector<int>& list) { return std::find(list.begin(), list.end(), v) != list.end(); };
    if (!is(ext.kept) && !is(ext.multipliers)) columns.push_back(static_cast<int>(v));
  }
  Eigen::MatrixXd block(j.rows(), columns.size());
  for (size_t c = 0; c < columns.size(); ++c) block.col(c) = j.col(columns[c]);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(block).singularValues().tail(1)(0);
}

}  // namespace cuik::singular
