// The trees of the ambient-space baselines (cc-RRT, CBiRRT): nodes on the manifold grown by
// steps of DELTA in the ambient space, each projected back onto F(x) = 0 with minimum-norm
// Newton (ALGORITHMS.md §6.7), and the brute-force nearest-node query they need (contiguous
// storage; adequate for the tens of thousands of nodes a 10 s run grows).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "atlas/chart.h"
#include "plan/constrained_space.h"
#include "plan/graph_support.h"
#include "plan/path.h"
#include "plan/search_tree.h"

namespace cuik::plan {

/// One tree of manifold points. Value type.
class AmbientTree {
 public:
  /// An empty tree in dimension m; tree is its index in the SearchTree output.
  AmbientTree(int m, int tree, const atlas::Topology& topology) : m_(m), tree_(tree), topology_(topology) {}
  /// Adds x with parent (-1: root); returns its index. Distances are the short way round on
  /// topology's circular coordinates.
  int Add(const Eigen::VectorXd& x, int parent);
  /// Index of the node nearest to q (the tree must not be empty).
  int Nearest(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Node i.
  Eigen::Map<const Eigen::VectorXd> point(int i) const {
    return {points_.data() + static_cast<size_t>(i) * m_, m_};
  }
  /// Parent of node i (-1 for the root).
  int parent(int i) const { return parents_[i]; }
  /// Number of nodes.
  int size() const { return static_cast<int>(parents_.size()); }
  /// The points from the root to node i.
  std::vector<Eigen::VectorXd> Branch(int i) const;
  /// Appends the nodes to out (parents offset to out's indexing, tree index set).
  void AppendTo(SearchTree& out) const;

 private:
  int m_;
  int tree_;
  const atlas::Topology& topology_;  // the space's (outlives the tree)
  std::vector<double> points_;
  std::vector<int> parents_;
};

/// How the steps of an ambient extension are aimed.
enum class AmbientStepRule {
  kFixedDirection,  ///< cc-RRT: the i-th point is q_near + i DELTA v, v fixed at the start
  kRecomputed,      ///< CBiRRT: the direction is recomputed from each projected point
};

/// Outcome of an extension.
struct AmbientExtension {
  int last = -1;         ///< last node added (the start node when none was)
  bool reached = false;  ///< the last node is within DELTA of the target
};

/// Grows tree from node from toward target: each step projected with Newton and accepted when
/// Newton converges, the step is at most 2 DELTA (and at least DELTA/50 for kRecomputed), the
/// distance to the target decreases and the point is valid. Stops at the first rejected step,
/// when the target is within DELTA, when max_nodes nodes exist or when deadline expires.
AmbientExtension ExtendAmbient(const ConstrainedSpace& space, AmbientTree& tree, int from,
                               const Eigen::VectorXd& target, AmbientStepRule rule,
                               const CountedValidity& valid, int max_nodes,
                               const Deadline& deadline, atlas::ChartWorkspace& ws);

}  // namespace cuik::plan
