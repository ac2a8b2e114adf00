#include "solve/subtree.h"

#include <algorithm>

namespace cuik {

SubtreeResult ExploreSubtree(BranchAndPruneStep& step, SearchNode root, const SubtreeBudget& budget) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  SubtreeResult out;
  SolveStatistics& st = out.counters;
  const PruneStats before = step.stats();
  std::vector<SearchNode> stack;
  stack.push_back(std::move(root));
  while (!stack.empty()) {
    if (st.boxes_processed >= budget.max_boxes || elapsed() >= budget.max_seconds) break;
    if (std::any_of(budget.stop_flags.begin(), budget.stop_flags.end(),
                    [](const std::atomic<bool>* f) { return f && f->load(std::memory_order_relaxed); }))
      break;
    SearchNode node = std::move(stack.back());
    stack.pop_back();
    StepResult r = step.Process(node);
    ++st.boxes_processed;
    st.reductions += r.reductions;
    st.max_depth = std::max(st.max_depth, node.depth());
    if (r.lp_error) ++st.lp_error_boxes;
    switch (r.outcome) {
      case StepOutcome::kEmpty: ++st.empty_boxes; break;
      case StepOutcome::kSolution:
        ++st.solutions;
        if (r.verified) ++st.verified;
        out.solutions.push_back({std::move(r.box), node.path, r.verified, r.lp_error, elapsed()});
        break;
      case StepOutcome::kSplit:
        ++st.bisections;
        // Upper half below lower half on the stack: the lower half is explored first.
        stack.push_back(std::move(r.children[1]));
        stack.push_back(std::move(r.children[0]));
        break;
    }
  }
  out.unfinished = std::move(stack);
  const PruneStats& after = step.stats();
  st.lps_solved = after.lps_solved - before.lps_solved;
  st.simplex_pivots = after.simplex_pivots - before.simplex_pivots;
  st.lp_failures = after.lp_failures - before.lp_failures;
  st.wall_seconds = elapsed();
  return out;
}

}  // namespace cuik
