// Nearest-neighbour and radius queries over the nodes of a growing tree, not O(n) per query:
// a logarithmic family of static kd-trees (Bentley-Saxe). Points are kept in blocks whose sizes
// are distinct powers of two times kLeaf; adding a point fills a small buffer scanned linearly,
// a full buffer becomes a block, and equal-sized blocks are merged by rebuilding one kd-tree over
// both. Each kd-tree splits at the median of its widest coordinate, so the index adapts to
// points lying on a low-dimensional manifold of a high-dimensional space. Deterministic: the
// answer depends only on the sequence of added points (ties go to the earlier point).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "atlas/topology.h"

namespace cuik::plan {

/// Points of dimension m, identified by the order they were added in (0, 1, ...). Value type.
/// On the circular coordinates of its topology distances go the short way round (points are
/// indexed normalised into (-pi, pi], where the kd-tree's pruning bound min(|q - split|,
/// pi - |q|) holds).
class NearestNeighbours {
 public:
  /// An empty index of m-dimensional points (Euclidean, or with topology's circular coordinates).
  explicit NearestNeighbours(int m, atlas::Topology topology = {});

  /// Adds x; its id is the previous size().
  void Add(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// Number of points.
  int size() const { return static_cast<int>(points_.size()) / m_; }
  /// Id of the point nearest to q (Euclidean, or the short way round), -1 when empty.
  int Nearest(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Ids of the points within distance r of q, increasing.
  std::vector<int> WithinRadius(const Eigen::Ref<const Eigen::VectorXd>& q, double r) const;

 private:
  static constexpr int kLeaf = 16;  // buffer size and kd-tree leaf size
  struct KdNode {
    int lo = 0, hi = 0;       // range of the block's id array
    int left = -1, right = -1;  // children (-1: leaf)
    int dim = 0;
    double split = 0;
  };
  struct Block {
    std::vector<int> ids;      // point ids, permuted by the build
    std::vector<KdNode> nodes;  // nodes[0] is the root
  };

  const double* Point(int id) const { return points_.data() + static_cast<size_t>(id) * m_; }
  double Distance2(int id, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  int Build(Block& b, int lo, int hi);
  void Nearest(const Block& b, int node, const Eigen::Ref<const Eigen::VectorXd>& q, int& best,
               double& best_d2) const;
  void Radius(const Block& b, int node, const Eigen::Ref<const Eigen::VectorXd>& q, double r2,
              std::vector<int>& out) const;
  static void Consider(int id, double d2, int& best, double& best_d2);
  // query with its circular entries in (-pi, pi], where the points are (query itself when
  // there are none; storage holds the copy otherwise).
  Eigen::Ref<const Eigen::VectorXd> Normalised(const Eigen::Ref<const Eigen::VectorXd>& query,
                                               Eigen::VectorXd& storage) const;
  // A lower bound of the distance along dimension dim from q to the far side of a split.
  double FarBound(int dim, double diff, const Eigen::Ref<const Eigen::VectorXd>& q) const;

  int m_;
  atlas::Topology topology_;
  std::vector<bool> circular_;  // per dimension (empty: none)
  std::vector<double> points_;  // m values per point, in id order
  std::vector<int> buffer_;     // ids not yet in a block
  std::vector<Block> blocks_;   // decreasing sizes
};

}  // namespace cuik::plan
