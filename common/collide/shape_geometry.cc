#include "collide/shape_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "diag/diagnostic.h"

namespace cuik::collide {
namespace {

using world::Shape;
using world::ShapeKind;

void Require(bool ok, const Shape& shape, const std::string& message) {
  if (!ok) throw InputError(shape.where, message);
}

void RequirePoints(const Shape& shape, size_t count, const char* what) {
  Require(shape.points.size() >= count, shape,
          std::string(what) + " needs " + std::to_string(count) + " points");
  for (const Eigen::Vector3d& p : shape.points)
    Require(p.allFinite(), shape, std::string(what) + " has a non-finite coordinate");
}

PlacedGeometry Placed(CollisionGeometry geometry, const Eigen::Isometry3d& local) {
  PlacedGeometry placed;
  placed.geometry = std::make_shared<const CollisionGeometry>(std::move(geometry));
  placed.local = local;
  placed.box = placed.geometry->box().Transformed(local);
  return placed;
}

Eigen::Isometry3d At(const Eigen::Vector3d& origin) {
  return Eigen::Isometry3d(Eigen::Translation3d(origin));
}

PlacedGeometry SphereGeometry(const Shape& shape) {
  RequirePoints(shape, 1, "sphere");
  Require(std::isfinite(shape.radius) && shape.radius > 0, shape, "sphere radius must be positive");
  return Placed(CollisionGeometry::Sphere(shape.radius), At(shape.points[0]));
}

// `box (p1) (p2)` gives opposite corners in any order; FCL wants sizes around the centre.
PlacedGeometry BoxGeometry(const Shape& shape) {
  RequirePoints(shape, 2, "box");
  const Eigen::Vector3d lo = shape.points[0].cwiseMin(shape.points[1]);
  const Eigen::Vector3d hi = shape.points[0].cwiseMax(shape.points[1]);
  return Placed(CollisionGeometry::Box(hi - lo), At((lo + hi) / 2));
}

// FCL cylinders are centred on their origin along Z; ours run from points[0] to points[1].
PlacedGeometry CylinderGeometry(const Shape& shape) {
  RequirePoints(shape, 2, "cylinder");
  Require(std::isfinite(shape.radius) && shape.radius > 0, shape,
          "cylinder radius must be positive");
  const Eigen::Vector3d axis = shape.points[1] - shape.points[0];
  const double length = axis.norm();
  Require(length > 0, shape, "cylinder axis has zero length (both points are equal)");
  Eigen::Isometry3d local = At((shape.points[0] + shape.points[1]) / 2);
  local.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis)
                       .normalized()
                       .toRotationMatrix();
  return Placed(CollisionGeometry::Cylinder(shape.radius, length), local);
}

// The base triangle p1 p2 p3 moved by height along its normal (p2-p1)x(p3-p1), as a convex body
// with outward-facing faces.
PlacedGeometry PrismGeometry(const Shape& shape) {
  RequirePoints(shape, 3, "prism");
  const auto& p = shape.points;
  const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
  Require(normal.norm() > 0, shape, "prism base points are collinear");
  Require(std::isfinite(shape.height) && shape.height != 0, shape, "prism height must be non-zero");
  const Eigen::Vector3d lift = shape.height * normal.normalized();
  std::vector<Eigen::Vector3d> vertices = {p[0], p[1], p[2], p[0] + lift, p[1] + lift, p[2] + lift};
  std::vector<std::vector<int>> faces = {{0, 2, 1}, {3, 4, 5}};
  for (int i = 0; i < 3; ++i) faces.push_back({i, (i + 1) % 3, (i + 1) % 3 + 3, i + 3});
  if (shape.height < 0)
    for (auto& face : faces) std::reverse(face.begin(), face.end());
  return Placed(CollisionGeometry::Convex(std::move(vertices), faces), Eigen::Isometry3d::Identity());
}

std::vector<std::array<int, 3>> FanTriangles(const Shape& shape) {
  const world::Mesh& mesh = *shape.mesh;
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  std::vector<std::array<int, 3>> triangles;
  for (const auto& face : mesh.faces) {
    Require(face.size() >= 3, shape, "mesh face with fewer than 3 vertices");
    for (int index : face)
      Require(index >= 0 && index < vertex_count, shape,
              "mesh face index " + std::to_string(index) + " out of range (mesh has " +
                  std::to_string(vertex_count) + " vertices)");
    for (size_t k = 1; k + 1 < face.size(); ++k) triangles.push_back({face[0], face[k], face[k + 1]});
  }
  return triangles;
}

PlacedGeometry MeshGeometry(const Shape& shape, MeshGeometryCache* cache) {
  Require(shape.mesh != nullptr, shape, "body has no mesh loaded");
  PlacedGeometry placed;
  auto& cached = (*cache)[shape.mesh.get()];
  if (!cached) {
    const world::Mesh& mesh = *shape.mesh;
    Require(!mesh.faces.empty(), shape, "mesh has no faces");
    for (const Eigen::Vector3d& v : mesh.vertices)
      Require(v.allFinite(), shape, "mesh has a non-finite vertex coordinate");
    cached = std::make_shared<const CollisionGeometry>(
        CollisionGeometry::Mesh(mesh.vertices, FanTriangles(shape)));
  }
  placed.geometry = cached;
  placed.box = cached->box();
  return placed;
}

}  // namespace

PlacedGeometry MakeShapeGeometry(const Shape& shape, int shape_index, MeshGeometryCache* cache) {
  PlacedGeometry placed;
  switch (shape.kind) {
    case ShapeKind::kSphere:
      placed = SphereGeometry(shape);
      break;
    case ShapeKind::kBox:
      placed = BoxGeometry(shape);
      break;
    case ShapeKind::kCylinder:
      placed = CylinderGeometry(shape);
      break;
    case ShapeKind::kPrism:
      placed = PrismGeometry(shape);
      break;
    case ShapeKind::kMesh:
      placed = MeshGeometry(shape, cache);
      break;
    case ShapeKind::kLine:
    case ShapeKind::kSegments:
      throw std::invalid_argument("MakeShapeGeometry: lines and segments do not collide");
  }
  placed.shape = shape_index;
  return placed;
}

}  // namespace cuik::collide
