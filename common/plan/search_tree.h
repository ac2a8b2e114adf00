// The trees (or, for A* and greedy best-first, the chart graph) a planner grew, kept for output
// (`NAME.rrt`, plotting) and for tests. Node 0 of each tree is its root (start or goal).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace cuik::plan {

/// One node: a manifold point and the node it was reached from.
struct TreeNode {
  Eigen::VectorXd x;  ///< configuration
  int parent = -1;    ///< index of the parent node in the same tree (-1: root)
  int tree = 0;       ///< 0: rooted at the start, 1: rooted at the goal
  int chart = -1;     ///< chart of the planner's atlas the node lies in (-1: none)
  double cost = 0;    ///< cost from the root (path length, or T-RRT's cost), as the planner keeps it
};

/// All nodes of all trees, in creation order. Value type.
struct SearchTree {
  std::vector<TreeNode> nodes;  ///< every node, roots included
};

}  // namespace cuik::plan
