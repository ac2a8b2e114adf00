#include "atlas/chart_polytope.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace cuik::atlas {
namespace {

// SplitMix64 of (seed, n): the n-th number of a stream that needs no state but its counter.
uint64_t Mix(uint64_t seed, uint64_t n) {
  uint64_t z = seed + (n + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

ChartPolytope ChartPolytope::ForDimension(int k, double radius, int max_vertex_dim, uint64_t seed) {
  return k <= max_vertex_dim ? ChartPolytope(k, radius) : SampledBall(k, radius, seed);
}

ChartPolytope ChartPolytope::SampledBall(int k, double radius, uint64_t seed) {
  ChartPolytope p;
  p.k_ = k;
  p.radius_ = radius;
  p.sampled_ = true;
  p.sampling_.seed = seed;
  p.Refill();
  return p;
}

ChartPolytope ChartPolytope::FromSampled(int k, double radius, std::vector<Face> faces,
                                         std::vector<Vertex> points, Sampling sampling) {
  ChartPolytope p(k, radius, std::move(faces), std::move(points));
  p.sampled_ = true;
  p.sampling_ = sampling;
  return p;
}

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
  return sampled_ ? CutSampled(normal, offset, neighbour) : CutVertices(normal, offset, neighbour);
}

bool ChartPolytope::CutVertices(const Eigen::VectorXd& normal, double offset, int neighbour) {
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

bool ChartPolytope::External(const Vertex& v) const {
  return v.expandable && (sampled_ || v.t.squaredNorm() > radius_ * radius_ * (1 + 1e-9));
}

int ChartPolytope::ExternalCount() const {
  int n = 0;
  for (const Vertex& v : vertices_) n += External(v);
  return n;
}

int ChartPolytope::ExternalVertex(double pick) const {
  const int count = ExternalCount();
  if (count == 0) return -1;
  int target = std::min(count - 1, static_cast<int>(pick * count));
  for (int i = 0; i < static_cast<int>(vertices_.size()); ++i) {
    if (!External(vertices_[i])) continue;
    if (target-- == 0) return i;
  }
  return -1;
}

void ChartPolytope::GiveUp(int v) {
  vertices_[v].expandable = false;
  if (sampled_ && ExternalCount() == 0) Refill();
}

void ChartPolytope::GiveUpAt(const Eigen::VectorXd& t) {
  for (size_t i = 0; i < vertices_.size(); ++i) {
    if (vertices_[i].t != t || (sampled_ && !vertices_[i].expandable)) continue;
    GiveUp(static_cast<int>(i));
    if (sampled_) return;  // GiveUp may have appended border points: t is none of them
  }
}

bool ChartPolytope::HasExpandable(const Eigen::VectorXd& t) const {
  for (const Vertex& v : vertices_)
    if (v.expandable && v.t == t) return true;
  return false;
}

// Sampled representation.

bool ChartPolytope::CutSampled(const Eigen::VectorXd& normal, double offset, int neighbour) {
  const double tol = 1e-12 * std::max(1.0, radius_) * std::max(1.0, normal.norm());
  faces_.push_back({normal, offset, neighbour});
  // Border points beyond the plane are covered now (given-up ones need no exclusion any more).
  std::erase_if(vertices_, [&](const Vertex& v) { return normal.dot(v.t) - offset > tol; });
  if (ExternalCount() == 0) Refill();
  return offset < radius_ * normal.norm();
}

// A border point is uncovered when no neighbour's half-space excludes it and it is not where an
// expansion already failed: a given-up point g excludes what a neighbour centred at g would
// (its bisecting half-space g . t <= |g|^2 / 2), so that failures close the chart eventually.
bool ChartPolytope::Uncovered(const Eigen::VectorXd& t) const {
  for (const Face& f : faces_)
    if (f.normal.dot(t) > f.offset) return false;
  for (const Vertex& v : vertices_)
    if (!v.expandable && v.t.dot(t) > 0.5 * v.t.squaredNorm()) return false;
  return true;
}

// Draws border points until kBorderPoints uncovered ones are found, or a few more draws after
// the first one (the border is then mostly covered: one is enough), or the budget is spent with
// none (the chart closes).
void ChartPolytope::Refill() {
  if (sampling_.closed) return;
  constexpr int kAfterFirst = 32;
  int found = 0;
  for (int draw = 0; draw < kBorderBudget; ++draw) {
    Eigen::VectorXd t = BorderDraw();
    if (Uncovered(t)) {
      vertices_.push_back({std::move(t), {}, true});
      if (++found == kBorderPoints) return;
    }
    if (found > 0 && draw >= kAfterFirst) return;
  }
  if (found == 0) sampling_.closed = true;
}

double ChartPolytope::Uniform() {
  return (static_cast<double>(Mix(sampling_.seed, sampling_.draws++) >> 11) + 1.0) * 0x1.0p-53;
}

// A uniform point of the sphere of radius R: normalised Gaussian coordinates (Box-Muller).
Eigen::VectorXd ChartPolytope::BorderDraw() {
  Eigen::VectorXd t(k_);
  for (int i = 0; i < k_; i += 2) {
    const double r = std::sqrt(-2 * std::log(Uniform()));
    const double a = 2 * M_PI * Uniform();
    t(i) = r * std::cos(a);
    if (i + 1 < k_) t(i + 1) = r * std::sin(a);
  }
  const double n = t.norm();
  if (!(n > 0)) t.setUnit(0);
  return t * (radius_ / std::max(n, 1e-300));
}

}  // namespace cuik::atlas
