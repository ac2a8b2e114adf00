// Runs a whole branch-and-prune search in this process on a pool of threads. Results (the set and
// canonical order of solution boxes) are identical for any number of threads, except when
// N_SOLUTIONS stops the search early: then which boxes are found first depends on timing.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "param/params.h"
#include "solve/solve_result.h"
#include "system/system.h"

namespace cuik {

/// How to run a local search.
struct LocalDriverOptions {
  int threads = 1;                 ///< worker threads (>= 1)
  uint64_t seed = 0;               ///< seeds every random choice (with each node's path)
  double progress_period_s = 0.25; ///< how often on_progress is called
  std::function<void(const SolveProgress&)> on_progress;   ///< optional
  std::function<void(const SolutionBox&)> on_solution;     ///< optional, called in discovery order
  std::function<double(const Box&)> criterion;             ///< MIN key of a box (kMinimize)
  const std::atomic<bool>* cancel = nullptr;               ///< optional: set to stop
};

/// Searches the whole box of system (the prepared, solver-side system) with params.
SolveResult SolveLocally(const System& system, const Params& params, const LocalDriverOptions& options);

/// Sorts solutions into the canonical order of the search order (see frontier.h).
void SortCanonically(std::vector<SolutionBox>& solutions, SearchOrder order,
                     const std::function<double(const Box&)>& criterion);

/// Volume of a box over the flagged variables.
double Volume(const Box& box, const std::vector<bool>& mask);

}  // namespace cuik
