// What every atlas planner (AtlasRRT, AtlasRRT*, Atlas T-RRT) keeps during one Plan call: the
// atlas and trees it grows, its random stream, its limits and clock, and the conversion of the
// trees into a path and a PlanResult. The planners themselves only hold their main loop.
#pragma once

#include <Eigen/Dense>
#include <chrono>
#include <optional>

#include "plan/branch.h"
#include "plan/planner.h"
#include "plan/planner_atlas.h"
#include "plan/planner_trees.h"
#include "plan/query_check.h"
#include "plan/random_stream.h"

namespace cuik::plan {

/// One planning run. Borrows its arguments (they must outlive it).
class AtlasPlannerRun {
 public:
  /// Checks the query and roots tree 0 at the start (node 0) and, when trees == 2, tree 1 at
  /// the goal (node 1), each with a chart centred there.
  AtlasPlannerRun(const ConstrainedSpace& space, const PlanQuery& query, const PlannerLimits& limits,
                  int trees);

  /// True when the time or node limit is reached.
  bool OutOfBudget() const;
  /// Wall time since construction.
  double Seconds() const;

  /// Adds the points of branch as a chain of nodes of tree hanging from parent (cost: path
  /// length from the root). Returns the last node (parent when the branch is empty).
  int AddBranch(const BranchResult& branch, int parent, int tree);
  /// The points from the root of node's tree down to node.
  std::vector<Eigen::VectorXd> FromRoot(int node) const;
  /// start ... node0 (tree 0) followed by node1 ... goal (tree 1); node1's point is dropped when
  /// it repeats node0's.
  Path Joined(int node0, int node1) const;

  /// The result: the path (when found), the trees, the atlas and the counters.
  PlanResult Finish(std::optional<Path> path);

  PlannerAtlas atlas;      ///< the charts
  PlannerTrees trees;      ///< the nodes
  RandomStream rng;        ///< every random choice
  const PlanQuery& query;  ///< start and goal
  const PlannerLimits& limits;  ///< when to stop
  int iterations = 0;      ///< main-loop iterations (the planner counts them)
  int root[2] = {-1, -1};  ///< root node of each tree

 private:
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace cuik::plan
