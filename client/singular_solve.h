// Solving a singular-set system (singular/singular_problem.h) like any `cuik solve` job: the
// system is written as `.cuik` text, re-parsed with the world's parameters and submitted to the
// embedded service (or run on plain threads); the solutions are also projected on the
// coordinates of interest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "client/connection.h"
#include "client/problem_loader.h"
#include "singular/singular_problem.h"
#include "solve/solve_result.h"

namespace cuik {

/// How to run a singular-set job.
struct SingularSolveOptions {
  int threads = 1;            ///< worker threads
  uint64_t seed = 1;          ///< split seed
  bool threads_only = false;  ///< plain threaded search instead of the embedded service
  ServerOptions server;       ///< a remote coordinator (server empty: the embedded service)
};

/// A solved singular-set problem.
struct SingularRun {
  LoadedProblem problem;                 ///< the written system, parsed and prepared
  SolveResult result;                    ///< solution boxes (prepared variables) and statistics
  std::vector<std::string> coordinates;  ///< names of the reported coordinates
  std::vector<Box> projected;            ///< per solution: its box over the coordinates
};

/// The `.cuik` text of a singular problem: a header naming what it is, the notes, the system.
std::string SingularCuikText(const singular::SingularProblem& problem, const std::string& what);

/// Parameter texts for a world: its `.param` beside it (or request.param_file) and overrides.
ProblemTexts WorldParamTexts(const ProblemRequest& request, std::string* base);

/// Writes nothing: parses cuik_text (named cuik_path) with params' texts, prepares and solves it.
SingularRun SolveSingular(const singular::SingularProblem& problem, ProblemTexts texts,
                          const std::string& cuik_path, const std::string& what,
                          const SingularSolveOptions& options);

/// The projected boxes as text: a comment header, then `{ k name[lo,hi] ... }` per solution.
std::string ProjectedBoxesText(const SingularRun& run, const std::string& what);

}  // namespace cuik
