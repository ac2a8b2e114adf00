// The trees of a sampling planner: the nodes (a SearchTree, kept for output), a nearest-neighbour
// index per tree and the way back to a root. Shared by the atlas planners; the ambient ones may
// use it too.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "plan/nearest_neighbours.h"
#include "plan/search_tree.h"

namespace cuik::plan {

/// One or two trees (0: rooted at the start, 1: at the goal) over m-dimensional points.
class PlannerTrees {
 public:
  /// No nodes yet; distances the short way round on topology's circular coordinates.
  PlannerTrees(int m, const atlas::Topology& topology)
      : index_{NearestNeighbours(m, topology), NearestNeighbours(m, topology)} {}

  /// Adds a node and returns its id.
  int Add(const Eigen::VectorXd& x, int parent, int tree, int chart, double cost);
  /// Number of nodes (both trees).
  int size() const { return static_cast<int>(nodes_.nodes.size()); }
  /// Node id.
  const TreeNode& node(int id) const { return nodes_.nodes[id]; }
  /// Node id, to rewire it (RRT*).
  TreeNode& mutable_node(int id) { return nodes_.nodes[id]; }
  /// The node of tree nearest to q, -1 when the tree is empty.
  int Nearest(int tree, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Nodes of tree within distance r of q, by increasing id.
  std::vector<int> WithinRadius(int tree, const Eigen::Ref<const Eigen::VectorXd>& q, double r) const;
  /// Node ids from the root of id's tree down to id.
  std::vector<int> FromRoot(int id) const;
  /// Hands the nodes over.
  SearchTree Release() { return std::move(nodes_); }

 private:
  SearchTree nodes_;
  NearestNeighbours index_[2];
  std::vector<int> ids_[2];  // index entry -> node id
};

}  // namespace cuik::plan
