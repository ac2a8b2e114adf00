#include "atlas/chart_polytope.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace cuik::atlas {
ChartPolytope::ChartPolytope(int k, double radius) : k_(k), radius_(radius) {
  const double h = 1.01 * radius;
  for (int i = 0; i < k; ++i)
    for (int s = 0; s < 2; ++s) {
      Face f;
      f.normal = Eigen::VectorXd::Zero(k);
      f.normal(i) = s == 0 ? 1.0 : -1.0;
      f.offset = h;
      faces_.push_back(std::move(f));
    }
  // Vertex bits: bit i set -> +h on axis i (face 2i), else -h (face 2i + 1).
  const long count = 1L << k;
  vertices_.reserve(count);
  for (long code = 0; code < count; ++code) {
    Vertex v;
    v.t.resize(k);
    for (int i = 0; i < k; ++i) {
      const bool plus = (code >> i) & 1;
      v.t(i) = plus ? h : -h;
      v.faces.push_back(plus ? 2 * i : 2 * i + 1);
    }
    vertices_.push_back(std::move(v));
  }
}

bool ChartPolytope::Cut(const Eigen::VectorXd& normal, double offset, int neighbour) {
  const double tol = 1e-12 * std::max(1.0, radius_) * std::max(1.0, normal.norm());
  const int n = static_cast<int>(vertices_.size());
  side_.resize(n);
  bool any_out = false;
  for (int i = 0; i < n; ++i) {
    side_[i] = normal.dot(vertices_[i].t) - offset;
    any_out |= side_[i] > tol;
  }
  if (!any_out) return false;
  const int face = static_cast<int>(faces_.size());
  faces_.push_back({normal, offset, neighbour});
  // New vertices where edges (vertex pairs sharing k - 1 faces) cross the plane.
  std::vector<Vertex> added;
  std::vector<int> common;
  for (int i = 0; i < n; ++i) {
    if (side_[i] >= -tol) continue;  // strictly inside vertices only
    for (int j = 0; j < n; ++j) {
      if (side_[j] <= tol) continue;  // strictly outside
      common.clear();
      std::set_intersection(vertices_[i].faces.begin(), vertices_[i].faces.end(),
                            vertices_[j].faces.begin(), vertices_[j].faces.end(),
                            std::back_inserter(common));
      if (static_cast<int>(common.size()) < k_ - 1) continue;
      const double a = side_[i] / (side_[i] - side_[j]);
      Vertex v;
      v.t = vertices_[i].t + a * (vertices_[j].t - vertices_[i].t);
      v.faces = common;
      v.faces.push_back(face);
      added.push_back(std::move(v));
    }
  }
  // Drop the vertices outside (in place, keeping the order) and mark those on the plane.
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    if (side_[i] > tol) continue;
    if (side_[i] >= -tol) vertices_[i].faces.push_back(face);  // face ids grow: stays sorted
    if (kept != i) vertices_[kept] = std::move(vertices_[i]);
    ++kept;
  }
  vertices_.resize(kept);
  for (Vertex& v : added) vertices_.push_back(std::move(v));
  return true;
}

bool ChartPolytope::Contains(const Eigen::Ref<const Eigen::VectorXd>& t, double tol) const {
  for (const Face& f : faces_)
    if (f.normal.dot(t) > f.offset + tol) return false;
  return true;
}

int ChartPolytope::ExternalCount() const {
  int n = 0;
  const double r2 = radius_ * radius_ * (1 + 1e-9);
  for (const Vertex& v : vertices_) n += v.expandable && v.t.squaredNorm() > r2;
  return n;
}

int ChartPolytope::ExternalVertex(double pick) const {
  const int count = ExternalCount();
  if (count == 0) return -1;
  int target = std::min(count - 1, static_cast<int>(pick * count));
  const double r2 = radius_ * radius_ * (1 + 1e-9);
  for (int i = 0; i < static_cast<int>(vertices_.size()); ++i) {
    const Vertex& v = vertices_[i];
    if (!v.expandable || v.t.squaredNorm() <= r2) continue;
    if (target-- == 0) return i;
  }
  return -1;
}

}  // namespace cuik::atlas
