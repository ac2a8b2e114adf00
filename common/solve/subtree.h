// Exploring a subtree of the search within a budget: the unit of work a worker does for one
// leased task. Depth first from the root; when the budget runs out, the boxes not yet processed
// are returned so the coordinator can hand them out again. Every node is processed exactly once
// over the whole search, so the union of all tasks' solutions is the same as one local search.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "solve/branch_step.h"
#include "solve/solve_result.h"

namespace cuik {

/// Limits of one task.
struct SubtreeBudget {
  uint32_t max_boxes = 256;        ///< process at most this many boxes
  double max_seconds = 0.05;       ///< and stop after this much time (checked between boxes)
  /// Optional flags; when any is set, exploration stops at the next box (drain, cancel).
  std::array<const std::atomic<bool>*, 2> stop_flags{};
};

/// What one task produced.
struct SubtreeResult {
  std::vector<SolutionBox> solutions;  ///< solution boxes (seconds = time within the task)
  std::vector<SearchNode> unfinished;  ///< boxes left when the budget ran out
  SolveStatistics counters;            ///< boxes processed, empty, bisections, reductions
};

/// Explores node's subtree with step until the budget runs out or the subtree is exhausted.
SubtreeResult ExploreSubtree(BranchAndPruneStep& step, SearchNode root, const SubtreeBudget& budget);

}  // namespace cuik
