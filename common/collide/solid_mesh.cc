#include "collide/solid_mesh.h"

#include <cmath>
#include <map>
#include <numeric>
#include <utility>

namespace cuik::collide {
namespace {

// Maps every vertex to the first vertex with the same coordinates.
std::vector<int> WeldIdentical(const std::vector<Eigen::Vector3d>& vertices) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> canonical(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const std::array<double, 3> key = {vertices[i].x(), vertices[i].y(), vertices[i].z()};
    canonical[i] = first.emplace(key, static_cast<int>(i)).first->second;
  }
  return canonical;
}

// The boundary of the surface as a chain: +1 per edge crossed low->high, -1 per edge high->low.
// Closed and consistently oriented exactly when every edge sums to zero.
bool BoundaryIsEmpty(const std::vector<std::array<int, 3>>& triangles,
                     const std::vector<int>& canonical) {
  std::map<std::pair<int, int>, int> net;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = canonical[t[k]], b = canonical[t[(k + 1) % 3]];
      if (a == b) continue;
      net[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  }
  for (const auto& [edge, count] : net)
    if (count != 0) return false;
  return !triangles.empty();
}

int FindRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// One vertex per connected piece (vertices joined through triangles).
std::vector<Eigen::Vector3d> PiecePoints(const std::vector<Eigen::Vector3d>& vertices,
                                         const std::vector<std::array<int, 3>>& triangles,
                                         const std::vector<int>& canonical) {
  std::vector<int> parent(vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : triangles)
    for (int k = 1; k < 3; ++k)
      parent[FindRoot(parent, canonical[t[0]])] = FindRoot(parent, canonical[t[k]]);
  std::vector<bool> seen(vertices.size(), false);
  std::vector<Eigen::Vector3d> points;
  for (const auto& t : triangles) {
    const int root = FindRoot(parent, canonical[t[0]]);
    if (seen[root]) continue;
    seen[root] = true;
    points.push_back(vertices[t[0]]);
  }
  return points;
}

// Signed solid angle of triangle (a, b, c) seen from the origin (Van Oosterom and Strackee).
double SolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

}  // namespace

SolidMesh::SolidMesh(std::vector<Eigen::Vector3d> vertices,
                     std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  const std::vector<int> canonical = WeldIdentical(vertices_);
  closed_ = BoundaryIsEmpty(triangles_, canonical);
  piece_points_ = PiecePoints(vertices_, triangles_, canonical);
  if (!vertices_.empty()) box_ = Aabb::Around(vertices_);
}

bool SolidMesh::Contains(const Eigen::Vector3d& p) const {
  if (!closed_ || !box_.Contains(p)) return false;
  double total = 0.0;
  for (const auto& t : triangles_)
    total += SolidAngle(vertices_[t[0]] - p, vertices_[t[1]] - p, vertices_[t[2]] - p);
  // A closed surface subtends 4*pi*(winding number): 1 inside an outward-facing mesh, -1 inside
  // an inward-facing one, whose solid side is outside and which is treated as a surface only.
  return total > 2.0 * M_PI;
}

}  // namespace cuik::collide
