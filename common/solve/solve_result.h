// What a branch-and-prune search produces: solution boxes and statistics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "interval/box.h"

namespace cuik {

/// One solution box, over the prepared (solver-side) variables.
struct SolutionBox {
  Box box;               ///< the reduced box
  std::string path;      ///< tree node it came from (canonical order key)
  bool verified = false; ///< existence and uniqueness proved (`<S>`)
  bool lp_error = false; ///< produced after an LP failure (`E`)
  double seconds = 0;    ///< elapsed time when found
};

/// Counters of one search (the `.sol` statistics block).
struct SolveStatistics {
  uint64_t boxes_processed = 0;  ///< boxes taken from the frontier
  uint64_t empty_boxes = 0;      ///< proven empty
  uint64_t bisections = 0;       ///< boxes split
  uint64_t solutions = 0;        ///< solution boxes
  uint64_t verified = 0;         ///< of which certified
  uint64_t lp_error_boxes = 0;   ///< boxes that met an LP failure
  uint64_t reductions = 0;       ///< fixpoint rounds over all boxes
  uint64_t lps_solved = 0;       ///< LP optimisations
  uint64_t simplex_pivots = 0;   ///< simplex iterations of those LPs
  uint64_t lp_failures = 0;      ///< LPs without a usable answer
  int max_depth = 0;             ///< deepest bisection level
  int threads = 1;               ///< threads used
  double wall_seconds = 0;       ///< elapsed time
  double cpu_seconds = 0;        ///< process CPU time
  double search_volume = 0;      ///< volume of the initial box (size variables)
  double solution_volume = 0;    ///< sum of the solution boxes' volumes (size variables)
  double max_solution_diagonal = 0;  ///< largest solution box diagonal
  bool stopped_early = false;    ///< N_SOLUTIONS reached or cancelled before the tree was exhausted
};

/// Progress of a running search, for progress bars.
struct SolveProgress {
  uint64_t processed = 0;        ///< boxes processed so far
  uint64_t pending = 0;          ///< boxes waiting in the frontier (plus in flight)
  uint64_t solutions = 0;        ///< solution boxes so far
  double elapsed_seconds = 0;    ///< since the start
  double remaining_fraction = 1; ///< share of the initial volume still unexplored (2^-depth sum)
};

/// Solution boxes in canonical order plus statistics.
struct SolveResult {
  std::vector<SolutionBox> solutions;  ///< canonical order (see frontier.h)
  SolveStatistics statistics;          ///< counters
};

}  // namespace cuik
