// Hand-made worlds for the collide/ tests (the `.world` reader is tested elsewhere): shapes,
// tessellated meshes and poses. Header-only; also used by tests/bench/collide_bench.cc.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "world/world.h"

namespace cuik::collide::testing {

inline world::Shape Sphere(double radius, const Eigen::Vector3d& centre) {
  world::Shape s;
  s.kind = world::ShapeKind::kSphere;
  s.radius = radius;
  s.points = {centre};
  return s;
}

inline world::Shape Box(const Eigen::Vector3d& corner1, const Eigen::Vector3d& corner2) {
  world::Shape s;
  s.kind = world::ShapeKind::kBox;
  s.points = {corner1, corner2};
  return s;
}

inline world::Shape Cylinder(double radius, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  world::Shape s;
  s.kind = world::ShapeKind::kCylinder;
  s.radius = radius;
  s.points = {p1, p2};
  return s;
}

inline world::Shape Prism(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                          const Eigen::Vector3d& p3, double height) {
  world::Shape s;
  s.kind = world::ShapeKind::kPrism;
  s.points = {p1, p2, p3};
  s.height = height;
  return s;
}

inline world::Shape Line(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  world::Shape s;
  s.kind = world::ShapeKind::kLine;
  s.points = {p1, p2};
  return s;
}

inline world::Shape MeshShape(std::shared_ptr<const world::Mesh> mesh) {
  world::Shape s;
  s.kind = world::ShapeKind::kMesh;
  s.mesh = std::move(mesh);
  return s;
}

inline world::Shape Decoration(world::Shape s) {
  s.status = world::ShapeStatus::kDecoration;
  return s;
}

inline world::Shape Hidden(world::Shape s) {
  s.status = world::ShapeStatus::kHidden;
  return s;
}

/// A closed box mesh between lo and hi: 8 vertices, 6 quads (outward, counter-clockwise).
inline std::shared_ptr<world::Mesh> BoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  auto mesh = std::make_shared<world::Mesh>();
  for (int i = 0; i < 8; ++i)
    mesh->vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                                i & 4 ? hi.z() : lo.z());
  mesh->faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return mesh;
}

/// A closed UV sphere: `segments` around, `rings` from pole to pole, 2*segments*(rings-1)
/// triangles, outward. Its poles (0,0,+-radius) are vertices.
inline std::shared_ptr<world::Mesh> SphereMesh(double radius, int segments, int rings) {
  auto mesh = std::make_shared<world::Mesh>();
  mesh->vertices.emplace_back(0, 0, radius);
  for (int r = 1; r < rings; ++r) {
    const double theta = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * M_PI * s / segments;
      mesh->vertices.emplace_back(radius * std::sin(theta) * std::cos(phi),
                                  radius * std::sin(theta) * std::sin(phi),
                                  radius * std::cos(theta));
    }
  }
  mesh->vertices.emplace_back(0, 0, -radius);
  const int south = static_cast<int>(mesh->vertices.size()) - 1;
  auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    mesh->faces.push_back({0, ring(1, s), ring(1, s + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      mesh->faces.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      mesh->faces.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
    mesh->faces.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  }
  return mesh;
}

/// A closed torus around Z: tube radius minor at distance major from the axis, 2*n*m triangles.
inline std::shared_ptr<world::Mesh> TorusMesh(double major, double minor, int n, int m) {
  auto mesh = std::make_shared<world::Mesh>();
  for (int i = 0; i < n; ++i) {
    const double u = 2 * M_PI * i / n;
    for (int j = 0; j < m; ++j) {
      const double v = 2 * M_PI * j / m;
      const double rho = major + minor * std::cos(v);
      mesh->vertices.emplace_back(rho * std::cos(u), rho * std::sin(u), minor * std::sin(v));
    }
  }
  auto at = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      mesh->faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh->faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh;
}

inline world::Link MakeLink(const std::string& name, std::vector<world::Shape> shapes) {
  world::Link link;
  link.name = name;
  link.shapes = std::move(shapes);
  return link;
}

inline world::Obstacle MakeObstacle(const std::string& name, world::Shape shape) {
  world::Obstacle obstacle;
  obstacle.name = name;
  obstacle.shape = std::move(shape);
  return obstacle;
}

inline world::CollisionPair LinkPair(int a, int b) { return {a, b, false}; }
inline world::CollisionPair ObstaclePair(int link, int obstacle) { return {link, obstacle, true}; }

inline Eigen::Isometry3d Translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

inline Eigen::Isometry3d Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
}

/// All links at the world origin.
inline std::vector<Eigen::Isometry3d> Identities(const world::World& world) {
  return std::vector<Eigen::Isometry3d>(world.links.size(), Eigen::Isometry3d::Identity());
}

}  // namespace cuik::collide::testing
