// Helpers of the singular-set tests: solve a system given as `.cuik` text and get its solution
// boxes over the original variables.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "expr/cuik_writer.h"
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

}  // namespace cuik::singular
