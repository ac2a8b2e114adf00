#include "plan/nearest_neighbours.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cuik::plan {

NearestNeighbours::NearestNeighbours(int m, atlas::Topology topology) : m_(m), topology_(std::move(topology)) {
  if (!topology_.any()) return;
  circular_.assign(m_, false);
  for (int i : topology_.indices()) circular_[i] = true;
}

Eigen::Ref<const Eigen::VectorXd> NearestNeighbours::Normalised(const Eigen::Ref<const Eigen::VectorXd>& query,
                                                                Eigen::VectorXd& storage) const {
  if (!topology_.any()) return query;
  storage = query;
  topology_.Normalise(storage);
  return storage;
}

double NearestNeighbours::Distance2(int id, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const double* p = Point(id);
  double d2 = 0;
  if (circular_.empty()) {
    for (int i = 0; i < m_; ++i) d2 += (p[i] - q(i)) * (p[i] - q(i));
    return d2;
  }
  for (int i = 0; i < m_; ++i) {
    const double d = circular_[i] ? atlas::WrapAngle(p[i] - q(i)) : p[i] - q(i);
    d2 += d * d;
  }
  return d2;
}

double NearestNeighbours::FarBound(int dim, double diff, const Eigen::Ref<const Eigen::VectorXd>& q) const {
  const double plain = std::fabs(diff);
  if (circular_.empty() || !circular_[dim]) return plain;
  return std::min(plain, std::max(0.0, M_PI - std::fabs(q(dim))));
}

void NearestNeighbours::Consider(int id, double d2, int& best, double& best_d2) {
  if (d2 < best_d2 || (d2 == best_d2 && id < best)) {
    best = id;
    best_d2 = d2;
  }
}

void NearestNeighbours::Add(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int id = size();
  points_.insert(points_.end(), x.data(), x.data() + m_);
  for (int i : topology_.indices()) points_[static_cast<size_t>(id) * m_ + i] = atlas::WrapAngle(x(i));
  buffer_.push_back(id);
  if (static_cast<int>(buffer_.size()) < kLeaf) return;
  Block b;
  b.ids = std::move(buffer_);
  buffer_.clear();
  // Merge with the smaller blocks while they have the new block's size: sizes stay distinct.
  while (!blocks_.empty() && blocks_.back().ids.size() <= b.ids.size()) {
    b.ids.insert(b.ids.end(), blocks_.back().ids.begin(), blocks_.back().ids.end());
    blocks_.pop_back();
  }
  std::sort(b.ids.begin(), b.ids.end());  // build from a canonical order
  Build(b, 0, static_cast<int>(b.ids.size()));
  blocks_.push_back(std::move(b));
}

int NearestNeighbours::Build(Block& b, int lo, int hi) {
  const int index = static_cast<int>(b.nodes.size());
  b.nodes.push_back({lo, hi});
  if (hi - lo <= kLeaf) return index;
  int dim = 0;
  double widest = -1;
  for (int d = 0; d < m_; ++d) {
    double a = std::numeric_limits<double>::infinity(), z = -a;
    for (int i = lo; i < hi; ++i) {
      const double v = Point(b.ids[i])[d];
      a = std::min(a, v);
      z = std::max(z, v);
    }
    if (z - a > widest) {
      widest = z - a;
      dim = d;
    }
  }
  const int mid = lo + (hi - lo) / 2;
  auto less = [&](int x, int y) {
    const double vx = Point(x)[dim], vy = Point(y)[dim];
    return vx < vy || (vx == vy && x < y);
  };
  std::nth_element(b.ids.begin() + lo, b.ids.begin() + mid, b.ids.begin() + hi, less);
  // Before the recursion, which permutes both halves.
  const double split = Point(b.ids[mid])[dim];
  const int left = Build(b, lo, mid);
  const int right = Build(b, mid, hi);
  KdNode& n = b.nodes[index];
  n.dim = dim;
  n.split = split;
  n.left = left;
  n.right = right;
  return index;
}

void NearestNeighbours::Nearest(const Block& b, int node, const Eigen::Ref<const Eigen::VectorXd>& q,
                                int& best, double& best_d2) const {
  const KdNode& n = b.nodes[node];
  if (n.left < 0) {
    for (int i = n.lo; i < n.hi; ++i) Consider(b.ids[i], Distance2(b.ids[i], q), best, best_d2);
    return;
  }
  const double diff = q(n.dim) - n.split;
  const int near = diff < 0 ? n.left : n.right;
  const int far = diff < 0 ? n.right : n.left;
  Nearest(b, near, q, best, best_d2);
  const double bound = FarBound(n.dim, diff, q);
  if (bound * bound <= best_d2) Nearest(b, far, q, best, best_d2);
}

int NearestNeighbours::Nearest(const Eigen::Ref<const Eigen::VectorXd>& query) const {
  Eigen::VectorXd storage;
  const Eigen::Ref<const Eigen::VectorXd> q = Normalised(query, storage);
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int id : buffer_) Consider(id, Distance2(id, q), best, best_d2);
  for (const Block& b : blocks_) Nearest(b, 0, q, best, best_d2);
  return best;
}

void NearestNeighbours::Radius(const Block& b, int node, const Eigen::Ref<const Eigen::VectorXd>& q,
                               double r2, std::vector<int>& out) const {
  const KdNode& n = b.nodes[node];
  if (n.left < 0) {
    for (int i = n.lo; i < n.hi; ++i)
      if (Distance2(b.ids[i], q) <= r2) out.push_back(b.ids[i]);
    return;
  }
  const double diff = q(n.dim) - n.split;
  const double bound = FarBound(n.dim, diff, q);
  if (diff < 0 || bound * bound <= r2) Radius(b, n.left, q, r2, out);
  if (diff >= 0 || bound * bound <= r2) Radius(b, n.right, q, r2, out);
}

std::vector<int> NearestNeighbours::WithinRadius(const Eigen::Ref<const Eigen::VectorXd>& query,
                                                 double r) const {
  Eigen::VectorXd storage;
  const Eigen::Ref<const Eigen::VectorXd> q = Normalised(query, storage);
  std::vector<int> out;
  const double r2 = r * r;
  for (int id : buffer_)
    if (Distance2(id, q) <= r2) out.push_back(id);
  for (const Block& b : blocks_) Radius(b, 0, q, r2, out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cuik::plan
